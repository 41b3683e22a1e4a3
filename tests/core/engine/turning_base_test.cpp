/** @file
 * @brief Base particles held in place but free to turn (`--base-spin
 *  free`): a sphere sliding over one sets it spinning, it never
 *  translates, and the torques on the pair come from one contact force;
 *  held whole (`fixed`), it never turns.
 */
#include <gtest/gtest.h>

#include <cmath>

#include "dims.hpp"
#include "engine_setup.hpp"

namespace dem {
namespace {

using testing::dp;
using testing::vec;

DEM_TYPED_SUITE(TurningBase);

/// The z component of an angular velocity (2D: the scalar itself).
template <int Dim>
double spin_z(const typename DimTraits<Dim>::Omega& w) {
  if constexpr (Dim == 3) return w[2];
  else return w;
}

/// A flow sphere (index 0) starting on top of a base sphere (index 1) of
/// half its size, slightly pressed into it and moving along x, without
/// gravity; stepped until they part. `turns`: the base sphere is free to turn.
template <int Dim>
struct SlideOver {
  Simulation<Dim> sim;
  double L0 = 0.0;  ///< angular momentum about the base centre at the start
  explicit SlideOver(bool turns)
      : sim(SimulationBox<Dim>{}, testing::one_species(0.5, 0.5), testing::config_with_dt(1e-7)) {
    const double db = dp / 2.0;
    const double reach = 0.5 * (dp + db);
    sim.add_particle(vec<Dim>(0.0, reach * (1.0 - 1e-4)), vec<Dim>(0.3, 0.0), dp, 0);
    sim.add_particle(vec<Dim>(0.0, 0.0), vec<Dim>(0.0, 0.0), db, 0, true, turns);
    L0 = angular_momentum();
  }
  /// z angular momentum about the base sphere's centre (the origin): the
  /// flow sphere's orbit and spin, and the base sphere's spin.
  double angular_momentum() const {
    const auto& p = sim.particles();
    const double m = 1.0 / p.inv_mass[0];
    const double orbit = m * (p.x[0][0] * p.v[0][1] - p.x[0][1] * p.v[0][0]);
    double spins = spin_z<Dim>(p.w[0]) / p.inv_inertia[0];
    if (p.inv_inertia[1] > 0.0) spins += spin_z<Dim>(p.w[1]) / p.inv_inertia[1];
    return orbit + spins;
  }
  /// Steps to the end of the contact; the largest overlap / (r_i + r_j).
  double run() {
    const auto& p = sim.particles();
    const double reach = p.radius[0] + p.radius[1];
    double worst = 0.0;
    for (long s = 0; s < 2000000 && (p.x[0] - p.x[1]).norm() < reach; ++s) {
      sim.step();
      worst = std::max(worst, 1.0 - (p.x[0] - p.x[1]).norm() / reach);
    }
    EXPECT_GE((p.x[0] - p.x[1]).norm(), reach) << "still in contact";
    return worst;
  }
};

TYPED_TEST(TurningBase, SlidingSphereSetsTheBaseSphereSpinning) {
  constexpr int Dim = TypeParam::value;
  SlideOver<Dim> t(true);
  const double overlap = t.run();
  const auto& p = t.sim.particles();
  // Held in place, turned against the flow sphere's sliding (clockwise about z: negative).
  EXPECT_EQ(p.x[1], vec<Dim>(0.0, 0.0));
  EXPECT_EQ(p.v[1], vec<Dim>(0.0, 0.0));
  const double wb = spin_z<Dim>(p.w[1]), wf = spin_z<Dim>(p.w[0]);
  EXPECT_LT(wb, -1.0) << "the base sphere did not spin up";
  EXPECT_LT(wf, -1.0);
  // One tangential force gives both torques, each with its own radius as
  // lever: I_f w_f / r_f = I_b w_b / r_b, to round-off.
  const double jf = spin_z<Dim>(p.w[0]) / p.inv_inertia[0] / p.radius[0];
  const double jb = spin_z<Dim>(p.w[1]) / p.inv_inertia[1] / p.radius[1];
  EXPECT_NEAR(jf, jb, 1e-12 * std::abs(jf));
  // The pair's angular momentum about the base centre: conserved up to the
  // overlap's share of the lever arms (the engine's lever arm is the
  // radius, LIGGGHTS's convention; LAMMPS's r - delta/2 would conserve it
  // to round-off): |dL| <= overlap/(r_i + r_j) of the spin exchanged.
  // dL/dt = -delta n x F_t, and I_b dw_b = r_b F_t dt: |dL| <= delta_max I_b |w_b| / r_b.
  const double delta_max = overlap * (p.radius[0] + p.radius[1]);
  const double bound = delta_max * std::abs(spin_z<Dim>(p.w[1]) / p.inv_inertia[1]) / p.radius[1];
  EXPECT_LE(std::abs(t.angular_momentum() - t.L0), bound + 1e-15 * std::abs(t.L0));
  EXPECT_GT(overlap, 0.0);
}

TYPED_TEST(TurningBase, HeldBaseSphereNeverTurns) {
  constexpr int Dim = TypeParam::value;
  SlideOver<Dim> t(false);
  t.run();
  const auto& p = t.sim.particles();
  EXPECT_EQ(spin_z<Dim>(p.w[1]), 0.0);
  EXPECT_EQ(p.inv_inertia[1], 0.0);
  EXPECT_EQ(p.x[1], vec<Dim>(0.0, 0.0));
  EXPECT_LT(spin_z<Dim>(p.w[0]), -1.0);
}

/// A turning base sphere takes spin away from the flow: the flow sphere
/// leaves spinning and sliding less than over a held one.
TYPED_TEST(TurningBase, TurningBaseSlowsTheFlowSphereLess) {
  constexpr int Dim = TypeParam::value;
  SlideOver<Dim> held(false), turning(true);
  held.run();
  turning.run();
  EXPECT_GT(turning.sim.particles().v[0][0], held.sim.particles().v[0][0]);
}

}  // namespace
}  // namespace dem
