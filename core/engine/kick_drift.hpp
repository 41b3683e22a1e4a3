#pragma once
/** @file
 * @brief The drift pass of VelocityVerlet::kick_drift_reset on AVX-512:
 *  eight particles at a time, the same operations in the same order as the
 *  one-particle form (velocity_verlet.cpp), so the same particles, records,
 *  largest displacements and largest speed, bitwise, hence the same
 *  trajectories (the sums, only tested for being finite, add in another
 *  order; the box of the displacements can differ in the sign of a zero).
 *  Raw arrays: compiled in its own translation unit with the AVX-512 flags,
 *  called only where the CPU has them (VelocityVerlet::kick_drift_reset's
 *  `isa`).
 */
#include <cstddef>
#include <cstdint>

namespace dem {

/** @brief What the pass reads and writes for particles [i0, i1), and what it saw. */
template <int Dim>
struct KickDriftArgs {
  double* x = nullptr;       ///< Dim a particle
  double* v = nullptr;       ///< Dim a particle
  double* f = nullptr;       ///< Dim a particle: read, then set to the weight (zero for fixed particles)
  double* w = nullptr;       ///< 3 a particle in 3D, 1 in 2D
  double* torque = nullptr;  ///< as w: read, then zeroed
  const double* inv_mass = nullptr;
  const double* inv_inertia = nullptr;
  const double* radius = nullptr;
  const std::uint8_t* fixed = nullptr;  ///< Particles::fixed
  const double* x_ref = nullptr;        ///< Dim a particle, or null: no displacements
  double* motion = nullptr;             ///< MotionRecord a particle, or null
  double h = 0.0, dt = 0.0;             ///< half step, step
  int kicks = 1;
  double gravity[Dim] = {};
  double centre[Dim] = {};
  std::size_t i0 = 0, i1 = 0;
  /// out, over the particles the kernel did: the largest squared speed of
  /// a moving particle, the sums of the squared speeds and of the moved
  /// coordinates (finite unless one is not), and the displacement
  /// statistics of DriftStats (with x_ref).
  double v2_max = 0.0, v2_sum = 0.0, x_sum = 0.0, d2_max = 0.0, d2c_max = 0.0;
  double lo[Dim] = {}, hi[Dim] = {};
};

/// Returns how many particles from i0 it did (a multiple of 8); the caller
/// does the rest one at a time.
template <int Dim>
using KickDriftKernel = std::size_t (*)(KickDriftArgs<Dim>&);

/** @brief The AVX-512 pass, or nullptr where this build or dimension has
 *  none (3D only). */
template <int Dim>
KickDriftKernel<Dim> kick_drift_avx512();

}  // namespace dem
