#include "core/roughness/bounds.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/roughness/local_roughness.hpp"
#include "core/roughness/packing.hpp"

namespace dem {

namespace {
// The closed forms hold for any d: they are evaluated at d = 1.
constexpr double unit_d = 1.0;
}  // namespace

template <int Dim>
double optimal_density(double phi, Convention c) {
  const double a_cr = critical_void<Dim>(phi, unit_d, c, CriticalModel{});
  const double void_size = std::max(a_cr, regular_void<Dim>(unit_d));
  // A regular packing owns (Dim - 1) voids per particle: invert Eq. (11).
  return DimTraits<Dim>::particle_volume(unit_d) / (unit_d * (Dim - 1) * void_size);
}

template <int Dim>
RoughnessBounds roughness_bounds(double phi, Convention c) {
  const VoidScale<Dim> scale(phi, unit_d, c, CriticalModel{});
  const double dense = regular_void<Dim>(unit_d);
  RoughnessBounds b;
  b.phi = phi;
  b.lower = scale.capped(dense);
  b.upper = scale.cap;
  const double w = scale.weight(dense);
  b.dense_on_flat = w * b.lower;  // fold on the flat plane (R = 0 beneath)
  b.optimal_density = optimal_density<Dim>(phi, c);
  b.optimal_spacing =
      regular_void_side<Dim>(std::max(scale.critical, dense)) / unit_d - 1.0;
  return b;
}

double phi_0() { return 2.0 / std::numbers::sqrt3 - 1.0; }

template <int Dim>
double optimal_two_layer_thickness(double d) {
  return d + pocket_height<Dim>(d);
}

template RoughnessBounds roughness_bounds<2>(double, Convention);
template RoughnessBounds roughness_bounds<3>(double, Convention);
template double optimal_density<2>(double, Convention);
template double optimal_density<3>(double, Convention);
template double optimal_two_layer_thickness<2>(double);
template double optimal_two_layer_thickness<3>(double);

}  // namespace dem
