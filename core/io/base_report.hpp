#pragma once
/** @file
 * @brief Reports of generated bases (`dem2d|dem3d base`): the generator's
 *  facts, the measured geometry (H_b, per-layer eta, box) and the roughness.
 */
#include <ostream>
#include <string>

#include "core/bases/generate.hpp"
#include "core/roughness/roughness.hpp"
#include "core/roughness/slip_class.hpp"

namespace dem {

/** @brief The report as one JSON object: `type`, `method`, `notes`, `d`,
 *  `phi`, `box`, `particles`, `Hb` (m), `Hb_over_d`, `wall`, `top`, `eta`
 *  and `open_fraction` (per particle layer, bottom first: the packing
 *  density, the fraction of voids that trap a flow particle), `psi6` (random layers, else null),
 *  `Ra`, `Rp`, `class`, and `roughness`, the full roughness report
 *  (`dem2d|dem3d roughness --json`). `extra`, when not empty, is a JSON
 *  object merged in (the design mode's `design`). */
template <int Dim>
std::string base_json(const GeneratedBase<Dim>& g, const RoughnessReport<Dim>& report,
                      const std::string& extra = "");

/** @brief The same as readable text. */
template <int Dim>
void write_base_text(std::ostream& out, const GeneratedBase<Dim>& g, const RoughnessReport<Dim>& report);

/** @brief The report of a 2D base of section IV.D that is a profile, not a
 *  periodic line of discs (is_profile_base: `triangles`, Fig. 17b, from
 *  dim2/triangular_asperities.hpp; `drum`, Fig. 17d, from dim2/drum.hpp):
 *  its R_a, slip class, the JSON object of `dem2d base --type T --json`
 *  (`dim`, `type`, `phi`, `d`, `method`, the lengths of the type, `Ra`,
 *  `class`) and the same as text. */
struct ProfileBaseReport {
  double ra = 0.0;
  SlipClass cls = SlipClass::slip;
  std::string json, text;
};

/** @brief ProfileBaseReport of the request (its type, phi, d, eps, delta,
 *  drum_radius). @throws InputError for a type that is no profile base, a
 *  drum without its radius, a radius for another type, bad geometry. */
ProfileBaseReport profile_base_report(const BaseRequest& r, const SlipThresholds& thresholds);

extern template std::string base_json<2>(const GeneratedBase<2>&, const RoughnessReport<2>&,
                                         const std::string&);
extern template std::string base_json<3>(const GeneratedBase<3>&, const RoughnessReport<3>&,
                                         const std::string&);
extern template void write_base_text<2>(std::ostream&, const GeneratedBase<2>&, const RoughnessReport<2>&);
extern template void write_base_text<3>(std::ostream&, const GeneratedBase<3>&, const RoughnessReport<3>&);

}  // namespace dem
