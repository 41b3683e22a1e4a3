/** @file
 * @brief 3D void geometry: Delaunay triangles of projected centroids, their
 *  most stable (Eq. 2b, roughness notes §1) and critical (Eq. 5) areas.
 */
#include <cmath>
#include <numbers>
#include <string>

#include "core/common/errors.hpp"
#include "core/roughness/void_model.hpp"

namespace dem {

template <>
double most_stable_void<3>(double phi, double d, Convention c) {
  const double s = (1.0 + phi) * d;
  // geometric: triangle of circumradius (1+Phi)d/2; printed: of side (1+Phi)d.
  return c == Convention::geometric ? 3.0 * std::numbers::sqrt3 / 16.0 * s * s
                                    : std::numbers::sqrt3 / 4.0 * s * s;
}

template <>
double critical_void<3>(double phi, double d, Convention c, const CriticalModel& model) {
  if (model.kind != CriticalModel::Kind::standard)
    throw InputError("--critical " + to_string(model.kind) +
                     ": only derived for 2D bases (paper section IV.D); 3D uses Eq. (5)");
  // Eq. (5) for Phi >= 1: the flow sphere touches the three base spheres and
  // the reference plane. Below, the critical area is A_m.
  return phi >= 1.0 ? 3.0 * std::numbers::sqrt3 / 4.0 * phi * d * d
                    : most_stable_void<3>(phi, d, c);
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
