#pragma once
/** @file
 * @brief The benchmark chute cases: a fixed dense base, flowing particles on
 *  a jittered lattice above it, settled under normal gravity, then tilted.
 */
#include <cmath>
#include <numbers>
#include <random>

#include "core/engine/laws/laws.hpp"
#include "core/engine/simulation.hpp"

namespace dem::bench {

constexpr double d = 0.005;  ///< the paper's d_p, and the base's d (Phi = 1)

/** The neighbour skin of the cases in diameters (bench_engine --skin; 0:
 *  the engine's default, a tenth of the largest diameter). */
inline double& case_skin_d() {
  static double skin_d = 0.0;
  return skin_d;
}

/** Paper time step; particles sorted spatially as in chute runs; the skin of
 *  case_skin_d(). */
inline SimulationConfig config() {
  SimulationConfig c;
  c.reorder_interval = flow_reorder_interval;
  c.skin = case_skin_d() * d;
  return c;
}

/** The contact law of the cases (bench_engine --law): Hertz-Mindlin, the
 *  paper's, or the linear spring-dashpot with Silbert et al.'s stiffness
 *  2e5 m g / d and k_t = 2/7 k_n. */
inline ContactLaw& case_law() {
  static ContactLaw law = ContactLaw::hertz_mindlin;
  return law;
}

/** Species 0: flow, 1: base; paper parameters for both and their pair. */
inline InteractionTable paper_table() {
  InteractionTable t(2);
  if (law_takes_stiffness(case_law())) {
    PairProperties p;
    p.stiffness = 2e5 * particle_mass(d, Material{}.density) * 9.81 / d;
    for (int a = 0; a < 2; ++a)
      for (int b = a; b < 2; ++b) t.set_pair(a, b, p);
  }
  t.set_law(case_law());
  return t;
}

/** @brief The empty chute of `n_x` x `n_z` diameters (n_z ignored in 2D):
 *  box, paper table and bench config, no particles, no gravity. In 3D the
 *  length is the even number of hexagonal rows (sqrt(3)/2 d apart) nearest
 *  to `n_x` d (30 d: 34 rows, 29.44 d), so that the staggered rows close
 *  across the periodic boundary without a seam. */
template <int Dim>
Simulation<Dim> empty_chute(int n_x, int n_z) {
  using Vec = typename DimTraits<Dim>::Vec;
  Vec length = Vec::Constant(1.0);
  const double row = std::sqrt(3.0) / 2.0 * d;
  length[0] = Dim == 3 ? 2.0 * static_cast<double>(std::lround(n_x * d / row / 2.0)) * row : n_x * d;
  if constexpr (Dim == 3) length[2] = n_z * d;
  return Simulation<Dim>(SimulationBox<Dim>::chute(length), paper_table(), config());
}

/** @brief A chute of about `n_x` x `n_z` diameters (empty_chute) over a
 *  fixed close-packed base (a hexagonal layer in 3D, touching discs in 2D),
 *  filled with `n_flow` particles on a lattice of spacing 1.1 d with a small
 *  random jitter and random velocities. Gravity normal to the base. */
template <int Dim>
Simulation<Dim> chute(int n_x, int n_z, std::size_t n_flow, unsigned seed = 1) {
  using Vec = typename DimTraits<Dim>::Vec;
  Simulation<Dim> sim = empty_chute<Dim>(n_x, n_z);
  const Vec length = sim.box().length;
  const double row = std::sqrt(3.0) / 2.0 * d;
  // Base: centroids at y = -d/2, top at y = 0.
  if constexpr (Dim == 3) {
    const int n_rows = static_cast<int>(std::round(length[0] / row));
    for (int r = 0; r < n_rows; ++r)
      for (int k = 0; k < n_z; ++k)
        sim.add_particle(Vec(r * row, -d / 2.0, (k + 0.5 * (r % 2)) * d), Vec::Zero(), d, 1, true);
  } else {
    for (int k = 0; k < n_x; ++k) sim.add_particle(Vec(k * d, -d / 2.0), Vec::Zero(), d, 1, true);
  }
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double s = 1.1 * d;
  const int nx = static_cast<int>(length[0] / s);
  const int nz = Dim == 3 ? static_cast<int>(length[2] / s) : 1;
  for (std::size_t k = 0; k < n_flow; ++k) {
    const std::size_t layer = k / (nx * nz), in = k % (nx * nz);
    Vec x, v;
    x[0] = (in % nx + 0.5) * s + 0.02 * d * u(rng);
    x[1] = (layer + 0.6) * s + 0.02 * d * u(rng);
    if constexpr (Dim == 3) x[2] = (in / nx + 0.5) * s + 0.02 * d * u(rng);
    for (int a = 0; a < Dim; ++a) v[a] = 0.05 * u(rng);
    sim.add_particle(x, v, d, 0);
  }
  sim.set_gravity(9.81, 0.0);
  return sim;
}

}  // namespace dem::bench
