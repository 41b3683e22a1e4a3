#pragma once
/** @file
 * @brief The two conventions for the 3D most stable void (roughness notes, §1)
 * and the substrate under a base; the critical-void models of section IV.D
 * are the base's own (core/geometry/critical_model.hpp).
 */
#include <string>
#include <string_view>

#include "core/common/errors.hpp"
#include "core/geometry/critical_model.hpp"

namespace dem {

/** @brief How the 3D most stable void `A_m` and the local roughness are read.
 *
 * - `geometric` (default): \f$A_m = \frac{3\sqrt3}{16}(1+\Phi)^2 d^2\f$ (the
 *   triangle of circumradius \f$(1+\Phi)d/2\f$) and \f$R_{ai} = \sqrt{A_i/A_m}\f$;
 *   reproduces the paper's reported numbers (R_a = 0.58 of a dense layer at
 *   Phi = 1, Phi_0 = 0.155).
 * - `printed`: Eq. (2b) and Eq. (1)/(3) as printed,
 *   \f$A_m = \frac{\sqrt3}{4}(1+\Phi)^2 d^2\f$, \f$R_{ai} = A_i/A_m\f$.
 *
 * In 2D both conventions coincide (Eq. 4).
 */
enum class Convention { geometric, printed };


/** @brief What lies under the lowest particle layer in the fold (Eq. 9).
 *
 * - `flat`: the paper's layer 1, a flat plane with R = 0 and w = 1.
 * - `repeat`: the base continues downwards as copies of its lowest layer
 *   (a deep stack); the fold then starts at its fixed point, the lowest
 *   layer's own mean R_aj.
 */
enum class Substrate { flat, repeat };


// Names and parsers; the parsers throw InputError naming the option.


inline std::string to_string(Convention c) {
  return c == Convention::geometric ? "geometric" : "printed";
}

inline Convention parse_convention(std::string_view text, std::string_view option = "--convention") {
  if (text == "geometric") return Convention::geometric;
  if (text == "printed") return Convention::printed;
  throw InputError(std::string(option) + ": unknown convention '" + std::string(text) +
                   "' (expected 'geometric' or 'printed')");
}

inline std::string to_string(Substrate s) { return s == Substrate::flat ? "flat" : "repeat"; }

inline Substrate parse_substrate(std::string_view text, std::string_view option = "--substrate") {
  if (text == "flat") return Substrate::flat;
  if (text == "repeat") return Substrate::repeat;
  throw InputError(std::string(option) + ": unknown substrate '" + std::string(text) +
                   "' (expected 'flat' or 'repeat')");
}

}  // namespace dem
