/** @file
 * @brief Rolling resistance (the constant directional torque,
 *  contact_law.hpp) against the rigid-body closed form, in both dimensions
 *  and with both laws: a sphere (or disc) on an incline steeper than
 *  \f$\arctan\mu_r\f$ rolls with \f$a = g(\sin\theta - \mu_r\cos\theta)/(1 +
 *  \kappa)\f$ (\f$\kappa = I/mr^2\f$); on a gentler one a rolling sphere
 *  decelerates at that (negative) rate and stops; at rest it stays.
 */
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "dims.hpp"
#include "engine_setup.hpp"

namespace dem {
namespace {

using testing::dp;
using testing::vec;

constexpr double g = 9.81;

InteractionTable rolling_table(double mu_r, ContactLaw law) {
  InteractionTable t = testing::one_species(0.5, 0.5);
  PairProperties p = t.pair(0, 0);
  p.rolling_friction = mu_r;
  p.stiffness = 6.4e4;
  t.set_pair(0, 0, p);
  t.set_law(law);
  return t;
}

/// A particle settled on the plane y = 0, then on the incline theta with
/// initial stream-wise velocity v0 (rolling: omega = -v0/r about z).
/// Returns the velocity after `t1` and after `t2` seconds.
template <int Dim>
std::pair<double, double> roll(double theta_deg, double mu_r, double v0, double t1, double t2, Inertia inertia,
                               ContactLaw law = ContactLaw::hertz_mindlin) {
  const double dt = 2e-6;
  SimulationConfig c = testing::config_with_dt(dt);
  c.inertia = inertia;
  Simulation<Dim> sim(SimulationBox<Dim>{}, rolling_table(mu_r, law), c);
  sim.add_particle(vec<Dim>(0.0, 0.5 * dp), vec<Dim>(0.0, 0.0), dp, 0);
  sim.add_wall(PlaneWall{1, 0.0, 1, 0});
  sim.set_gravity(g, 0.0);
  sim.run(20000);  // settle on the plane
  auto& p = sim.particles();
  p.v[0][0] = v0;
  if constexpr (Dim == 2) p.w[0] = -v0 / (0.5 * dp);
  else p.w[0][2] = -v0 / (0.5 * dp);
  sim.set_gravity(g, theta_deg * std::numbers::pi / 180.0);
  sim.run(std::lround(t1 / dt));
  const double v1 = sim.particles().v[0][0];
  sim.run(std::lround((t2 - t1) / dt));
  return {v1, sim.particles().v[0][0]};
}

DEM_TYPED_SUITE(RollingResistance);

TYPED_TEST(RollingResistance, AboveItsAngleASphereRollsAtThePredictedAcceleration) {
  constexpr int Dim = TypeParam::value;
  const double mu_r = 0.1, theta = 15.0;
  const double s = std::sin(theta * std::numbers::pi / 180.0), c = std::cos(theta * std::numbers::pi / 180.0);
  for (ContactLaw law : {ContactLaw::hertz_mindlin, ContactLaw::linear}) {
    const auto [v1, v2] = roll<Dim>(theta, mu_r, 0.0, 0.01, 0.11, Inertia::sphere, law);
    const double a = (v2 - v1) / 0.1;
    const double predicted = g * (s - mu_r * c) / 1.4;
    EXPECT_NEAR(a, predicted, 0.01 * predicted) << contact_law_name(law);
    // Without the resistance it would be 5/7 g sin(theta), 37 % more: the test tells them apart.
    EXPECT_GT(std::abs(a - g * s / 1.4), 0.2 * predicted);
  }
}

TYPED_TEST(RollingResistance, BelowItsAngleARollingSphereDeceleratesAndStops) {
  constexpr int Dim = TypeParam::value;
  const double mu_r = 0.1, theta = 3.0, v0 = 0.05;
  const double s = std::sin(theta * std::numbers::pi / 180.0), c = std::cos(theta * std::numbers::pi / 180.0);
  const double predicted = g * (s - mu_r * c) / 1.4;  // < 0
  const auto [v1, v2] = roll<Dim>(theta, mu_r, v0, 0.01, 0.06, Inertia::sphere);
  EXPECT_NEAR((v2 - v1) / 0.05, predicted, 0.02 * std::abs(predicted));
  // Stopped after v0 / |a| = 0.1 s, and stays: no creep.
  const auto [v3, v4] = roll<Dim>(theta, mu_r, v0, 0.3, 0.5, Inertia::sphere);
  EXPECT_LT(std::abs(v3), 1e-3 * v0);
  EXPECT_LT(std::abs(v4), 1e-3 * v0);
}

TYPED_TEST(RollingResistance, BelowItsAngleASphereAtRestStays) {
  constexpr int Dim = TypeParam::value;
  // Without resistance: 5/7 g sin(3 deg) = 0.37 m/s^2, 0.07 m/s after 0.2 s.
  const auto [v1, v2] = roll<Dim>(3.0, 0.1, 0.0, 0.1, 0.2, Inertia::sphere);
  EXPECT_LT(std::abs(v1), 1e-4);
  EXPECT_LT(std::abs(v2), 1e-4);
}

TEST(RollingResistance2D, DiscRollsAtThePredictedAcceleration) {
  const double mu_r = 0.05, theta = 10.0;
  const double s = std::sin(theta * std::numbers::pi / 180.0), c = std::cos(theta * std::numbers::pi / 180.0);
  const auto [v1, v2] = roll<2>(theta, mu_r, 0.0, 0.01, 0.11, Inertia::disc);
  const double predicted = g * (s - mu_r * c) / 1.5;
  EXPECT_NEAR((v2 - v1) / 0.1, predicted, 0.01 * predicted);
}

}  // namespace
}  // namespace dem
