#pragma once
/** @file
 * @brief Velocity-Verlet time integration with rotation.
 */
#include <vector>

#include "core/engine/law_pass.hpp"
#include "core/engine/particles.hpp"

namespace dem {

/** @brief What a drift pass saw. */
template <int Dim>
struct DriftStats {
  /// Largest squared speed after the kick; NaN or infinity when a velocity
  /// or position is not finite.
  double v2_max = 0.0;
  /// Largest squared displacement from the reference positions (infinity
  /// when there are none for these particles).
  double d2_max = 0.0;
  /// Largest squared distance of a displacement from the given centre
  /// (infinity when there are no reference positions).
  double d2_centred_max = 0.0;
  /// The box of the displacements, per axis (lo > hi when there are none).
  typename DimTraits<Dim>::Vec d_lo, d_hi;
};

/** @brief Velocity Verlet for translation and rotation (spheres and discs
 *  need no orientation). Fixed particles have zero inverse mass and inertia
 *  and are skipped. */
template <int Dim>
struct VelocityVerlet {
  using Vec = typename DimTraits<Dim>::Vec;

  /** @brief Second half kick with the new forces. */
  static void kick(Particles<Dim>& p, double dt);

  /** @brief One pass doing the work between two force computations:
   *  `kicks` half kicks (2: the second half kick of the previous step and
   *  the first of this one, same arithmetic as two calls of kick()),
   *  the drift, the displacement from `x_ref` (the neighbour list's
   *  reference positions: its largest length, its largest distance from
   *  `centre`, and the box of the displacements), and the forces and
   *  torques reset to gravity \f$m g\f$ (zero for fixed particles) for
   *  the next force pass. With `motion` (not null), it also writes each
   *  particle's MotionRecord there (stride MotionRecord<Dim>::stride) with
   *  the velocities after the kicks, which it holds: the force pass's
   *  records (ContactForces::motion_records) without a pass of their own.
   *  `isa` (one this machine runs: simd_isa(), or a run's
   *  SimulationConfig::isa): SimdIsa::avx512 runs the 3D pass eight
   *  particles at a time (kick_drift.hpp), bitwise the same; any other, one
   *  at a time. */
  static DriftStats<Dim> kick_drift_reset(Particles<Dim>& p, double dt, int kicks, const Vec& gravity,
                                          const std::vector<Vec>& x_ref, const Vec& centre, double* motion,
                                          SimdIsa isa);
};

extern template struct VelocityVerlet<2>;
extern template struct VelocityVerlet<3>;

}  // namespace dem
