#pragma once
/** @file
 * @brief PeriodicBox<Dim>: the periodic lengths of the box in the base plane.
 */
#include <cmath>

#include "core/geometry/dim_traits.hpp"

namespace dem {

/** @brief Periodic lengths along the lateral axes: `L` (x) in 2D, `L` (x) and
 *  `W` (z) in 3D. The vertical direction is open. */
template <int Dim>
struct PeriodicBox {
  using Lateral = typename DimTraits<Dim>::Lateral;
  Lateral length = Lateral::Zero();

  /// Area (3D) or length (2D) of the base plane.
  double lateral_measure() const { return length.prod(); }

  /// Wrap a lateral coordinate into [0, L).
  static double wrap(double x, double L) {
    double w = std::fmod(x, L);
    if (w < 0.0) w += L;
    if (w >= L) w -= L;  // fmod of -tiny gives L after the shift
    return w;
  }

  /// Minimum-image difference of two lateral coordinates along axis k.
  double minimum_image(double dx, int k) const {
    const double L = length[k];
    return dx - L * std::round(dx / L);
  }
};

}  // namespace dem
