/** @file
 * @brief Conservation laws and reproducibility of the engine, in both
 *  dimensions: energy and momentum of an elastic frictionless periodic box,
 *  bitwise repeatable runs.
 */
#include <gtest/gtest.h>

#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "core/common/errors.hpp"
#include "core/engine/motion_record.hpp"
#include "core/engine/velocity_verlet.hpp"
#include "core/io/checkpoint.hpp"
#include "dims.hpp"
#include "engine_setup.hpp"

namespace dem {
namespace {

using testing::dp;
using testing::RestoreThreads;
using testing::vec;

/// Where two particle states first differ, bitwise (id, position,
/// velocity, force, spin), or "" when they are the same.
template <int Dim>
std::string first_difference(const Particles<Dim>& a, const Particles<Dim>& b) {
  if (a.size() != b.size())
    return "particle counts " + std::to_string(a.size()) + " and " + std::to_string(b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    const char* what = a.id[i] != b.id[i]  ? "id"
                       : a.x[i] != b.x[i]  ? "position"
                       : a.v[i] != b.v[i]  ? "velocity"
                       : a.f[i] != b.f[i]  ? "force"
                       : DimTraits<Dim>::squared_norm(a.w[i] - b.w[i]) != 0.0 ? "spin"
                                                                               : nullptr;
    if (what) return std::string(what) + " of particle " + std::to_string(i);
  }
  return "";
}

DEM_TYPED_SUITE(Conservation);

/// A dense, fully periodic box of particles on a jittered lattice with random
/// velocities (no gravity).
template <int Dim>
Simulation<Dim> periodic_gas(double e, double mu, double dt, int per_side, unsigned seed,
                             int reorder_interval = 0) {
  SimulationBox<Dim> box;
  const double spacing = 1.02 * dp;
  box.length = DimTraits<Dim>::Vec::Constant(per_side * spacing);
  box.periodic.fill(true);
  SimulationConfig config = testing::config_with_dt(dt);
  config.reorder_interval = reorder_interval;
  Simulation<Dim> sim(box, testing::one_species(e, mu), config);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int n = Dim == 2 ? per_side * per_side : per_side * per_side * per_side;
  for (int k = 0; k < n; ++k) {
    typename DimTraits<Dim>::Vec x, v;
    int rest = k;
    for (int a = 0; a < Dim; ++a, rest /= per_side) {
      x[a] = (rest % per_side + 0.5) * spacing + 0.005 * dp * u(rng);
      v[a] = 0.1 * u(rng);
    }
    sim.add_particle(x, v, dp, 0);
  }
  return sim;
}

template <int Dim>
typename DimTraits<Dim>::Vec momentum(const Particles<Dim>& p) {
  typename DimTraits<Dim>::Vec m = DimTraits<Dim>::Vec::Zero();
  for (std::size_t i = 0; i < p.size(); ++i) m += p.v[i] / p.inv_mass[i];
  return m;
}

TYPED_TEST(Conservation, ElasticFrictionlessBoxConservesEnergyAndMomentum) {
  constexpr int Dim = TypeParam::value;
  const double dt = 1e-6;
  Simulation<Dim> sim = periodic_gas<Dim>(1.0, 0.0, dt, Dim == 2 ? 18 : 7, 1);
  ASSERT_GE(sim.particles().size(), 300u);
  const double e0 = sim.energy().total();
  const auto p0 = momentum(sim.particles());
  double scale = 0.0;
  for (std::size_t i = 0; i < sim.particles().size(); ++i)
    scale += sim.particles().v[i].norm() / sim.particles().inv_mass[i];
  sim.run(100000);
  const Energy e1 = sim.energy();
  EXPECT_GT(sim.neighbor_list().n_builds(), 10);  // particles did move around
  EXPECT_LT(std::abs(e1.total() - e0) / e0, 1e-4);
  EXPECT_LT((momentum(sim.particles()) - p0).norm(), 1e-12 * scale);
}

TYPED_TEST(Conservation, FrictionalInelasticBoxConservesMomentumAndLosesEnergy) {
  constexpr int Dim = TypeParam::value;
  Simulation<Dim> sim = periodic_gas<Dim>(0.5, 0.5, 2e-6, Dim == 2 ? 12 : 5, 2);
  const double e0 = sim.energy().total();
  const auto p0 = momentum(sim.particles());
  double scale = 0.0;
  for (std::size_t i = 0; i < sim.particles().size(); ++i)
    scale += sim.particles().v[i].norm() / sim.particles().inv_mass[i];
  double previous = e0;
  for (int k = 0; k < 10; ++k) {
    sim.run(2000);
    const double now = sim.energy().total();
    EXPECT_LE(now, previous * (1.0 + 1e-9));
    previous = now;
  }
  EXPECT_LT(previous, 0.9 * e0);
  EXPECT_LT((momentum(sim.particles()) - p0).norm(), 1e-12 * scale);
}

TYPED_TEST(Conservation, FastUniformMotionIsNoBlowUpAndChangesNothingRelative) {
  // Galilean invariance: the frictional, inelastic periodic gas moving as a
  // whole at U, 0.08 d per step (faster than half the skin per step, so the
  // list is rebuilt at every step; below the blow-up test's 0.1 d), collides
  // exactly as at rest. A contact missed by the list, or a blow-up test on
  // speed alone, fails it.
  constexpr int Dim = TypeParam::value;
  const double dt = 2e-6;
  const double u_plug = 0.08 * dp / dt;  // 200 m/s
  const int per_side = Dim == 2 ? 12 : 5;
  Simulation<Dim> rest = periodic_gas<Dim>(0.5, 0.5, dt, per_side, 4);
  Simulation<Dim> moving = periodic_gas<Dim>(0.5, 0.5, dt, per_side, 4);
  for (auto& v : moving.particles().v) v[0] += u_plug;
  const long steps = 3000;
  const long builds_before = moving.neighbor_list().n_builds();
  rest.run(steps);
  moving.run(steps);
  EXPECT_GE(moving.neighbor_list().n_builds() - builds_before, steps);  // one per step
  EXPECT_GT(rest.contact_stats().n_contacts + 0u, 0u);
  double worst = 0.0, scale = 0.0;
  const auto& a = rest.particles();
  const auto& b = moving.particles();
  for (std::size_t i = 0; i < a.size(); ++i) {
    typename DimTraits<Dim>::Vec dv = b.v[i] - a.v[i];
    dv[0] -= u_plug;
    worst = std::max(worst, dv.norm());
    scale = std::max(scale, a.v[i].norm());
  }
  // Round-off of the shifted positions: 1e-7 of the speeds measured.
  EXPECT_LT(worst, 1e-6 * scale) << worst << " m/s of " << scale;
}

TYPED_TEST(Conservation, AParticleJumpingHalfTheOverlapLimitInOneStepIsABlowUp) {
  // blow_up_step: half the overlap limit (0.2) of the smallest diameter,
  // 0.1 d, per step. A lone particle just below it runs; just above it stops
  // the run at the first step, naming the particle and the limit.
  constexpr int Dim = TypeParam::value;
  const double dt = 1e-5;
  for (const double per_step : {0.099, 0.101}) {
    SimulationBox<Dim> box;
    box.length = DimTraits<Dim>::Vec::Constant(20 * dp);
    box.periodic.fill(true);
    Simulation<Dim> sim(box, testing::one_species(0.5, 0.5), testing::config_with_dt(dt));
    sim.add_particle(vec<Dim>(0.0, 0.0), vec<Dim>(per_step * dp / dt, 0.0), dp, 0);
    sim.add_particle(vec<Dim>(0.0, 10 * dp), vec<Dim>(0.0, 0.0), 2 * dp, 0);
    if (per_step < 0.1) {
      EXPECT_NO_THROW(sim.run(10));
      continue;
    }
    try {
      sim.run(10);
      FAIL() << "no blow-up at " << per_step << " d per step";
    } catch (const SimulationError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("more than 0.1 d"), std::string::npos) << what;
      EXPECT_NE(what.find("particle 0 "), std::string::npos) << what;
      EXPECT_EQ(sim.n_steps(), 1) << what;
    }
  }
}

TYPED_TEST(Conservation, SameInputGivesBitwiseIdenticalTrajectories) {
  constexpr int Dim = TypeParam::value;
  Simulation<Dim> a = periodic_gas<Dim>(0.5, 0.5, 2e-6, 6, 3);
  Simulation<Dim> b = periodic_gas<Dim>(0.5, 0.5, 2e-6, 6, 3);
  a.run(3000);
  b.run(3000);
  for (std::size_t i = 0; i < a.particles().size(); ++i) {
    EXPECT_EQ(a.particles().x[i], b.particles().x[i]);
    EXPECT_EQ(a.particles().v[i], b.particles().v[i]);
  }
}

TYPED_TEST(Conservation, RestartOfASortedRunContinuesBitwiseOnTwoThreads) {
  constexpr int Dim = TypeParam::value;
  const int per_side = Dim == 2 ? 48 : 13;  // enough particles for two threads
  const RestoreThreads restore;
  omp_set_num_threads(2);
  // Fast enough (about 1 m/s) for the neighbour list to be rebuilt every few
  // dozen steps, before the save and after it.
  auto gas = [&] {
    Simulation<Dim> s = periodic_gas<Dim>(0.5, 0.5, 2e-6, per_side, 6, 50);
    for (auto& v : s.particles().v) v *= 10.0;
    return s;
  };
  Simulation<Dim> a = gas();
  a.run(120);  // sorted at steps 0, 50 and 100; saved between two list builds
  const long builds_at_save = a.neighbor_list().n_builds();
  EXPECT_GT(builds_at_save, 1);
  ByteWriter out;
  save_simulation(out, a);
  Simulation<Dim> b = gas();
  ByteReader in(out.bytes(), "restart");
  load_simulation(in, b);
  a.run(200);  // sorted again at 150, 200, 250, 300
  b.run(200);
  const auto& pa = a.particles();
  EXPECT_EQ(first_difference(pa, b.particles()), "");
  EXPECT_GT(a.neighbor_list().n_builds(), builds_at_save);
  EXPECT_EQ(a.neighbor_list().n_builds(), b.neighbor_list().n_builds());
  bool sorted = false;
  for (std::size_t i = 0; i < pa.size(); ++i) sorted = sorted || pa.id[i] != i;
  EXPECT_TRUE(sorted);
  EXPECT_GT(a.contact_stats().n_contacts, 20u);
}

// Saved after a particle was added since the last list build: the list's
// state is not of these particles, the restart builds the list afresh at
// its first step, as the saved run does.
TYPED_TEST(Conservation, RestartAfterAnAddedParticleContinuesBitwise) {
  constexpr int Dim = TypeParam::value;
  Simulation<Dim> a = periodic_gas<Dim>(0.5, 0.5, 2e-6, 4, 6);
  a.run(20);
  a.add_particle(DimTraits<Dim>::Vec::Zero(), DimTraits<Dim>::Vec::Zero(), 0.3 * dp, 0);  // between four (eight) of the lattice
  ByteWriter out;
  save_simulation(out, a);
  Simulation<Dim> b = periodic_gas<Dim>(0.5, 0.5, 2e-6, 4, 6);
  ByteReader in(out.bytes(), "restart");
  load_simulation(in, b);
  a.run(50);
  b.run(50);
  EXPECT_EQ(first_difference(a.particles(), b.particles()), "");
}

TYPED_TEST(Conservation, RestartRefusesParticleIdsThatAreNotAPermutation) {
  constexpr int Dim = TypeParam::value;
  for (const bool duplicate : {true, false}) {
    Simulation<Dim> a = periodic_gas<Dim>(0.5, 0.5, 2e-6, 4, 6);
    a.run(5);
    auto& id = a.particles().id;
    id[1] = duplicate ? id[0] : id.size();  // a repeated id, or one beyond the count
    ByteWriter out;
    save_simulation(out, a);
    Simulation<Dim> b = periodic_gas<Dim>(0.5, 0.5, 2e-6, 4, 6);
    ByteReader in(out.bytes(), "restart");
    try {
      load_simulation(in, b);
      ADD_FAILURE() << "a damaged id list was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("not a permutation"), std::string::npos) << e.what();
    }
  }
}

/// A dense chute layer, enough particles for two threads: a fixed row (or
/// layer) of base particles above a plane wall, flowing particles on a
/// compressed lattice above it (touching from the first step), random
/// velocities, gravity tilted by 25 deg, sorted every 40 steps.
template <int Dim>
Simulation<Dim> dense_chute_layer(std::size_t prefetch_from_bytes = default_prefetch_from_bytes) {
  using Vec = typename DimTraits<Dim>::Vec;
  const int nx = Dim == 2 ? 40 : 13, nz = Dim == 2 ? 1 : 13, ny = Dim == 2 ? 54 : 13;
  const double s = 0.995 * dp;
  Vec length = Vec::Ones();
  length[0] = nx * s;
  if constexpr (Dim == 3) length[2] = nz * s;
  SimulationConfig c = testing::config_with_dt(2e-6);
  c.reorder_interval = 40;
  c.prefetch_from_bytes = prefetch_from_bytes;
  Simulation<Dim> sim(SimulationBox<Dim>::chute(length), testing::one_species(0.5, 0.5), c);
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < nx * nz * (ny + 1); ++k) {
    const int layer = k / (nx * nz), in = k % (nx * nz);
    Vec x, v;
    x[0] = (in % nx + 0.5) * s;
    x[1] = layer * s + (layer > 0 ? 0.002 * dp * u(rng) : 0.0);
    if constexpr (Dim == 3) x[2] = (in / nx + 0.5) * s;
    for (int a = 0; a < Dim; ++a) v[a] = layer > 0 ? 0.2 * u(rng) : 0.0;
    sim.add_particle(x, v, dp, 0, layer == 0);
  }
  sim.add_wall(PlaneWall{1, -0.45 * dp, 1, 0});  // touches the base row
  sim.add_wall(PlaneWall{1, 0.52 * dp, 1, 0});   // and the lowest flowing layer
  sim.set_gravity(9.81, 25.0 * std::numbers::pi / 180.0);
  return sim;
}

TYPED_TEST(Conservation, RunIsBitwiseStepByStepOnOneAndTwoThreads) {
  // run() does the last half kick of a step and the first of the next in
  // one pass (VelocityVerlet::kick_drift_reset): the same arithmetic as
  // step(), with walls, a fixed base, sorting and pairs across the threads'
  // ranges.
  constexpr int Dim = TypeParam::value;
  const RestoreThreads restore;
  for (const int threads : {1, 2}) {
    omp_set_num_threads(threads);
    Simulation<Dim> a = dense_chute_layer<Dim>();
    Simulation<Dim> b = dense_chute_layer<Dim>();
    ASSERT_GE(a.particles().size(), 2048u);  // two threads (threads_for)
    a.run(150);
    for (int k = 0; k < 150; ++k) b.step();
    a.run(1);
    b.step();
    const auto& pa = a.particles();
    EXPECT_EQ(first_difference(pa, b.particles()), "") << threads << " threads";
    bool moved = false;
    for (std::size_t i = 0; i < pa.size(); ++i) moved = moved || pa.id[i] != i;
    EXPECT_TRUE(moved);  // sorted on the way
    EXPECT_EQ(a.n_steps(), 151);
    EXPECT_GT(a.contact_stats().n_contacts, pa.size());  // dense: walls and pairs
    const auto& wa = a.contact_forces().wall_springs();
    const auto& wb = b.contact_forces().wall_springs();
    ASSERT_EQ(wa.size(), 2u);
    for (std::size_t w = 0; w < 2; ++w)
      for (std::size_t i = 0; i < pa.size(); ++i) ASSERT_EQ(wa[w][i], wb[w][i]) << "wall " << w;
  }
}

TYPED_TEST(Conservation, KickDriftWritesTheContactPassRecordsOfItsVelocities) {
  // The drift pass writes the law pass's motion records as it goes
  // (Simulation::advance; ContactForces::compute then writes none): each
  // record must be the particle's state after the pass, free, held and
  // turning particles alike, on one and two threads.
  constexpr int Dim = TypeParam::value;
  using Vec = typename DimTraits<Dim>::Vec;
  using R = MotionRecord<Dim>;
  const RestoreThreads restore;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (const int threads : {1, 2}) {
    omp_set_num_threads(threads);
    Particles<Dim> p;
    const std::size_t n = 3000;  // two threads (threads_for)
    for (std::size_t k = 0; k < n; ++k) {
      Vec x, v;
      for (int a = 0; a < Dim; ++a) x[a] = u(rng), v[a] = u(rng);
      const bool fixed = k % 5 == 0;
      const std::size_t i = p.add(x, v, dp * (1.0 + 0.2 * u(rng)), 2500.0, 0, fixed, Inertia::sphere, k % 10 == 0);
      for (int a = 0; a < Dim; ++a) p.f[i][a] = 1e-3 * u(rng);
      if constexpr (Dim == 3)
        for (int a = 0; a < 3; ++a) p.torque[i][a] = 1e-6 * u(rng), p.w[i][a] = 10.0 * u(rng);
      else
        p.torque[i] = 1e-6 * u(rng), p.w[i] = 10.0 * u(rng);
    }
    std::vector<double> records(n * R::stride, -1.0);
    VelocityVerlet<Dim>::kick_drift_reset(p, 1e-5, 2, vec<Dim>(0.0, -9.81), {}, Vec::Zero(), records.data(),
                                          simd_isa());
    std::size_t turning = 0;
    for (std::size_t i = 0; i < n; ++i) {
      double expected[R::stride];
      const double* w;
      if constexpr (Dim == 3) w = p.w[i].data();
      else w = &p.w[i];
      R::write(expected, p.v[i].data(), w, p.radius[i], p.inv_mass[i]);
      for (int s = 0; s < R::stride; ++s)
        ASSERT_EQ(records[i * R::stride + s], expected[s]) << "particle " << i << ", slot " << s;
      turning += p.fixed[i] == Particles<Dim>::turning && DimTraits<Dim>::squared_norm(p.w[i]) > 0.0;
    }
    EXPECT_GT(turning, 0u);  // the turning particles' spins were kicked, and recorded
  }
}

TYPED_TEST(Conservation, NeighbourPrefetchChangesNothing) {
  // The contact pass prefetches the neighbours' data in systems whose
  // working set exceeds SimulationConfig::prefetch_from_bytes (test boxes
  // never do by default): forced on, the trajectory is bitwise the same.
  constexpr int Dim = TypeParam::value;
  const RestoreThreads restore;
  for (const int threads : {1, 2}) {
    omp_set_num_threads(threads);
    Simulation<Dim> off = dense_chute_layer<Dim>();
    Simulation<Dim> on = dense_chute_layer<Dim>(0);
    ASSERT_LT(off.particles().memory_bytes(), default_prefetch_from_bytes);
    off.run(120);
    on.run(120);
    EXPECT_EQ(first_difference(off.particles(), on.particles()), "") << threads << " threads";
    EXPECT_GT(on.contact_stats().n_contacts, off.particles().size());
  }
}

TYPED_TEST(Conservation, BlowUpNamesTheParticleByItsIdAfterSorting) {
  // Sorting changes particle indices; the message must name the particle as
  // the output files do (its id), and give the index beside it.
  constexpr int Dim = TypeParam::value;
  Simulation<Dim> sim = dense_chute_layer<Dim>();
  sim.run(45);  // sorted at step 40
  auto& p = sim.particles();
  std::size_t k = 0;
  while (k < p.size() && (p.fixed[k] || p.id[k] == k)) ++k;
  ASSERT_LT(k, p.size()) << "the sort moved no flowing particle";
  p.v[k][0] = std::nan("");
  try {
    sim.step();
    FAIL() << "NaN not detected";
  } catch (const SimulationError& e) {
    const std::string expected =
        "particle " + std::to_string(p.id[k]) + " (index " + std::to_string(k) + ")";
    EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
  }
}

TYPED_TEST(Conservation, AddingAParticleMidRunKeepsTheContactHistory) {
  // A particle added mid-run, far from the others, changes nothing for them:
  // the list is rebuilt with every spring carried over (also when the new
  // particle is the largest, which widens the automatic skin, a tenth of
  // the largest diameter). Adding it makes the forces be recomputed, with
  // the velocities at the end of the last step (the damping depends on
  // them), so the reference does the same: it adds a far wall instead.
  constexpr int Dim = TypeParam::value;
  const double far = 1.0;  // m above the layer: touches nothing in these steps
  Simulation<Dim> none = dense_chute_layer<Dim>();
  none.run(30);
  none.add_wall(PlaneWall{1, far, -1, 0});
  none.run(30);
  for (const double d : {dp, 2.0 * dp}) {
    Simulation<Dim> added = dense_chute_layer<Dim>();
    added.run(30);
    const double skin = added.neighbor_list().skin();
    added.add_particle(vec<Dim>(0.0, far), vec<Dim>(0.0, 0.0), d, 0);
    EXPECT_EQ(added.neighbor_list().skin() > skin, d > dp);
    added.run(30);
    const auto& a = added.particles();
    const auto& b = none.particles();
    std::vector<std::size_t> index_b(b.size());
    for (std::size_t i = 0; i < b.size(); ++i) index_b[b.id[i]] = i;
    double worst = 0.0, scale = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (a.id[i] >= b.size()) continue;  // the added particle
      const std::size_t j = index_b[a.id[i]];
      worst = std::max(worst, (a.v[i] - b.v[j]).norm());
      scale = std::max(scale, b.v[j].norm());
    }
    // An extra list build (and, with the wider skin, other build steps)
    // wraps positions at other steps: round-off only (1e-14 measured).
    // Springs lost change the velocities by several per cent.
    EXPECT_LT(worst, 1e-9 * scale) << "added d = " << d << ": " << worst << " m/s of " << scale;
    EXPECT_GT(scale, 0.01);
  }
}

TYPED_TEST(Conservation, WallOverlapBlowUpNamesTheDeepestParticle) {
  // Among many particles touching a wall (two threads' ranges), the one
  // pushed deepest is named, with the wall.
  constexpr int Dim = TypeParam::value;
  const RestoreThreads restore;
  omp_set_num_threads(2);
  Simulation<Dim> sim = dense_chute_layer<Dim>();
  auto& p = sim.particles();
  std::size_t deep = 0;  // the last particle of the lowest flowing layer, which the wall touches
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!p.fixed[i] && p.x[i][1] < 1.5 * dp) deep = i;
  ASSERT_GT(deep, 0u);
  // Wall 1 at 0.52 d: overlap 0.325 d, above the 0.2 d limit and above the
  // particle's overlap with the base particle below it (0.305 d).
  p.x[deep][1] -= 0.3 * dp;
  const std::size_t id = p.id[deep];  // the step sorts first: indices change, ids do not
  try {
    sim.step();
    FAIL() << "overlap not detected";
  } catch (const SimulationError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("between particle " + std::to_string(id) + " and wall 1"), std::string::npos) << what;
  }
}

TYPED_TEST(Conservation, ThreadCountChangesOnlyTheRoundOff) {
  constexpr int Dim = TypeParam::value;
  // Enough particles for two threads (threads_for: one per 1024).
  const int per_side = Dim == 2 ? 48 : 13;
  const RestoreThreads restore;
  omp_set_num_threads(1);
  Simulation<Dim> one = periodic_gas<Dim>(0.5, 0.5, 2e-6, per_side, 4);
  one.run(300);
  omp_set_num_threads(2);
  Simulation<Dim> two = periodic_gas<Dim>(0.5, 0.5, 2e-6, per_side, 4);
  two.run(300);
  double worst = 0.0;
  for (std::size_t i = 0; i < one.particles().size(); ++i)
    worst = std::max(worst, (one.particles().v[i] - two.particles().v[i]).norm());
  EXPECT_LT(worst, 1e-10);  // speeds are ~0.1 m/s
  EXPECT_GT(one.contact_stats().n_contacts, 20u);
}

/// A pile on a plane wall under gravity tilted by 25 deg, box periodic along
/// x (and z): long-lasting frictional contacts. A small skin rebuilds the
/// neighbour list (and, with `reorder_interval`, sorts the particles) often.
template <int Dim>
Simulation<Dim> creeping_pile(int reorder_interval, double skin = 0.01 * dp) {
  typename DimTraits<Dim>::Vec length = DimTraits<Dim>::Vec::Constant(8 * dp);
  SimulationConfig c = testing::config_with_dt(2e-6);
  c.skin = skin;
  c.reorder_interval = reorder_interval;
  Simulation<Dim> sim(SimulationBox<Dim>::chute(length), testing::one_species(0.5, 0.5), c);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int nz = Dim == 3 ? 7 : 1;
  for (int k = 0; k < 7 * 5 * nz; ++k) {
    typename DimTraits<Dim>::Vec x;
    x[0] = (k % 7 + 0.5) * 1.12 * dp + 0.01 * dp * u(rng);
    x[1] = (0.6 + (k / 7) % 5) * 1.12 * dp;
    if constexpr (Dim == 3) x[2] = (k / 35 + 0.5) * 1.12 * dp;
    sim.add_particle(x, DimTraits<Dim>::Vec::Zero(), dp, 0);
  }
  sim.add_wall(PlaneWall{1, 0.0, 1, 0});
  sim.set_gravity(9.81, 0.0);
  sim.run(15000);  // settle
  sim.set_gravity(9.81, 25.0 * std::numbers::pi / 180.0);
  return sim;
}

TYPED_TEST(Conservation, SpatialReorderingKeepsTrajectoriesAndContactHistory) {
  constexpr int Dim = TypeParam::value;
  // A skin small enough for several builds in the run (the pile creeps as
  // a whole, which the list's rule follows for long).
  Simulation<Dim> plain = creeping_pile<Dim>(0, 0.003 * dp);
  Simulation<Dim> sorted = creeping_pile<Dim>(1, 0.003 * dp);
  const long builds = sorted.neighbor_list().n_builds();
  plain.run(3000);
  sorted.run(3000);
  const auto& a = plain.particles();
  const auto& b = sorted.particles();
  ASSERT_GT(sorted.neighbor_list().n_builds() - builds, 5);
  ASSERT_GE(plain.contact_stats().n_contacts, a.size() * 9 / 10);  // lasting contacts
  std::vector<std::size_t> where(b.size());
  bool moved = false;
  for (std::size_t k = 0; k < b.size(); ++k) {
    where[b.id[k]] = k;
    moved = moved || b.id[k] != k;
  }
  EXPECT_TRUE(moved);  // the order did change
  double worst = 0.0, speed = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    worst = std::max(worst, (a.v[i] - b.v[where[i]]).norm());
    speed = std::max(speed, a.v[i].norm());
  }
  EXPECT_GT(speed, 1e-3);  // it does flow
  EXPECT_LT(worst, 1e-9 + 1e-8 * speed);
}

TYPED_TEST(Conservation, TheSkinChangesRoundOffOnly) {
  // The skin decides which pairs are listed and when the list is rebuilt,
  // not the forces: a skin thirty times larger (0.3 d against 0.01 d, over
  // ten times fewer builds) gives the same flow to round-off (positions
  // are wrapped into the box at other steps).
  constexpr int Dim = TypeParam::value;
  Simulation<Dim> small = creeping_pile<Dim>(0, 0.01 * dp);
  Simulation<Dim> large = creeping_pile<Dim>(0, 0.3 * dp);
  const long builds_small = small.neighbor_list().n_builds(), builds_large = large.neighbor_list().n_builds();
  small.run(3000);
  large.run(3000);
  EXPECT_GT(builds_small, 10 * builds_large);
  EXPECT_GT(large.neighbor_list().n_entries(), small.neighbor_list().n_entries());
  ASSERT_EQ(small.contact_stats().n_contacts, large.contact_stats().n_contacts);
  const auto& a = small.particles();
  const auto& b = large.particles();
  double worst = 0.0, speed = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a.id[i], b.id[i]);
    worst = std::max(worst, (a.v[i] - b.v[i]).norm());
    speed = std::max(speed, a.v[i].norm());
  }
  EXPECT_GT(speed, 1e-3);  // it does flow
  EXPECT_LT(worst, 1e-9 + 1e-8 * speed);
}

TYPED_TEST(Conservation, ReorderingSortsInLayersAlongTheOpenAxis) {
  // The open axis (y) slowest, then the periodic ones from the last: in a
  // chute, horizontal layers, so that threads' particle ranges meet across
  // one layer only.
  constexpr int Dim = TypeParam::value;
  using Vec = typename DimTraits<Dim>::Vec;
  const int per_side = 8;
  const double spacing = 1.05 * dp;
  SimulationBox<Dim> box;
  box.length = Vec::Constant(per_side * spacing);
  box.periodic.fill(true);
  box.periodic[1] = false;
  SimulationConfig config = testing::config_with_dt(1e-6);
  config.reorder_interval = 1;
  Simulation<Dim> sim(box, testing::one_species(0.5, 0.5), config);
  const int n = Dim == 2 ? per_side * per_side : per_side * per_side * per_side;
  std::vector<int> sites(n);
  for (int k = 0; k < n; ++k) sites[k] = k;
  std::mt19937_64 rng(5);
  std::shuffle(sites.begin(), sites.end(), rng);
  for (const int site : sites) {
    Vec x;
    int rest = site;
    for (int a = 0; a < Dim; ++a, rest /= per_side) x[a] = (rest % per_side + 0.5) * spacing;
    sim.add_particle(x, Vec::Zero(), dp, 0);
  }
  sim.step();  // the first build sorts
  const auto& p = sim.particles();
  Vec lo = p.x[0];
  for (const Vec& x : p.x) lo = lo.cwiseMin(x);
  auto key = [&](std::size_t i) {
    std::array<long, Dim> k{};
    const std::array<int, 3> axes = Dim == 3 ? std::array{1, 2, 0} : std::array{1, 0, 0};  // y, z, x
    for (int a = 0; a < Dim; ++a)
      k[a] = static_cast<long>(std::floor((p.x[i][axes[a]] - lo[axes[a]]) / (2.0 * dp)));
    return k;
  };
  bool moved = false;
  for (std::size_t i = 0; i < p.size(); ++i) {
    moved = moved || p.id[i] != i;
    if (i > 0) {
      EXPECT_LE(key(i - 1), key(i)) << "particles " << i - 1 << " and " << i;
    }
  }
  EXPECT_TRUE(moved);
  EXPECT_LT(key(0), key(p.size() - 1));
}

}  // namespace
}  // namespace dem
