/** @file
 * @brief 2D void geometry: the gap between neighbouring discs (Eq. 4) and
 *  its critical length (Eq. 6, 14, 15, 16).
 */
#include <cmath>
#include <string>

#include "core/common/errors.hpp"
#include "core/roughness/void_model.hpp"
#include "dim2/critical_length.hpp"

namespace dem {

namespace dim2 {

double standard_critical_length(double phi, double d) { return 2.0 * std::sqrt(phi) * d; }

double arcs_critical_length(double phi, double delta, double d) {
  return 2.0 * d * std::sqrt(delta * ((1.0 + phi) - delta));
}

double staggered_critical_length(double phi, double delta, double d) {
  return 2.0 * d * std::sqrt((delta - 1.0) * ((phi + 1.0) - (delta - 1.0)));
}

double staggered_spacing(double delta, double d) {
  if (!(delta >= 1.0 && delta <= staggered_delta_max + 1e-12))
    throw InputError("--delta: a regular staggered lattice (Eq. 16) needs 1 <= delta <= " +
                     std::to_string(staggered_delta_max) + " (close packing), got " +
                     std::to_string(delta));
  return 2.0 * d * std::sqrt(delta * (2.0 - delta));
}

}  // namespace dim2

template <>
double most_stable_void<2>(double phi, double d, Convention) {
  return (1.0 + phi) * d;  // L_m, Eq. (4): both conventions agree in 2D
}

template <>
double critical_void<2>(double phi, double d, Convention c, const CriticalModel& model) {
  const double l_m = most_stable_void<2>(phi, d, c);
  const double delta = model.delta;
  switch (model.kind) {
    case CriticalModel::Kind::standard:
      // Eq. (6) for Phi >= 1; below, the particle percolates as soon as it
      // passes the gap, at L_m.
      return phi >= 1.0 ? dim2::standard_critical_length(phi, d) : l_m;
    case CriticalModel::Kind::arcs:
      if (!(delta > 0.0 && delta <= 1.0))
        throw InputError("--delta: arcs (Eq. 14) need 0 < delta <= 1, got " +
                         std::to_string(delta));
      // Below Phi = 2 delta - 1 the particle cannot reach the floor before
      // it passes the gap: the critical length is L_m (notes §3).
      return phi >= 2.0 * delta - 1.0 ? dim2::arcs_critical_length(phi, delta, d) : l_m;
    case CriticalModel::Kind::staggered:
      if (!(delta >= 1.0 && delta <= 2.0))
        throw InputError("--delta: a staggered lattice (Eq. 15) needs 1 <= delta <= 2, got " +
                         std::to_string(delta));
      return phi >= 2.0 * delta - 3.0 ? dim2::staggered_critical_length(phi, delta, d) : l_m;
  }
  return l_m;
}

template <>
double roughness_of_ratio<2>(double size_ratio, Convention) {
  return size_ratio;  // Eq. (4): R_ai = L_i / L_m
}

template <>
double regular_void<2>(double side) {
  return side;  // centre-to-centre length
}

template <>
double regular_void_side<2>(double size) {
  return size;
}

template <>
double pocket_height<2>(double d) {
  return std::sqrt(3.0) / 2.0 * d;
}

}  // namespace dem
