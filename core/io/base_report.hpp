#pragma once
/** @file
 * @brief Reports of generated bases (`dem2d|dem3d base`): the generator's
 *  facts, the measured geometry (H_b, per-layer eta, box) and the roughness.
 */
#include <ostream>
#include <string>

#include "core/bases/generate.hpp"
#include "core/roughness/roughness.hpp"

namespace dem {

/** @brief The report as one JSON object: `type`, `method`, `notes`, `d`,
 *  `phi`, `box`, `particles`, `Hb` (m), `Hb_over_d`, `wall`, `top`, `eta`
 *  (per particle layer, bottom first), `psi6` (random layers, else null),
 *  `Ra`, `Rp`, `class`, and `roughness`, the full roughness report
 *  (`dem2d|dem3d roughness --json`). `extra`, when not empty, is a JSON
 *  object merged in (the design mode's `design`). */
template <int Dim>
std::string base_json(const GeneratedBase<Dim>& g, const RoughnessReport<Dim>& report,
                      const std::string& extra = "");

/** @brief The same as readable text. */
template <int Dim>
void write_base_text(std::ostream& out, const GeneratedBase<Dim>& g, const RoughnessReport<Dim>& report);

extern template std::string base_json<2>(const GeneratedBase<2>&, const RoughnessReport<2>&,
                                         const std::string&);
extern template std::string base_json<3>(const GeneratedBase<3>&, const RoughnessReport<3>&,
                                         const std::string&);
extern template void write_base_text<2>(std::ostream&, const GeneratedBase<2>&, const RoughnessReport<2>&);
extern template void write_base_text<3>(std::ostream&, const GeneratedBase<3>&, const RoughnessReport<3>&);

}  // namespace dem
