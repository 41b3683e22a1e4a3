#pragma once
/** @file
 * @brief CriticalModel: which critical void size a base's layers have (the
 *  paper's Eq. 5/6 and the extensions of section IV.D). A property of
 *  the base's geometry (a base file's `# critical` line), read by R_a.
 */
#include <string>
#include <string_view>

#include "core/common/errors.hpp"

namespace dem {

/** @brief Which critical void size applies to a layer (paper Eq. 5/6, and
 *  the extensions of section IV.D).
 *
 * - `standard`: Eq. (5) in 3D, Eq. (6) in 2D: the reference plane lies
 *   under the layer's particles (a layer resting on a flat plane or on a
 *   lower layer with little staggering).
 * - `arcs`: a line of circular arcs (2D, Eq. 14) or a layer of spherical
 *   caps (3D; hemispheres at delta = 1/2) of height `delta*d`,
 *   `0 < delta <= 1`.
 * - `staggered`: circles on a staggered lattice (2D, Eq. 15) or spheres on
 *   a staggered double layer (3D) of thickness `delta*d`, `1 <= delta <= 2`;
 *   applies to a layer that rests on a staggered one (the reference line or
 *   plane is the top of the lower half layer).
 * The 3D forms are this project's (the paper derives section IV.D in 2D):
 * docs/definitions.md.
 */
struct CriticalModel {
  enum class Kind { standard, arcs, staggered };
  Kind kind = Kind::standard;
  double delta = 1.0;
};

inline std::string to_string(CriticalModel::Kind k) {
  switch (k) {
    case CriticalModel::Kind::standard: return "standard";
    case CriticalModel::Kind::arcs: return "arcs";
    case CriticalModel::Kind::staggered: return "staggered";
  }
  return "?";
}

inline CriticalModel::Kind parse_critical_kind(std::string_view text,
                                               std::string_view option = "--critical") {
  if (text == "standard") return CriticalModel::Kind::standard;
  if (text == "arcs") return CriticalModel::Kind::arcs;
  if (text == "staggered") return CriticalModel::Kind::staggered;
  throw InputError(std::string(option) + ": unknown critical-void model '" + std::string(text) +
                   "' (expected 'standard', 'arcs' or 'staggered')");
}

}  // namespace dem
