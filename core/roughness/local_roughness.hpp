#pragma once
/** @file
 * @brief Local roughness of one void and its weight (paper Eq. 1-4, 7a, 7b).
 */
#include <algorithm>

#include "core/roughness/void_model.hpp"

namespace dem {

/** @brief Reference sizes of the voids of one layer for a flow particle of
 *  size ratio Phi: the most stable void, the critical void and the cap of
 *  the local roughness they imply (Eq. 7b). */
template <int Dim>
struct VoidScale {
  double most_stable = 0.0;  ///< A_m or L_m
  double critical = 0.0;     ///< A_cr or L_cr
  double cap = 0.0;          ///< R_a of a void of the critical size
  Convention convention = Convention::geometric;

  VoidScale(double phi, double d, Convention c, const CriticalModel& model)
      : most_stable(most_stable_void<Dim>(phi, d, c)),
        critical(critical_void<Dim>(phi, d, c, model)),
        cap(roughness_of_ratio<Dim>(critical / most_stable, c)),
        convention(c) {}

  /// Uncapped local roughness R_ai of a void (Eq. 3 / Eq. 4).
  double local(double size) const { return roughness_of_ratio<Dim>(size / most_stable, convention); }
  /// Capped local roughness R_aij (Eq. 7b).
  double capped(double size) const { return std::min(local(size), cap); }
  /// Weight w_ij of the void in its own layer (Eq. 7a); 1 - w_ij goes to the
  /// layer beneath. An area ratio in 3D in both conventions.
  double weight(double size) const { return size > critical ? critical / size : 1.0; }
};

}  // namespace dem
