/** @file
 * @brief 3D void geometry: Delaunay triangles of projected centroids, their
 *  most stable (Eq. 2b, roughness notes §1) and critical (Eq. 5, and the 3D
 *  forms of section IV.D) areas.
 */
#include <cmath>
#include <numbers>
#include <string>

#include "core/common/errors.hpp"
#include "core/roughness/void_model.hpp"
#include "dim3/critical_area.hpp"

namespace dem {

namespace dim3 {

namespace {
/// Area of the equilateral triangle whose circumradius is `rho` (the
/// horizontal distance from the resting flow sphere to the three base centres).
double equilateral_of_circumradius(double rho_squared) { return 3.0 * std::numbers::sqrt3 / 4.0 * rho_squared; }
}  // namespace

double standard_critical_area(double phi, double d) { return equilateral_of_circumradius(phi * d * d); }

double arcs_critical_area(double phi, double delta, double d) {
  return equilateral_of_circumradius(delta * ((1.0 + phi) - delta) * d * d);
}

double staggered_critical_area(double phi, double delta, double d) {
  return arcs_critical_area(phi, delta - 1.0, d);
}

double staggered_spacing(double delta, double d) {
  if (!(delta >= 1.0 && delta <= staggered_delta_max + 1e-12))
    throw InputError("--delta: a regular staggered double layer needs 1 <= delta <= " +
                     std::to_string(staggered_delta_max) + " (close packing), got " +
                     std::to_string(delta));
  return std::numbers::sqrt3 * d * std::sqrt(delta * (2.0 - delta));
}

}  // namespace dim3

template <>
double most_stable_void<3>(double phi, double d, Convention c) {
  const double s = (1.0 + phi) * d;
  // geometric: triangle of circumradius (1+Phi)d/2; printed: of side (1+Phi)d.
  return c == Convention::geometric ? 3.0 * std::numbers::sqrt3 / 16.0 * s * s
                                    : std::numbers::sqrt3 / 4.0 * s * s;
}

template <>
double critical_void<3>(double phi, double d, Convention c, const CriticalModel& model) {
  const double a_m = most_stable_void<3>(phi, d, c);
  const double delta = model.delta;
  switch (model.kind) {
    case CriticalModel::Kind::standard:
      // Eq. (5) for Phi >= 1: the flow sphere touches the three base spheres
      // and the reference plane. Below, the critical area is A_m.
      return phi >= 1.0 ? dim3::standard_critical_area(phi, d) : a_m;
    case CriticalModel::Kind::arcs:
      if (!(delta > 0.0 && delta <= 1.0))
        throw InputError("--delta: spherical caps need 0 < delta <= 1 (height delta*d), got " +
                         std::to_string(delta));
      // Below Phi = 2 delta - 1 the sphere cannot reach the plane before it
      // passes the void: the critical area is A_m (as Eq. 14 in 2D).
      return phi >= 2.0 * delta - 1.0 ? dim3::arcs_critical_area(phi, delta, d) : a_m;
    case CriticalModel::Kind::staggered:
      if (!(delta >= 1.0 && delta <= 2.0))
        throw InputError("--delta: a staggered double layer needs 1 <= delta <= 2, got " +
                         std::to_string(delta));
      return phi >= 2.0 * delta - 3.0 ? dim3::staggered_critical_area(phi, delta, d) : a_m;
  }
  return a_m;
}

template <>
double roughness_of_ratio<3>(double size_ratio, Convention c) {
  return c == Convention::geometric ? std::sqrt(size_ratio) : size_ratio;
}

template <>
double regular_void<3>(double side) {
  return std::numbers::sqrt3 / 4.0 * side * side;  // equilateral triangle
}

template <>
double regular_void_side<3>(double size) {
  return std::sqrt(4.0 * size / std::numbers::sqrt3);
}

template <>
double pocket_height<3>(double d) {
  return std::sqrt(2.0 / 3.0) * d;  // apex of a regular tetrahedron of edge d
}

}  // namespace dem
