#pragma once
/** @file
 * @brief Test helpers for the engine: small simulations, the same call in
 *  both dimensions.
 */
#include <omp.h>

#include <cmath>
#include <numbers>
#include <utility>

#include "core/engine/laws/hertz_mindlin.hpp"
#include "core/engine/simulation.hpp"

namespace dem::testing {

constexpr double dp = 0.005;  ///< particle diameter of the engine tests

/// Whether this CPU (and OS) runs the AVX-512 kernels (F, CD, DQ, BW, VL).
inline bool cpu_has_avx512() {
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512cd") &&
         __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512bw") &&
         __builtin_cpu_supports("avx512vl");
}

/// Restores the OpenMP thread setting at the end of a test that changes it,
/// also when an assertion returns early.
struct RestoreThreads {
  int threads = omp_get_max_threads();
  ~RestoreThreads() { omp_set_num_threads(threads); }
};

template <int Dim>
typename DimTraits<Dim>::Vec vec(double x, double y, double z = 0.0) {
  typename DimTraits<Dim>::Vec v;
  v[0] = x;
  v[1] = y;
  if constexpr (Dim == 3) v[2] = z;
  return v;
}

/** One species with restitution e and friction mu (paper materials). */
inline InteractionTable one_species(double e, double mu) {
  PairProperties p;
  p.restitution = e;
  p.friction = mu;
  return InteractionTable(1, Material{}, p);
}

/** Time step: a fraction of the Hertz collision time of two test particles at speed v. */
inline double fine_dt(double v, double fraction = 1.0 / 200.0) {
  const Material m;
  const double e_star = m.youngs_modulus / (2.0 * (1.0 - m.poisson_ratio * m.poisson_ratio));
  const double mass = m.density * std::numbers::pi * dp * dp * dp / 6.0;
  return fraction * hertz_collision_time(mass / 2.0, dp / 4.0, e_star, v);
}

inline SimulationConfig config_with_dt(double dt) {
  SimulationConfig c;
  c.dt = dt;
  return c;
}

}  // namespace dem::testing
