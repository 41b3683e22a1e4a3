#pragma once
/** @file
 * @brief Closed forms of the paper's sections III.C-III.D: bounds of R_a
 *  against Phi (Fig. 9), Phi_0, the optimal packing (Eq. 10) and the
 *  optimal two-layer thickness.
 */
#include "core/roughness/convention.hpp"

namespace dem {

/** @brief One row of the Fig. 9 table for a size ratio Phi. */
struct RoughnessBounds {
  double phi = 0.0;
  /// Lower bound: the capped mean of a close-packed layer (eps = 0).
  double lower = 0.0;
  /// Upper bound: the cap of Eq. (7b), reached by the optimal packing.
  double upper = 0.0;
  /// A close-packed layer folded on the flat plane (Eq. 9): below the lower
  /// bound where its voids exceed the critical one (Phi < Phi_0 in 3D).
  double dense_on_flat = 0.0;
  /// Packing density of the optimal one-layer packing (Eq. 10, notes §3).
  double optimal_density = 0.0;
  /// Spacing eps_cr of the optimal packing (side of its regular void, minus d, over d).
  double optimal_spacing = 0.0;
};

/** @brief Fig. 9 row at size ratio `phi` (standard critical model). */
template <int Dim>
RoughnessBounds roughness_bounds(double phi, Convention c);

/** @brief Phi_0 = 2/sqrt(3) - 1 = 0.155: the largest flow sphere that
 *  percolates through a close-packed 3D layer (section III.C). */
double phi_0();

/** @brief Packing density of the optimal one-layer base, whose regular
 *  voids all have the critical size: Eq. (10), \f$\pi/(9\sqrt3\,\Phi)\f$ in 3D
 *  for Phi >= 1; for Phi < 1 the critical void is A_m (notes §3); never
 *  denser than close packing. 2D: area fraction, \f$\pi d/(4 L_{cr})\f$. */
template <int Dim>
double optimal_density(double phi, Convention c);

/** @brief Thickness H_b of the two-layer optimal base: an optimal layer
 *  resting in the pockets of a close-packed layer on the flat plane
 *  (Fig. 10b, d): \f$(1+\sqrt{2/3})d = 1.82d\f$ in 3D, \f$(1+\sqrt3/2)d = 1.87d\f$ in 2D. */
template <int Dim>
double optimal_two_layer_thickness(double d);

extern template RoughnessBounds roughness_bounds<2>(double, Convention);
extern template RoughnessBounds roughness_bounds<3>(double, Convention);
extern template double optimal_density<2>(double, Convention);
extern template double optimal_density<3>(double, Convention);
extern template double optimal_two_layer_thickness<2>(double);
extern template double optimal_two_layer_thickness<3>(double);

}  // namespace dem
