/** @file
 * @brief Periodic boundaries, fixed particles, species-pair properties and
 *  blow-up detection, in both dimensions.
 */
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "core/common/errors.hpp"
#include "dims.hpp"
#include "engine_setup.hpp"

namespace dem {
namespace {

using testing::dp;
using testing::vec;

DEM_TYPED_SUITE(Boundaries);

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

/// A pair held in contact between the walls y = 0 and y = H: particle 0 at
/// (x0, ., z0) on the floor, particle 1 on it and under the ceiling, the
/// line of centres tilted from y by 0.25 rad towards x (and, 3D, offset
/// along z by a tenth of its x-y length); overlaps 0.001 d on the walls and
/// 0.002 d between the two. Both drift at 0.3 m/s along x (and 0.2 m/s
/// along z) and particle 1 spins, so the pair's contact rolls and slides: a
/// non-zero tangential spring, held for as long as the walls press (without
/// the ceiling the two part within 40 steps).
template <int Dim>
Simulation<Dim> squeezed_pair(double x0, double z0, double length) {
  Simulation<Dim> sim(chute_box<Dim>(length), testing::one_species(0.5, 0.5),
                      testing::config_with_dt(1e-6));
  const double tilt = 0.25, y0 = 0.499 * dp;
  const double s = 0.998 * dp / std::sqrt(Dim == 3 ? 1.01 : 1.0);  // centre distance 0.998 d
  const auto drift = vec<Dim>(0.3, 0.0, 0.2);
  sim.add_particle(vec<Dim>(x0, y0, z0), drift, dp, 0);
  sim.add_particle(vec<Dim>(x0 + s * std::sin(tilt), y0 + s * std::cos(tilt), z0 + 0.1 * s), drift,
                   dp, 0);
  sim.add_wall(PlaneWall{1, 0.0, 1, 0});
  sim.add_wall(PlaneWall{1, y0 + s * std::cos(tilt) + 0.499 * dp, -1, 0});
  if constexpr (Dim == 2) sim.particles().w[1] = 10.0;
  else sim.particles().w[1] = DimTraits<3>::Omega(0.0, 3.0, 10.0);
  return sim;
}

/// Separation of particle 1 from particle 0, minimum image.
template <int Dim>
typename DimTraits<Dim>::Vec pair_separation(const Simulation<Dim>& sim) {
  typename DimTraits<Dim>::Vec dx = sim.particles().x[1] - sim.particles().x[0];
  for (int a = 0; a < Dim; ++a)
    if (sim.box().periodic[a])
      dx[a] -= sim.box().length[a] * std::round(dx[a] / sim.box().length[a]);
  return dx;
}

/// Largest differences of forces, torques, velocities and angular
/// velocities between two runs of the same particles, relative to scales:
/// the held pair's normal force at its initial overlap (the net force on a
/// held particle is a small remainder of its contact forces), r times it,
/// the largest |v| of the run `a` and that over r (omega alone passes
/// through zero).
template <int Dim>
std::array<double, 4> relative_differences(const Particles<Dim>& a, const Particles<Dim>& b) {
  const Material m;
  const double e_star = m.youngs_modulus / (2.0 * (1.0 - m.poisson_ratio * m.poisson_ratio));
  const double f_scale = 4.0 / 3.0 * e_star * std::sqrt(dp / 4.0) * std::pow(0.002 * dp, 1.5);
  double v2 = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) v2 = std::max(v2, a.v[i].squaredNorm());
  const double w2 = v2 / (0.25 * dp * dp);
  std::array<double, 4> out{};
  for (std::size_t i = 0; i < a.size(); ++i) {
    out[0] = std::max(out[0], (a.f[i] - b.f[i]).norm() / f_scale);
    out[1] = std::max(out[1], std::sqrt(DimTraits<Dim>::squared_norm(a.torque[i] - b.torque[i])) /
                                  (0.5 * dp * f_scale));
    out[2] = std::max(out[2], std::sqrt((a.v[i] - b.v[i]).squaredNorm() / v2));
    out[3] = std::max(out[3], std::sqrt(DimTraits<Dim>::squared_norm(a.w[i] - b.w[i]) / w2));
  }
  return out;
}

TYPED_TEST(Boundaries, ContactsAcrossThePeriodicBoundaryMatchTheInterior) {
  constexpr int Dim = TypeParam::value;
  const double length = 10 * dp, mid = 4.0 * dp;
  // The held pair straddling x = L (particle 1's centre 0.13 d beyond it),
  // in 3D also z = L (0.05 d beyond) and the corner of both, against the
  // same pair in the interior. 100 steps move the pair by 0.006 d: it
  // straddles throughout, its spring built up. Measured: forces and
  // torques agree to 1e-12 of the contact's (round-off of positions near L
  // against the interior's, grown over the steps); a contact missed or
  // given the wrong image is off by order 1.
  struct Case {
    const char* name;
    double x0, z0;
    bool across_x, across_z;
  };
  std::vector<Case> cases{{"x", length - 0.12 * dp, mid, true, false}};
  if constexpr (Dim == 3) {
    cases.push_back({"z", mid, length - 0.05 * dp, false, true});
    cases.push_back({"corner x-z", length - 0.12 * dp, length - 0.05 * dp, true, true});
  }
  auto check = [&](const Case& c) {  // a function: its ASSERTs end one case only
    Simulation<Dim> inside = squeezed_pair<Dim>(mid, mid, length);
    Simulation<Dim> across = squeezed_pair<Dim>(c.x0, c.z0, length);
    double worst_f = 0.0, worst_t = 0.0;
    for (int k = 0; k < 100; ++k) {
      inside.step();
      across.step();
      // Compared only while the pair touches (it does throughout).
      ASSERT_LT(pair_separation(across).norm(), dp) << c.name << " step " << k;
      ASSERT_FALSE(across.neighbor_list().springs(across.particles()).empty())
          << c.name << " step " << k;
      const auto d = relative_differences(inside.particles(), across.particles());
      worst_f = std::max(worst_f, d[0]);
      worst_t = std::max(worst_t, d[1]);
    }
    // Through its periodic image: particle 1 was wrapped to the near side
    // of the box, behind particle 0 along each straddled axis.
    const auto& b = across.particles();
    EXPECT_EQ(b.x[1][0] < b.x[0][0], c.across_x) << c.name;
    if constexpr (Dim == 3) {
      EXPECT_EQ(b.x[1][2] < b.x[0][2], c.across_z) << c.name;
    }
    EXPECT_LT(worst_f, 1e-11) << c.name;
    EXPECT_LT(worst_t, 1e-11) << c.name;
  };
  for (const Case& c : cases) check(c);
}

TYPED_TEST(Boundaries, ParticleCrossingTheBoundaryKeepsItsContactHistory) {
  constexpr int Dim = TypeParam::value;
  const double length = 10 * dp;
  // The held pair from just inside x = L (and z = L) drifts across it over
  // 20000 steps, in contact all along: particle 1 crosses first, so that
  // for thousands of steps the contact acts through a periodic image, then
  // particle 0 follows (in 3D along x, then along z). The spring must
  // survive every rebuild, wrap and change of image: the run matches the
  // same pair in the interior. Measured: 5e-10 of the scales; dropping the
  // spring when the image changes makes it 0.3 to 1.5.
  Simulation<Dim> inside = squeezed_pair<Dim>(4.0 * dp, 4.0 * dp, length);
  Simulation<Dim> across = squeezed_pair<Dim>(length - 0.4 * dp, length - 0.4 * dp, length);
  std::array<double, 4> worst{};
  std::array<std::array<int, 2>, Dim> wraps{};  // per axis and particle
  std::array<long, Dim> straddling{};           // steps with only particle 1 wrapped
  long before = 0, after = 0, apart = 0, no_spring = 0;
  auto x_prev = across.particles().x;
  for (int k = 0; k < 20000; ++k) {
    inside.step();
    across.step();
    const auto& b = across.particles();
    bool all_wrapped = true, none_wrapped = true;
    for (int a : DimTraits<Dim>::lateral_axes) {
      for (int i = 0; i < 2; ++i)
        if (std::abs(b.x[i][a] - x_prev[i][a]) > 0.5 * length) ++wraps[a][i];
      straddling[a] += wraps[a][1] > wraps[a][0] ? 1 : 0;
      all_wrapped = all_wrapped && wraps[a][0] > 0 && wraps[a][1] > 0;
      none_wrapped = none_wrapped && wraps[a][0] == 0 && wraps[a][1] == 0;
    }
    x_prev = b.x;
    before += none_wrapped ? 1 : 0;
    after += all_wrapped ? 1 : 0;
    apart += pair_separation(across).norm() < dp ? 0 : 1;
    no_spring += across.neighbor_list().springs(b).empty() ? 1 : 0;
    const auto d = relative_differences(inside.particles(), b);
    for (int q = 0; q < 4; ++q) worst[q] = std::max(worst[q], d[q]);
  }
  // Each particle crossed once per periodic axis, particle 1 first, with
  // thousands of steps before, through the image, and after.
  for (int a : DimTraits<Dim>::lateral_axes) {
    EXPECT_EQ(wraps[a][0], 1) << "axis " << a;
    EXPECT_EQ(wraps[a][1], 1) << "axis " << a;
    EXPECT_GT(straddling[a], 1000) << "axis " << a;
  }
  EXPECT_GT(before, 1000);
  EXPECT_GT(after, 1000);
  // In contact, with a tangential spring, at every step.
  EXPECT_EQ(apart, 0);
  EXPECT_EQ(no_spring, 0);
  const char* what[] = {"force", "torque", "velocity", "angular velocity"};
  for (int q = 0; q < 4; ++q) EXPECT_LT(worst[q], 5e-9) << what[q];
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

/// Species 0 flow, 1 base: flow-flow (and base-base) pairs e = e_flow,
/// mu = 0.5; flow-base pairs e = 0.9, mu = 0.1 (paper IV.B varies the
/// flow-base pair only).
InteractionTable flow_and_base_table(double e_flow = 0.5) {
  InteractionTable table(2);
  PairProperties flow, flow_base;
  flow.restitution = e_flow;
  flow.friction = 0.5;
  flow_base.restitution = 0.9;
  flow_base.friction = 0.1;
  table.set_pair(0, 0, flow);
  table.set_pair(0, 1, flow_base);
  table.set_pair(1, 1, flow);
  return table;
}

TYPED_TEST(Boundaries, FixedParticlesNeverMoveAndPairPropertiesApplyToTheirPairs) {
  constexpr int Dim = TypeParam::value;
  const InteractionTable table = flow_and_base_table();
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

TYPED_TEST(Boundaries, FlowBaseFrictionActsOnFlowBaseContacts) {
  constexpr int Dim = TypeParam::value;
  // A flow particle hits a fixed base particle obliquely, and another hits
  // a free flow particle, both at vt/vn = 5: gross sliding throughout
  // (above (1 + e) mu (1 + 1/kappa) = 0.67 for flow-base, 3.3 for
  // flow-flow), so the tangential impulse is mu times the normal one and
  // the incoming particle's velocity changes in the ratio
  // dv_x / dv_y = mu of its pair: 0.1 on the base, 0.5 on the flow.
  // Both pairs e = 0.9: the damping makes F_n slightly attractive as a
  // contact ends, where the cap mu |F_n| still acts; that adds 0.25 % to
  // the ratio at e = 0.9 (6 % at e = 0.5). Tolerance 2 %; the wrong pair's
  // mu is 5 times off.
  const InteractionTable table = flow_and_base_table(0.9);
  const double vn = 0.01, vt = 0.05;
  const double dt = testing::fine_dt(vn);
  Simulation<Dim> sim(SimulationBox<Dim>{}, table, testing::config_with_dt(dt));
  // Each contact centred on the line of centres along y: the normal turns by
  // vt t_c / d = 0.0014 rad during the contact, half before and half after,
  // so dv_x / dv_y is the ratio of the impulses to better than 0.1 %.
  const Material m;
  const double e_star = m.youngs_modulus / (2.0 * (1.0 - m.poisson_ratio * m.poisson_ratio));
  const double mass = particle_mass(dp, m.density);
  const double gap = 1e-3 * dp;
  auto start_x = [&](double m_eff) {
    return -vt * (gap / vn + 0.5 * hertz_collision_time(m_eff, dp / 4.0, e_star, vn));
  };
  sim.add_particle(vec<Dim>(0.0, 0.0), vec<Dim>(0.0, 0.0), dp, 1, true);  // base, fixed
  sim.add_particle(vec<Dim>(start_x(mass), dp + gap), vec<Dim>(vt, -vn), dp, 0);
  sim.add_particle(vec<Dim>(5 * dp, 0.0), vec<Dim>(0.0, 0.0), dp, 0);  // flow, free
  sim.add_particle(vec<Dim>(5 * dp + start_x(mass / 2.0), dp + gap), vec<Dim>(vt, -vn), dp, 0);
  // Until both contacts are over (they start together).
  bool touched = false;
  for (long s = 0; s < 100000; ++s) {
    sim.step();
    const bool contact = sim.contact_stats().n_contacts > 0;
    touched = touched || contact;
    if (touched && !contact) break;
  }
  ASSERT_TRUE(touched);
  ASSERT_EQ(sim.contact_stats().n_contacts, 0u);
  const auto& p = sim.particles();
  struct Incoming {
    int i;
    double mu;  ///< of its pair
  };
  for (const Incoming& c : {Incoming{1, 0.1}, Incoming{3, 0.5}}) {
    const double dvx = vt - p.v[c.i][0], dvy = p.v[c.i][1] + vn;
    EXPECT_NEAR(dvx / dvy, c.mu, 0.02 * c.mu) << "particle " << c.i;
  }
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

// A position made non-finite while the velocities stay finite (the drift
// pass checks the positions apart from the speeds).
TYPED_TEST(Boundaries, NonFinitePositionIsCaught) {
  constexpr int Dim = TypeParam::value;
  for (const double bad : {std::nan(""), std::numeric_limits<double>::infinity(),
                           -std::numeric_limits<double>::infinity()}) {
    Simulation<Dim> sim(SimulationBox<Dim>{}, testing::one_species(0.5, 0.5), SimulationConfig{});
    sim.add_particle(vec<Dim>(0.0, 0.0), vec<Dim>(0.0, 0.0), dp, 0);
    sim.add_particle(vec<Dim>(3 * dp, 0.0), vec<Dim>(0.0, 0.0), dp, 0);
    sim.step();
    sim.particles().x[1][1] = bad;
    try {
      sim.step();
      FAIL() << bad << " in a position not detected";
    } catch (const SimulationError& e) {
      EXPECT_NE(std::string(e.what()).find("non-finite"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("particle 1"), std::string::npos) << e.what();
    }
  }
}

TYPED_TEST(Boundaries, DefaultTimeStepIsMarginalForPaperParticles) {
  constexpr int Dim = TypeParam::value;
  Simulation<Dim> sim(SimulationBox<Dim>{}, testing::one_species(0.5, 0.5), SimulationConfig{});
  sim.add_particle(vec<Dim>(0.0, 0.0), vec<Dim>(0.0, 0.0), 0.0025, 0);
  const auto warnings = sim.time_step_warnings();
  ASSERT_EQ(warnings.size(), 1u);  // one message for both measures
  EXPECT_NE(warnings.front().find("Rayleigh"), std::string::npos);
  EXPECT_NE(warnings.front().find("collision time"), std::string::npos);
  // It names the step that is safe, and that step is.
  const std::string& w = warnings.front();
  const std::size_t at = w.find("safe: --dt ");
  ASSERT_NE(at, std::string::npos) << w;
  const double safe = std::stod(w.substr(at + 11));
  EXPECT_GT(safe, 0.0);
  Simulation<Dim> at_safe(SimulationBox<Dim>{}, testing::one_species(0.5, 0.5), testing::config_with_dt(0.999 * safe));
  at_safe.add_particle(vec<Dim>(0.0, 0.0), vec<Dim>(0.0, 0.0), 0.0025, 0);
  EXPECT_TRUE(at_safe.time_step_warnings().empty()) << w;
  Simulation<Dim> fine(SimulationBox<Dim>{}, testing::one_species(0.5, 0.5),
                       testing::config_with_dt(1e-7));
  fine.add_particle(vec<Dim>(0.0, 0.0), vec<Dim>(0.0, 0.0), 0.005, 0);
  EXPECT_TRUE(fine.time_step_warnings().empty());
}

// The step is the moving particles': a fixed base of half-size spheres
// (the Phi = 2 bases) leaves the advice as the flow alone has it, and a
// sample that does not move has none.
TYPED_TEST(Boundaries, TimeStepAdviceIsOfTheMovingParticles) {
  constexpr int Dim = TypeParam::value;
  Simulation<Dim> flow(SimulationBox<Dim>{}, testing::one_species(0.5, 0.5), SimulationConfig{});
  flow.add_particle(vec<Dim>(0.0, 0.01), vec<Dim>(0.0, 0.0), 0.005, 0);
  Simulation<Dim> on_base(SimulationBox<Dim>{}, testing::one_species(0.5, 0.5), SimulationConfig{});
  on_base.add_particle(vec<Dim>(0.0, 0.0), vec<Dim>(0.0, 0.0), 0.0025, 0, true);
  on_base.add_particle(vec<Dim>(0.0, 0.01), vec<Dim>(0.0, 0.0), 0.005, 0);
  const auto alone = flow.time_step_warnings();
  const auto with_base = on_base.time_step_warnings();
  ASSERT_EQ(alone.size(), 1u);
  ASSERT_EQ(with_base.size(), 1u);
  EXPECT_EQ(with_base.front(), alone.front());
  EXPECT_NE(with_base.front().find("d = 0.005 m"), std::string::npos) << with_base.front();
  Simulation<Dim> still(SimulationBox<Dim>{}, testing::one_species(0.5, 0.5), SimulationConfig{});
  still.add_particle(vec<Dim>(0.0, 0.0), vec<Dim>(0.0, 0.0), 0.0025, 0, true);
  EXPECT_TRUE(still.time_step_warnings().empty());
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
