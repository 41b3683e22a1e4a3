/** @file
 * @brief The linear spring–dashpot (laws/linear_spring_dashpot.hpp)
 *  against its closed forms, in both dimensions: the collision time
 *  \f$\pi/\sqrt{k/m^* - (\gamma/2)^2}\f$ and the restitution asked for, at
 *  every impact speed over two decades; the stiffness of a collision time;
 *  energy conserved by the elastic frictionless law (its elastic energy
 *  included); the time-step warning speaks of its own collision time.
 */
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/engine/impact.hpp"
#include "core/engine/laws/linear_spring_dashpot.hpp"
#include "dims.hpp"
#include "engine_setup.hpp"

namespace dem {
namespace {

using testing::dp;
using testing::vec;

constexpr double k_n = 6.4e4;  ///< N/m, about Silbert's 2e5 m g / d for the test particles

InteractionTable linear_table(double e, double mu) {
  InteractionTable t = testing::one_species(e, mu);
  PairProperties p = t.pair(0, 0);
  p.stiffness = k_n;
  t.set_pair(0, 0, p);
  t.set_law(ContactLaw::linear);
  return t;
}

double test_mass() { return Material{}.density * std::numbers::pi * dp * dp * dp / 6.0; }

/// Closed form: t_c = pi / sqrt(k/m* - (gamma/2)^2), gamma = -2 beta sqrt(k/m*).
double closed_form_time(double e, double m_eff) {
  const double beta = damping_ratio_of(e);
  return std::numbers::pi / std::sqrt(k_n / m_eff * (1.0 - beta * beta));
}

/// Head-on collision at relative speed v: restitution and contact duration.
template <int Dim>
std::pair<double, double> head_on(double e, double v) {
  const double dt = closed_form_time(e, test_mass() / 2.0) / 1000.0;
  const ImpactResult r = head_on_impact<Dim>(linear_table(e, 0.5), 0, dp, 0, dp, false, v, dt);
  return {r.restitution, r.duration};
}

DEM_TYPED_SUITE(LinearLaw);

TYPED_TEST(LinearLaw, CollisionTimeAndRestitutionAreTheClosedFormsAtEverySpeed) {
  constexpr int Dim = TypeParam::value;
  for (double e : {0.2, 0.5, 0.9})
    for (double v : {0.01, 0.1, 1.0}) {
      const auto [measured, duration] = head_on<Dim>(e, v);
      const double t_c = closed_form_time(e, test_mass() / 2.0);
      EXPECT_NEAR(measured, e, 0.01 * e) << "e " << e << " v " << v;
      EXPECT_NEAR(duration, t_c, 0.01 * t_c) << "e " << e << " v " << v;
    }
}

TEST(LinearLaw2D3D, StiffnessOfACollisionTimeGivesThatTime) {
  for (double e : {0.1, 0.5, 1.0}) {
    const double m_eff = test_mass() / 2.0, t_c = 1e-4;
    PairProperties p;
    p.restitution = e;
    p.stiffness = LinearSpringDashpot::stiffness_for(t_c, e, m_eff);
    const auto c = LinearSpringDashpot::make(Material{}, Material{}, p);
    EXPECT_NEAR(LinearSpringDashpot::collision_time(c, m_eff, 0.0, 1.0), t_c, 1e-12) << e;
    EXPECT_NEAR(c.k_t, 2.0 / 7.0 * c.k_n, 1e-12 * c.k_n);
  }
}

TYPED_TEST(LinearLaw, ElasticFrictionlessPairConservesEnergyWithItsSpring) {
  constexpr int Dim = TypeParam::value;
  const double v = 0.5;
  const double dt = closed_form_time(1.0, test_mass() / 2.0) / 200.0;
  Simulation<Dim> sim(SimulationBox<Dim>{}, linear_table(1.0, 0.0), testing::config_with_dt(dt));
  sim.add_particle(vec<Dim>(0.0, 0.0), vec<Dim>(0.5 * v, 0.1 * v), dp, 0);
  sim.add_particle(vec<Dim>(dp * 1.0001, 0.0), vec<Dim>(-0.5 * v, 0.0), dp, 0);
  const double e0 = sim.energy().total();
  double worst = 0.0, deepest_elastic = 0.0;
  for (int s = 0; s < 400; ++s) {
    sim.step();
    const Energy e = sim.energy();
    worst = std::max(worst, std::abs(e.total() - e0));
    deepest_elastic = std::max(deepest_elastic, e.elastic);
  }
  EXPECT_GT(deepest_elastic, 0.5 * e0);  // the collision happened, most energy in the spring at its peak
  EXPECT_LT(worst, 1e-4 * e0);
}

TYPED_TEST(LinearLaw, TimeStepWarningNamesTheLinearLawsCollisionTime) {
  constexpr int Dim = TypeParam::value;
  const double t_c = closed_form_time(0.5, test_mass() / 2.0);
  Simulation<Dim> fine(SimulationBox<Dim>{}, linear_table(0.5, 0.5), testing::config_with_dt(0.05 * t_c));
  fine.add_particle(vec<Dim>(0.0, 0.0), vec<Dim>(0.0, 0.0), dp, 0);
  EXPECT_TRUE(fine.time_step_warnings().empty());
  Simulation<Dim> coarse(SimulationBox<Dim>{}, linear_table(0.5, 0.5), testing::config_with_dt(0.2 * t_c));
  coarse.add_particle(vec<Dim>(0.0, 0.0), vec<Dim>(0.0, 0.0), dp, 0);
  const auto w = coarse.time_step_warnings();
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("linear collision time"), std::string::npos) << w[0];
  EXPECT_EQ(w[0].find("Rayleigh"), std::string::npos) << w[0];
  EXPECT_NE(w[0].find("is 20 % of"), std::string::npos) << w[0];
}

// The shortest contact of a moving particle may be with a body that does
// not move: a fixed particle or a wall of a stiffer pair (m* = m there).
TYPED_TEST(LinearLaw, TimeStepWarningCountsTheContactWithAStifferFixedBody) {
  constexpr int Dim = TypeParam::value;
  InteractionTable t = linear_table(0.5, 0.5);
  InteractionTable two(2, Material{}, t.pair(0, 0));
  two.set_law(ContactLaw::linear);
  PairProperties stiff = t.pair(0, 0);
  stiff.stiffness = 100.0 * k_n;
  two.set_pair(0, 1, stiff);
  const double beta = damping_ratio_of(0.5);
  const double t_stiff = std::numbers::pi / std::sqrt(100.0 * k_n / test_mass() * (1.0 - beta * beta));
  const SimulationConfig c = testing::config_with_dt(0.2 * t_stiff);  // 2.8 % of the flow's own pair
  Simulation<Dim> alone(SimulationBox<Dim>{}, two, c);
  alone.add_particle(vec<Dim>(0.0, 0.0), vec<Dim>(0.0, 0.0), dp, 0);
  EXPECT_TRUE(alone.time_step_warnings().empty());
  Simulation<Dim> on_particle(SimulationBox<Dim>{}, two, c);
  on_particle.add_particle(vec<Dim>(0.0, 0.0), vec<Dim>(0.0, 0.0), dp, 0);
  on_particle.add_particle(vec<Dim>(0.0, -2.0 * dp), vec<Dim>(0.0, 0.0), 2.0 * dp, 1, true);
  Simulation<Dim> on_wall(SimulationBox<Dim>{}, two, c);
  on_wall.add_particle(vec<Dim>(0.0, 0.0), vec<Dim>(0.0, 0.0), dp, 0);
  on_wall.add_wall(PlaneWall{1, -dp, 1, 1});
  for (const auto* sim : {&on_particle, &on_wall}) {
    const auto w = sim->time_step_warnings();
    ASSERT_EQ(w.size(), 1u);
    EXPECT_NE(w[0].find("is 20 % of the linear collision time"), std::string::npos) << w[0];
  }
}

TEST(LinearLaw2D3D, TableRefusesAMissingStiffness) {
  InteractionTable t = testing::one_species(0.5, 0.5);
  t.set_law(ContactLaw::linear);
  try {
    t.validate();
    FAIL() << "no stiffness accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("stiffness"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace dem
