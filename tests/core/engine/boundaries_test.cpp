/** @file
 * @brief Periodic boundaries, fixed particles, species-pair properties and
 *  blow-up detection, in both dimensions.
 */
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/common/errors.hpp"
#include "dims.hpp"
#include "engine_setup.hpp"

namespace dem {
namespace {

using testing::DimNames;
using testing::Dims;
using testing::dp;
using testing::vec;

template <class D>
class Boundaries : public ::testing::Test {};
TYPED_TEST_SUITE(Boundaries, Dims, DimNames);

template <int Dim>
SimulationBox<Dim> chute_box(double length) {
  typename DimTraits<Dim>::Vec l = DimTraits<Dim>::Vec::Constant(length);
  return SimulationBox<Dim>::chute(l);
}

/// Two particles pressed together and sheared, their pair starting at `x0`.
template <int Dim>
Simulation<Dim> sheared_pair(double x0, double length) {
  Simulation<Dim> sim(chute_box<Dim>(length), testing::one_species(0.5, 0.5),
                      testing::config_with_dt(1e-6));
  const double z = Dim == 3 ? 0.3 * length : 0.0;
  sim.add_particle(vec<Dim>(x0, 0.0, z), vec<Dim>(0.05, 0.0, 0.0), dp, 0);
  sim.add_particle(vec<Dim>(x0 + 0.999 * dp * std::cos(0.3), 0.999 * dp * std::sin(0.3), z),
                   vec<Dim>(0.05, -0.002, 0.0), dp, 0);
  if constexpr (Dim == 2) sim.particles().w[1] = 30.0;
  else sim.particles().w[1] = DimTraits<3>::Omega(0.0, 0.0, 30.0);
  return sim;
}

TYPED_TEST(Boundaries, ContactsAcrossThePeriodicBoundaryMatchTheInterior) {
  constexpr int Dim = TypeParam::value;
  const double length = 10 * dp;
  Simulation<Dim> inside = sheared_pair<Dim>(4.0 * dp, length);
  Simulation<Dim> across = sheared_pair<Dim>(length - 0.6 * dp, length);  // pair straddles x = L
  for (int k = 0; k < 30; ++k) {  // still in contact
    inside.step();
    across.step();
  }
  const auto& a = inside.particles();
  const auto& b = across.particles();
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR((a.f[i] - b.f[i]).norm(), 0.0, 1e-9 * a.f[i].norm());
    EXPECT_NEAR((a.v[i] - b.v[i]).norm(), 0.0, 1e-9 * a.v[i].norm());
  }
  EXPECT_GT(inside.contact_stats().n_contacts, 0u);
}

TYPED_TEST(Boundaries, ParticleCrossingTheBoundaryKeepsItsContactHistory) {
  constexpr int Dim = TypeParam::value;
  const double length = 10 * dp;
  // The pair drifts at 0.05 m/s over 0.02 s = 1e-3 m, from just left of the
  // boundary to beyond it: several rebuilds and wraps while in contact.
  Simulation<Dim> inside = sheared_pair<Dim>(4.0 * dp, length);
  Simulation<Dim> across = sheared_pair<Dim>(length - 1.05 * dp, length);
  for (int k = 0; k < 20000; ++k) {
    inside.step();
    across.step();
  }
  EXPECT_GT(across.neighbor_list().n_builds(), 2);
  const auto& a = inside.particles();
  const auto& b = across.particles();
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR((a.v[i] - b.v[i]).norm(), 0.0, 1e-7 * a.v[i].norm()) << i;
    EXPECT_NEAR(DimTraits<Dim>::squared_norm(a.w[i] - b.w[i]), 0.0,
                1e-12 * (1.0 + DimTraits<Dim>::squared_norm(a.w[i])));
  }
  // the pair did cross: one of its particles was wrapped to the left side
  EXPECT_LT(std::min(b.x[0][0], b.x[1][0]), 0.5 * length);
}

TYPED_TEST(Boundaries, ReorderedListGivesTheSameForces) {
  constexpr int Dim = TypeParam::value;
  const double length = 10 * dp;
  // A sheared pair across the boundary, so that the spring and the image
  // both matter; several steps build up the tangential history.
  Simulation<Dim> sim = sheared_pair<Dim>(length - 0.6 * dp, length);
  sim.run(20);
  ASSERT_GT(sim.contact_stats().n_contacts, 0u);
  Particles<Dim> p = sim.particles();
  NeighborList<Dim> list = sim.neighbor_list();
  Particles<Dim> q = p;
  NeighborList<Dim> reversed = list;
  const std::vector<std::size_t> order{1, 0};  // the pair changes hands
  q.permute(order);
  reversed.permute(order);
  ContactForces<Dim> forces(testing::one_species(0.5, 0.5));
  for (auto* s : {&p, &q})
    for (std::size_t i = 0; i < 2; ++i) {
      s->f[i].setZero();
      s->torque[i] = DimTraits<Dim>::zero_omega();
    }
  forces.compute(p, list, {}, sim.dt());
  forces.compute(q, reversed, {}, sim.dt());
  for (std::size_t k = 0; k < 2; ++k) {
    const std::size_t i = q.id[k];
    EXPECT_NEAR((q.f[k] - p.f[i]).norm(), 0.0, 1e-12 * p.f[i].norm());
    EXPECT_NEAR(DimTraits<Dim>::squared_norm(q.torque[k] - p.torque[i]), 0.0,
                1e-20 * (1.0 + DimTraits<Dim>::squared_norm(p.torque[i])));
  }
}

TYPED_TEST(Boundaries, FixedParticlesNeverMoveAndPairPropertiesApplyToTheirPairs) {
  constexpr int Dim = TypeParam::value;
  InteractionTable table(2);
  PairProperties flow, flow_base;
  flow.restitution = 0.5;
  flow_base.restitution = 0.9;
  flow_base.friction = 0.1;
  table.set_pair(0, 0, flow);
  table.set_pair(0, 1, flow_base);
  table.set_pair(1, 1, flow);
  const double v = 0.3;
  Simulation<Dim> sim(SimulationBox<Dim>{}, table, testing::config_with_dt(testing::fine_dt(v)));
  const auto base_x = vec<Dim>(0.0, 0.0);
  sim.add_particle(base_x, vec<Dim>(0.0, 0.0), dp, 1, true);
  sim.add_particle(vec<Dim>(0.0, 1.01 * dp), vec<Dim>(0.0, -v), dp, 0);  // onto the base particle
  sim.add_particle(vec<Dim>(5 * dp, 0.0), vec<Dim>(0.0, 0.0), dp, 0);     // flow-flow pair
  sim.add_particle(vec<Dim>(5 * dp, 1.01 * dp), vec<Dim>(0.0, -v), dp, 0);
  sim.add_particle(vec<Dim>(10 * dp, 0.0), vec<Dim>(0.0, 0.0), dp, 1, true);  // two fixed touching
  sim.add_particle(vec<Dim>(10.5 * dp, 0.0), vec<Dim>(0.0, 0.0), dp, 1, true);
  sim.run(static_cast<long>(2.0 * dp / v / sim.dt()));
  const auto& p = sim.particles();
  EXPECT_EQ(p.x[0], base_x);
  EXPECT_EQ(p.v[0], vec<Dim>(0.0, 0.0));
  EXPECT_EQ(p.x[5], vec<Dim>(10.5 * dp, 0.0));
  // Against a fixed particle the effective mass is the moving one's: e exact.
  EXPECT_NEAR(p.v[1][1] / v, 0.9, 0.02 * 0.9);
  // Flow-flow pair, equal masses: relative velocity reversed times 0.5.
  EXPECT_NEAR((p.v[3][1] - p.v[2][1]) / v, 0.5, 0.02 * 0.5);
  EXPECT_EQ(sim.contact_forces().coefficients(0, 1).mu, 0.1);
  EXPECT_EQ(sim.contact_forces().coefficients(1, 0).mu, 0.1);
  EXPECT_EQ(sim.contact_forces().coefficients(0, 0).mu, 0.5);
}

TYPED_TEST(Boundaries, BlowUpIsCaughtAtItsFirstStepNamingTheParticle) {
  constexpr int Dim = TypeParam::value;
  Simulation<Dim> sim(SimulationBox<Dim>{}, testing::one_species(0.5, 0.5),
                      testing::config_with_dt(5e-4));  // far too large
  sim.add_particle(vec<Dim>(0.0, 0.0), vec<Dim>(1.0, 0.0), dp, 0);
  sim.add_particle(vec<Dim>(1.01 * dp, 0.0), vec<Dim>(-1.0, 0.0), dp, 0);
  EXPECT_FALSE(sim.time_step_warnings().empty());
  try {
    sim.run(100);
    FAIL() << "no blow-up detected";
  } catch (const SimulationError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("step"), std::string::npos) << what;
    EXPECT_NE(what.find("particle"), std::string::npos) << what;
    EXPECT_LT(sim.n_steps(), 5) << what;
  }
}

TYPED_TEST(Boundaries, NonFiniteStateIsCaught) {
  constexpr int Dim = TypeParam::value;
  Simulation<Dim> sim(SimulationBox<Dim>{}, testing::one_species(0.5, 0.5), SimulationConfig{});
  sim.add_particle(vec<Dim>(0.0, 0.0), vec<Dim>(0.0, 0.0), dp, 0);
  sim.add_particle(vec<Dim>(3 * dp, 0.0), vec<Dim>(0.0, 0.0), dp, 0);
  sim.step();
  sim.particles().v[1][0] = std::nan("");
  try {
    sim.step();
    FAIL() << "NaN not detected";
  } catch (const SimulationError& e) {
    EXPECT_NE(std::string(e.what()).find("non-finite"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("particle 1"), std::string::npos) << e.what();
  }
}

TYPED_TEST(Boundaries, DefaultTimeStepIsMarginalForPaperParticles) {
  constexpr int Dim = TypeParam::value;
  Simulation<Dim> sim(SimulationBox<Dim>{}, testing::one_species(0.5, 0.5), SimulationConfig{});
  sim.add_particle(vec<Dim>(0.0, 0.0), vec<Dim>(0.0, 0.0), 0.0025, 0);
  const auto warnings = sim.time_step_warnings();
  ASSERT_FALSE(warnings.empty());
  EXPECT_NE(warnings.front().find("Rayleigh"), std::string::npos);
  Simulation<Dim> fine(SimulationBox<Dim>{}, testing::one_species(0.5, 0.5),
                       testing::config_with_dt(1e-7));
  fine.add_particle(vec<Dim>(0.0, 0.0), vec<Dim>(0.0, 0.0), 0.005, 0);
  EXPECT_TRUE(fine.time_step_warnings().empty());
}

TYPED_TEST(Boundaries, BadParametersAreRefused) {
  constexpr int Dim = TypeParam::value;
  EXPECT_THROW(Simulation<Dim>(SimulationBox<Dim>{}, testing::one_species(0.0, 0.5), SimulationConfig{}),
               InputError);
  EXPECT_THROW(Simulation<Dim>(SimulationBox<Dim>{}, testing::one_species(0.5, -1.0), SimulationConfig{}),
               InputError);
  EXPECT_THROW(Simulation<Dim>(SimulationBox<Dim>{}, testing::one_species(0.5, 0.5),
                               testing::config_with_dt(-1.0)),
               InputError);
  Simulation<Dim> sim(chute_box<Dim>(1.5 * dp), testing::one_species(0.5, 0.5), SimulationConfig{});
  sim.add_particle(vec<Dim>(0.0, 0.0), vec<Dim>(0.0, 0.0), dp, 0);
  EXPECT_THROW(sim.step(), InputError);  // periodic length below twice the range
  EXPECT_THROW(sim.add_wall(PlaneWall{0, 0.0, 1, 0}), InputError);  // x is periodic
}

}  // namespace
}  // namespace dem
