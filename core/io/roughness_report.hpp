#pragma once
/** @file
 * @brief Output of a roughness report: one JSON object, or a readable text.
 */
#include <ostream>
#include <string>

#include "core/io/base_file.hpp"
#include "core/roughness/bounds.hpp"
#include "core/roughness/roughness.hpp"

namespace dem {

/** @brief The report as one JSON object (keys documented in docs/commands.md);
 *  `source`, when the base came from a file, is its `source` object. */
template <int Dim>
std::string roughness_json(const RoughnessReport<Dim>& report, const BaseSource* source = nullptr);

/** @brief One row of the Fig. 9 table as a JSON object (the keys of
 *  `bounds --json`'s rows). */
std::string bounds_json(const RoughnessBounds& b);

/** @brief How a base file was read (the report's `source` object) as JSON. */
std::string base_source_json(const BaseSource& source);

/** @brief The report as readable text (with how the file was read). */
template <int Dim>
void write_roughness_text(std::ostream& out, const RoughnessReport<Dim>& report,
                          const BaseSource* source = nullptr);

/** @brief The Fig. 9 table (bounds against Phi) as JSON or aligned text. */
template <int Dim>
void write_bounds(std::ostream& out, double phi_min, double phi_max, double phi_step,
                  Convention c, bool json);

extern template std::string roughness_json<2>(const RoughnessReport<2>&, const BaseSource*);
extern template std::string roughness_json<3>(const RoughnessReport<3>&, const BaseSource*);
extern template void write_roughness_text<2>(std::ostream&, const RoughnessReport<2>&, const BaseSource*);
extern template void write_roughness_text<3>(std::ostream&, const RoughnessReport<3>&, const BaseSource*);
extern template void write_bounds<2>(std::ostream&, double, double, double, Convention, bool);
extern template void write_bounds<3>(std::ostream&, double, double, double, Convention, bool);

}  // namespace dem
