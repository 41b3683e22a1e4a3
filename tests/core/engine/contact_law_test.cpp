/** @file
 * @brief The contact law against closed forms, in both dimensions: head-on
 *  restitution and Hertz contact time, oblique impact on a wall (sliding,
 *  sticking, and the micro-slip between them), a sphere rolling or sliding
 *  down a frictional incline.
 */
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/engine/impact.hpp"
#include "dims.hpp"
#include "engine_setup.hpp"

namespace dem {
namespace {

using testing::dp;
using testing::vec;

DEM_TYPED_SUITE(ContactLaw);

/// Head-on collision of two free particles at relative speed v: measured
/// restitution and contact duration.
template <int Dim>
std::pair<double, double> head_on(double e, double v) {
  const double dt = testing::fine_dt(v);
  const ImpactResult r = head_on_impact<Dim>(testing::one_species(e, 0.5), 0, dp, 0, dp, false, v, dt);
  return {r.restitution, r.duration};
}

TYPED_TEST(ContactLaw, HeadOnRestitutionIsTheOneAskedFor) {
  constexpr int Dim = TypeParam::value;
  for (double e : {0.1, 0.5, 0.9})
    for (double v : {0.01, 0.1, 1.0}) {
      const auto [measured, duration] = head_on<Dim>(e, v);
      EXPECT_NEAR(measured, e, 0.02 * e) << "e " << e << " v " << v;
    }
}

/// Steps particle 0 through one impact on the plane y = 0, until it leaves.
template <int Dim>
void run_one_wall_impact(Simulation<Dim>& sim) {
  bool touched = false;
  for (long s = 0; s < 200000; ++s) {
    sim.step();
    const bool contact = sim.particles().x[0][1] < 0.5 * dp;
    touched = touched || contact;
    if (touched && !contact) return;
  }
  FAIL() << "the particle did not leave the wall";
}

TYPED_TEST(ContactLaw, WallRestitutionIsTheWallPairs) {
  constexpr int Dim = TypeParam::value;
  // Species 0 the particle, 1 the wall: the wall's pair has its own e.
  for (double e : {0.2, 0.7})
    for (double v : {0.05, 0.5}) {
      InteractionTable table(2);
      PairProperties wall_pair;
      wall_pair.restitution = e;
      table.set_pair(0, 1, wall_pair);
      Simulation<Dim> sim(SimulationBox<Dim>{}, table, testing::config_with_dt(testing::fine_dt(v)));
      sim.add_particle(vec<Dim>(0.0, 0.501 * dp), vec<Dim>(0.0, -v), dp, 0);
      sim.add_wall(PlaneWall{1, 0.0, 1, 1});
      run_one_wall_impact(sim);
      EXPECT_NEAR(sim.particles().v[0][1] / v, e, 0.02 * e) << "e " << e << " v " << v;
    }
}

TYPED_TEST(ContactLaw, ElasticContactLastsTheHertzTime) {
  constexpr int Dim = TypeParam::value;
  const Material m;
  const double e_star = m.youngs_modulus / (2.0 * (1.0 - m.poisson_ratio * m.poisson_ratio));
  const double mass = m.density * std::numbers::pi * dp * dp * dp / 6.0;
  for (double v : {0.01, 0.1, 1.0}) {
    // Hertz: t_c = 2.9432 delta_max / v, delta_max = (5 m* v^2 / (4 K))^{2/5},
    // K = 4/3 E* sqrt(R*) (Johnson, Contact Mechanics, 11.2).
    const double k = 4.0 / 3.0 * e_star * std::sqrt(dp / 4.0);
    const double delta_max = std::pow(5.0 * (mass / 2.0) * v * v / (4.0 * k), 0.4);
    const double t_c = 2.9432 * delta_max / v;
    const auto [measured, duration] = head_on<Dim>(0.999, v);
    EXPECT_NEAR(duration, t_c, 0.05 * t_c) << "v " << v;
    EXPECT_NEAR(measured, 0.999, 0.002);
  }
}

/// A particle resting on a plane wall y = 0 under gravity tilted by theta.
template <int Dim>
double incline_acceleration(double theta_deg, double mu, Inertia inertia) {
  const double dt = 2e-6;
  SimulationConfig c = testing::config_with_dt(dt);
  c.inertia = inertia;
  SimulationBox<Dim> box;
  Simulation<Dim> sim(box, testing::one_species(0.5, mu), c);
  sim.add_particle(vec<Dim>(0.0, 0.5 * dp), vec<Dim>(0.0, 0.0), dp, 0);
  sim.add_wall(PlaneWall{1, 0.0, 1, 0});
  sim.set_gravity(9.81, 0.0);
  sim.run(20000);  // settle on the plane
  sim.set_gravity(9.81, theta_deg * std::numbers::pi / 180.0);
  sim.run(5000);
  const double v1 = sim.particles().v[0][0];
  const double t1 = sim.time();
  sim.run(50000);
  return (sim.particles().v[0][0] - v1) / (sim.time() - t1);
}

TYPED_TEST(ContactLaw, SphereRollsWithoutSlipOnAFrictionalIncline) {
  constexpr int Dim = TypeParam::value;
  const double theta = 20.0, g = 9.81, s = std::sin(theta * std::numbers::pi / 180.0);
  // mu = 0.5 > 2/7 tan(20 deg) = 0.104: rolling, a = 5/7 g sin(theta).
  EXPECT_NEAR(incline_acceleration<Dim>(theta, 0.5, Inertia::sphere), 5.0 / 7.0 * g * s,
              0.01 * g * s);
}

TYPED_TEST(ContactLaw, SphereSlidesBelowTheFrictionThreshold) {
  constexpr int Dim = TypeParam::value;
  const double theta = 20.0, g = 9.81;
  const double s = std::sin(theta * std::numbers::pi / 180.0);
  const double c = std::cos(theta * std::numbers::pi / 180.0);
  const double mu = 0.05;  // below 2/7 tan(theta) = 0.104
  EXPECT_NEAR(incline_acceleration<Dim>(theta, mu, Inertia::sphere), g * (s - mu * c),
              0.01 * g * s);
}

TEST(ContactLaw2D, DiscInertiaRollsAtTwoThirds) {
  const double theta = 20.0, g = 9.81, s = std::sin(theta * std::numbers::pi / 180.0);
  EXPECT_NEAR(incline_acceleration<2>(theta, 0.5, Inertia::disc), 2.0 / 3.0 * g * s,
              0.01 * g * s);
}

/// Oblique impact of a non-spinning particle on the plane y = 0 with e = 1.
template <int Dim>
struct Rebound {
  double vx, vy, omega, mass, inertia;
};

template <int Dim>
Rebound<Dim> oblique_impact(double vt, double vn, double mu, double dt_fraction = 1.0 / 200.0) {
  const double dt = testing::fine_dt(vn, dt_fraction);
  Simulation<Dim> sim(SimulationBox<Dim>{}, testing::one_species(1.0, mu), testing::config_with_dt(dt));
  sim.add_particle(vec<Dim>(0.0, 0.51 * dp), vec<Dim>(vt, -vn), dp, 0);
  sim.add_wall(PlaneWall{1, 0.0, 1, 0});
  run_one_wall_impact(sim);
  const auto& p = sim.particles();
  double omega_z;
  if constexpr (Dim == 2) omega_z = p.w[0];
  else omega_z = p.w[0][2];
  return {p.v[0][0], p.v[0][1], omega_z, 1.0 / p.inv_mass[0], 1.0 / p.inv_inertia[0]};
}

TYPED_TEST(ContactLaw, ObliqueImpactSlidingFollowsCoulomb) {
  constexpr int Dim = TypeParam::value;
  const double vn = 0.1, vt = 1.0, mu = 0.3, r = dp / 2.0;
  // Gross sliding (vt/vn = 10 > 2 mu (1 + 1/kappa) = 2.1): tangential impulse mu J_n.
  const Rebound<Dim> b = oblique_impact<Dim>(vt, vn, mu);
  EXPECT_NEAR(b.vy, vn, 1e-3 * vn);  // e = 1
  EXPECT_NEAR(b.vx, vt - mu * 2.0 * vn, 2e-3 * vt);
  EXPECT_NEAR(b.omega, -mu * 2.0 * vn * b.mass * r / b.inertia, 5e-3 * std::abs(b.omega));
}

/// Independent reference for the oblique impact: the same law (e = 1) for a
/// particle on a plane, integrated by RK4 with a step 50 times finer than
/// the engine's. State: y, vy, x, vx, omega_z, xi (tangential displacement
/// of the contact, dxi/dt = slip velocity v_x + r omega_z). Hertz normal
/// force; Mindlin spring F_t = -k_t xi, k_t = 8 G* sqrt(R* delta), capped at
/// mu F_n, and while it is capped xi is truncated to mu F_n / k_t after each
/// step (the engine's rule; mu = infinity: no cap).
struct ReboundReference {
  double vx, vy, omega;
  double slip_fraction;  ///< share of the contact time spent at the cap
};

ReboundReference oblique_reference(double vt, double vn, double mu, double mass, double inertia,
                                   double dt) {
  const Material m;
  // The wall has the particle's material: E* = E / (2 (1 - nu^2)),
  // G* = E / (4 (2 - nu)(1 + nu)).
  const double nu = m.poisson_ratio;
  const double e_star = m.youngs_modulus / (2.0 * (1.0 - nu * nu));
  const double g_star = m.youngs_modulus / (4.0 * (2.0 - nu) * (1.0 + nu));
  const double r = dp / 2.0;
  using State = std::array<double, 6>;
  auto normal_force = [&](double overlap) {
    return 4.0 / 3.0 * e_star * std::sqrt(r) * std::pow(overlap, 1.5);
  };
  auto stiffness = [&](double overlap) { return 8.0 * g_star * std::sqrt(r * overlap); };
  auto rhs = [&](const State& s) {
    const double overlap = std::max(0.0, r - s[0]);
    const double cap = overlap > 0.0 ? mu * normal_force(overlap) : 0.0;
    const double ft = -std::clamp(stiffness(overlap) * s[5], -cap, cap);
    const double v_cp = s[3] + r * s[4];
    return State{s[1], normal_force(overlap) / mass, s[3], ft / mass, r * ft / inertia,
                 overlap > 0.0 ? v_cp : 0.0};
  };
  State s{0.5 * dp, -vn, 0.0, vt, 0.0, 0.0};
  const double h = dt / 50.0;
  bool touched = false;
  long n_contact = 0, n_slip = 0;
  for (long k = 0; k < 10000000; ++k) {
    auto add = [](const State& a, const State& b, double c) {
      State o;
      for (int i = 0; i < 6; ++i) o[i] = a[i] + c * b[i];
      return o;
    };
    const State k1 = rhs(s), k2 = rhs(add(s, k1, h / 2)), k3 = rhs(add(s, k2, h / 2)),
                k4 = rhs(add(s, k3, h));
    for (int i = 0; i < 6; ++i) s[i] += h / 6.0 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
    const double overlap = r - s[0];
    if (overlap > 0.0) {  // Coulomb: the spring holds at most mu F_n
      const double xi_max = mu * normal_force(overlap) / stiffness(overlap);
      ++n_contact;
      if (std::abs(s[5]) > xi_max) {
        s[5] = std::copysign(xi_max, s[5]);
        ++n_slip;
      }
    }
    touched = touched || overlap > 0.0;
    if (touched && overlap <= 0.0) break;
  }
  const double slip_fraction =
      n_contact > 0 ? static_cast<double>(n_slip) / static_cast<double>(n_contact) : 0.0;
  return {s[3], s[1], s[4], slip_fraction};
}

TYPED_TEST(ContactLaw, ObliqueImpactStickingFollowsTheMindlinSpring) {
  constexpr int Dim = TypeParam::value;
  const double vn = 0.1, r = dp / 2.0, mu = 10.0;
  const double no_cap = std::numeric_limits<double>::infinity();
  for (double vt : {0.02, 0.1}) {
    // mu large: no sliding. The rebound is the small remainder of a
    // tangential oscillation: a finer step than elsewhere.
    const double dt = testing::fine_dt(vn, 1.0 / 1000.0);
    const Rebound<Dim> b = oblique_impact<Dim>(vt, vn, mu, 1.0 / 1000.0);
    const auto ref = oblique_reference(vt, vn, no_cap, b.mass, b.inertia, dt);
    // With this mu the reference stays below the cap (but for the last
    // instants, where mu F_n / k_t ~ delta vanishes): the spring alone acts.
    EXPECT_LT(oblique_reference(vt, vn, mu, b.mass, b.inertia, dt).slip_fraction, 0.01) << vt;
    EXPECT_NEAR(b.vx, ref.vx, 1e-3 * vt) << vt;
    EXPECT_NEAR(b.vy, ref.vy, 1e-3 * vn) << vt;
    EXPECT_NEAR(b.omega * r, ref.omega * r, 2.5e-3 * vt) << vt;
    // Angular momentum about the contact point: m v_x - (I / r) omega_z.
    EXPECT_NEAR(b.mass * b.vx - b.inertia / r * b.omega, b.mass * vt, 1e-6 * b.mass * vt);
  }
}

TYPED_TEST(ContactLaw, ObliqueImpactWithMicroSlipFollowsMindlinAndCoulomb) {
  constexpr int Dim = TypeParam::value;
  // mu = 0.3, where the spring and the Coulomb cap both act. From the
  // reference: vt/vn = 0.2 sticks (the initial force ratio
  // 6 (G*/E*) vt/vn = 0.24 is below mu) over the first 88 % of the contact,
  // then micro-slips while F_n falls; vt/vn = 0.5 and 1.0 (transition)
  // slip, stick, and slip again near the end. Gross sliding starts at
  // vt/vn = 2 mu (1 + 1/kappa) = 2.1 (ObliqueImpactSlidingFollowsCoulomb).
  const double vn = 0.1, mu = 0.3, r = dp / 2.0;
  const double no_cap = std::numeric_limits<double>::infinity();
  const double dt = testing::fine_dt(vn);
  for (double vt : {0.02, 0.05, 0.1}) {
    // Engine and reference agree to 0.3 % of vt (measured, dt = t_c/200):
    // 1 % of vt. Dropping the truncation of the spring at the cap moves the
    // transition cases by 17-51 % of vt (the sticking one by 0.7 %),
    // ignoring the cap moves every case by 4-90 %.
    const double tol = 0.01 * vt;
    const Rebound<Dim> b = oblique_impact<Dim>(vt, vn, mu);
    const auto ref = oblique_reference(vt, vn, mu, b.mass, b.inertia, dt);
    // The case tells the law apart from either limit: the contact is at the
    // cap for part of its time only (12 %, 55 %, 67 %), and the spring alone
    // (no cap) or gross sliding (impulse mu J_n) end further from the
    // reference than three tolerances.
    EXPECT_GT(ref.slip_fraction, 0.05) << vt;
    EXPECT_LT(ref.slip_fraction, 0.9) << vt;
    const auto spring_only = oblique_reference(vt, vn, no_cap, b.mass, b.inertia, dt);
    const double off_spring_only =
        std::max(std::abs(spring_only.vx - ref.vx), r * std::abs(spring_only.omega - ref.omega));
    EXPECT_GT(off_spring_only, 3.0 * tol) << vt;
    const double sliding_vx = vt - mu * 2.0 * vn;
    EXPECT_GT(std::abs(sliding_vx - ref.vx), 3.0 * tol) << vt;
    EXPECT_NEAR(b.vx, ref.vx, tol) << vt;
    EXPECT_NEAR(b.omega * r, ref.omega * r, tol) << vt;
    EXPECT_NEAR(b.vy, ref.vy, 1e-3 * vn) << vt;  // e = 1
  }
}

TYPED_TEST(ContactLaw, ObliqueImpactSlidingConservesContactAngularMomentum) {
  constexpr int Dim = TypeParam::value;
  const double r = dp / 2.0;
  for (double vt : {0.05, 0.2, 1.0}) {
    const Rebound<Dim> b = oblique_impact<Dim>(vt, 0.1, 0.3);
    EXPECT_NEAR(b.mass * b.vx - b.inertia / r * b.omega, b.mass * vt, 1e-6 * b.mass * vt) << vt;
  }
}

}  // namespace
}  // namespace dem
