#pragma once
/** @file
 * @brief The record of a particle's motion that the law pass reads
 *  (LawPassArgs::motion): its layout and its writer.
 *
 * Raw doubles, no Eigen: the vector kernels read the layout. Only the
 * portable translation units write records (ContactForces, and the
 * integrator's kick-drift pass while it holds the new velocities), so the
 * inline writer is never compiled with the kernels' instruction sets.
 */
namespace dem {

template <int Dim>
struct MotionRecord {
  static constexpr int n_omega = Dim == 3 ? 3 : 1;
  /// Doubles a record: 64 bytes, a cache line.
  static constexpr int stride = 8;
  /// Velocity, angular velocity, radius, inverse mass; the rest zero.
  static constexpr int slot_v = 0, slot_w = Dim, slot_radius = Dim + n_omega, slot_inv_mass = slot_radius + 1;
  static_assert(slot_inv_mass < stride);

  /// The record of a particle of velocity `v` (Dim values), angular
  /// velocity `w` (n_omega values), `radius` and `inv_mass`, at `r`.
  static void write(double* r, const double* v, const double* w, double radius, double inv_mass) {
    for (int a = 0; a < Dim; ++a) r[slot_v + a] = v[a];
    for (int a = 0; a < n_omega; ++a) r[slot_w + a] = w[a];
    r[slot_radius] = radius;
    r[slot_inv_mass] = inv_mass;
    for (int s = slot_inv_mass + 1; s < stride; ++s) r[s] = 0.0;
  }
};

}  // namespace dem
