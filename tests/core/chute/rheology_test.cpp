/** @file
 * @brief The coarse-grained rheology (core/chute/profiles.hpp): each
 *  contact's force as the pass gave it; a prescribed linear shear has no
 *  temperature; the contact stress integrates to the virial over the depth;
 *  a static bed's stress carries its weight, and its base the whole weight.
 *  The steady flow's balance: bagnold_test.cpp (the quick start's run).
 */
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/chute/profiles.hpp"
#include "core/engine/sampling.hpp"
#include "tests/dims.hpp"
#include "tests/engine_setup.hpp"

namespace dem {
namespace {

using testing::dp;
using testing::vec;

DEM_TYPED_SUITE(Rheology);

/// A bed on the plane y = 0: a row of fixed particles on it, moving ones
/// dropped above, gravity down (tilted by theta_deg).
template <int Dim>
Simulation<Dim> bed(std::size_t n, double theta_deg, double y_max = 12.0 * dp) {
  using Vec = typename DimTraits<Dim>::Vec;
  Vec length = Vec::Constant(6 * dp);
  Simulation<Dim> sim(SimulationBox<Dim>::chute(length), testing::one_species(0.5, 0.5), SimulationConfig{});
  sim.add_wall(PlaneWall{1, 0.0, 1, 0});
  sim.set_gravity(9.81, theta_deg * std::numbers::pi / 180.0);
  for (int i = 0; i < 4; ++i) sim.add_particle(vec<Dim>((0.5 + 1.5 * i) * dp, 0.5 * dp, 3.0 * dp), Vec::Zero(), dp, 0, true);
  InsertionSpec spec;
  spec.n = n;
  spec.d = dp;
  spec.y_min = 1.6 * dp;
  spec.y_max = y_max;
  std::mt19937_64 rng(3);
  EXPECT_EQ(insert_random(sim, spec, rng), n);
  return sim;
}

template <int Dim>
double lateral_measure(const Simulation<Dim>& sim) {
  double a = 1.0;
  for (int k : DimTraits<Dim>::lateral_axes) a *= sim.box().length[k];
  return a;
}

TYPED_TEST(Rheology, ContactForcesAreThoseOfThePass) {
  constexpr int Dim = TypeParam::value;
  Simulation<Dim> sim = bed<Dim>(Dim == 2 ? 20 : 60, 20.0);
  sim.run(30000);  // falling, colliding, sliding on the tilted plane and the fixed row
  const auto contacts = sim.contacts();
  const Particles<Dim>& p = sim.particles();
  std::vector<typename DimTraits<Dim>::Vec> sum(p.size(), DimTraits<Dim>::Vec::Zero());
  std::size_t with_fixed = 0, with_wall = 0;
  for (const auto& c : contacts) {
    sum[c.i] += c.force;
    if (c.j >= 0) sum[c.j] -= c.force;
    with_wall += c.j < 0 ? 1 : 0;
    with_fixed += c.j >= 0 && (p.fixed[c.i] || p.fixed[c.j]) ? 1 : 0;
  }
  ASSERT_GT(contacts.size(), p.size() / 2);
  ASSERT_GT(with_fixed + with_wall, 0u);
  double scale = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) scale = std::max(scale, (p.f[i]).norm());
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.fixed[i]) continue;
    const auto contact_force = (p.f[i] - sim.gravity() / p.inv_mass[i]).eval();
    EXPECT_LT((sum[i] - contact_force).norm(), 1e-9 * scale) << "particle " << i;
  }
}

TYPED_TEST(Rheology, LinearShearHasNoTemperature) {
  constexpr int Dim = TypeParam::value;
  using Vec = typename DimTraits<Dim>::Vec;
  // Apart (no contacts), at distinct heights, moving as v_x = rate y (and v_z = -rate y / 2).
  Vec length = Vec::Constant(300 * dp);
  Simulation<Dim> sim(SimulationBox<Dim>::chute(length), testing::one_species(0.5, 0.5), SimulationConfig{});
  const double rate = 50.0;
  for (int i = 0; i < 140; ++i) {
    const double y = (0.6 + 0.071 * i) * dp;
    sim.add_particle(vec<Dim>(2.0 * dp * i, y, 1.1 * dp * (i % 7)), vec<Dim>(rate * y, 0.0, -0.5 * rate * y), dp, 0);
  }
  const double w = 0.5 * dp;
  ProfileAccumulator<Dim> acc(0.0, 11 * dp, 0.1 * dp, w, lateral_measure(sim));
  acc.add(sim, std::vector<double>(sim.particles().size(), 0.0));
  const Profile prof = acc.profile(dp);
  const double scale = (rate * w) * (rate * w);  // what a fluctuation about the grid point's mean would give
  std::size_t checked = 0;
  for (std::size_t k = 0; k < prof.size(); ++k) {
    if (prof.y[k] < 1.5 * dp || prof.y[k] > 9.5 * dp) continue;
    EXPECT_LT(prof.temperature[k], 1e-9 * scale) << "y " << prof.y[k];
    for (int c = 0; c < n_stress_components; ++c)
      if (stress_component_in(c, Dim)) {
        EXPECT_LT(std::abs(prof.stress_kinetic[c][k]), 1e-9 * scale) << c;
      }
    EXPECT_NEAR(prof.shear_rate[k], rate, 1e-6 * rate);
    ++checked;
  }
  EXPECT_GT(checked, 50u);
  EXPECT_FALSE(prof.has_contact_stress);
}

TYPED_TEST(Rheology, ContactStressIntegratesToTheVirial) {
  constexpr int Dim = TypeParam::value;
  Simulation<Dim> sim = bed<Dim>(Dim == 2 ? 20 : 60, 20.0);
  sim.run(30000);
  const Particles<Dim>& p = sim.particles();
  // The virial along y: sum_i F_a y_i over the moving particles' contact
  // forces, plus the fixed ones' (the wall at y = 0 adds nothing).
  double virial[3] = {0.0, 0.0, 0.0};
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto f = p.fixed[i] ? p.f[i] : (p.f[i] - sim.gravity() / p.inv_mass[i]).eval();
    for (int a = 0; a < Dim; ++a) virial[a] += f[a] * p.x[i][1];
  }
  const double area = lateral_measure(sim), spacing = 0.05 * dp;
  ProfileAccumulator<Dim> acc(-4 * dp, 20 * dp, spacing, 0.5 * dp, area);
  acc.add(sim, std::vector<double>(p.size(), 0.0));
  acc.add_contacts(sim, sim.contacts());
  const Profile prof = acc.profile(dp);
  ASSERT_TRUE(prof.has_contact_stress);
  // The components with a y branch: xy (force x) and yy (force y).
  const int comps[2] = {3, 1};
  for (int a = 0; a < 2; ++a) {
    double integral = 0.0;
    for (std::size_t k = 0; k + 1 < prof.size(); ++k)
      integral += 0.5 * (prof.stress_contact[comps[a]][k] + prof.stress_contact[comps[a]][k + 1]) * spacing;
    EXPECT_NEAR(integral * area, virial[a], 1e-4 * std::abs(virial[1])) << "force axis " << a;
  }
}

TYPED_TEST(Rheology, StaticBedCarriesItsWeight) {
  constexpr int Dim = TypeParam::value;
  const double theta = 15.0;
  Simulation<Dim> sim = bed<Dim>(Dim == 2 ? 50 : 250, theta, Dim == 2 ? 30.0 * dp : 40.0 * dp);
  SettleOptions o;
  o.max_time = 3.0;
  ASSERT_TRUE(settle(sim, o).at_rest);
  const Particles<Dim>& p = sim.particles();
  double top = 0.0, mass = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!p.fixed[i]) top = std::max(top, p.x[i][1]), mass += 1.0 / p.inv_mass[i];
  const double area = lateral_measure(sim);
  ProfileAccumulator<Dim> acc(-2 * dp, top + 3 * dp, 0.1 * dp, 0.5 * dp, area);
  // The settled bed still sways on its tangential springs (no tangential
  // damping): contacts sampled every 3 steps over 0.12 s average it out.
  for (int s = 0; s < 4000; ++s) {
    sim.run(3);
    if (s % 200 == 0) acc.add(sim, std::vector<double>(p.size(), 0.0));
    acc.add_contacts(sim, sim.contacts());
  }
  const Profile prof = acc.profile(dp);
  // The weight above y: rho phi g integrated from y to the top.
  const double g = 9.81, c = std::cos(theta * std::numbers::pi / 180.0), s = std::sin(theta * std::numbers::pi / 180.0);
  std::vector<double> above(prof.size(), 0.0);
  for (std::size_t k = prof.size() - 1; k-- > 0;)
    above[k] = above[k + 1] + 0.5 * (prof.density[k] * prof.phi[k] + prof.density[k + 1] * prof.phi[k + 1]) *
                                  (prof.y[k + 1] - prof.y[k]);
  std::size_t checked = 0;
  for (std::size_t k = 0; k < prof.size(); ++k) {
    if (prof.y[k] < 2.5 * dp || prof.y[k] > top - 2.0 * dp) continue;
    const double weight = above[k] * g;
    EXPECT_NEAR(prof.stress(1, k), weight * c, 0.02 * weight * c) << "syy at y/d_p = " << prof.y[k] / dp;
    EXPECT_NEAR(-prof.stress(3, k), weight * s, 0.03 * weight * s) << "-sxy at y/d_p = " << prof.y[k] / dp;
    ++checked;
  }
  EXPECT_GT(checked, 10u);
  // The base (fixed row and plane) carries all of it.
  const BasalTraction t = acc.basal_traction();
  ASSERT_TRUE(t.measured);
  EXPECT_NEAR(t.normal, mass * g * c / area, 1e-3 * mass * g / area);
  EXPECT_NEAR(t.ratio, s / c, 2e-3);
}

}  // namespace
}  // namespace dem
