/** @file
 * @brief The damping the paper prints (`--damping paper-literal`):
 *  \f$\gamma_n = \eta m^*\f$ with \f$\eta = -\ln e/\Delta t\f$. Under the
 *  linear law its restitution has a closed form, under Hertz it depends on
 *  the impact speed (measured here, as docs/engine.md tabulates), and at
 *  the paper's dt it is overdamped below about 0.5 m/s: the particles stay
 *  together.
 */
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/engine/impact.hpp"
#include "core/engine/laws/laws.hpp"
#include "dims.hpp"
#include "engine_setup.hpp"

namespace dem {
namespace {

using testing::dp;

DEM_TYPED_SUITE(MassVelocityDamping);

InteractionTable paper_literal(double e, double damping_time, ContactLaw law = ContactLaw::hertz_mindlin,
                               double k_n = 0.0) {
  InteractionTable t = testing::one_species(e, 0.5);
  if (law == ContactLaw::linear) {
    PairProperties p = t.pair(0, 0);
    p.stiffness = k_n;
    t.set_pair(0, 0, p);
  }
  t.set_law(law);
  t.set_mass_damping_time(damping_time);
  return t;
}

/// The damped linear oscillator x'' + eta x' + (k/m*) x = 0, from x = 0:
/// restitution exp(-eta t_c / 2), t_c = pi / sqrt(k/m* - eta^2/4).
TYPED_TEST(MassVelocityDamping, LinearLawFollowsTheDampedOscillator) {
  constexpr int Dim = TypeParam::value;
  const double m = particle_mass(dp, Material{}.density), m_eff = m / 2.0;
  const double k = 2e5 * m * 9.81 / dp;  // Silbert et al.'s stiffness
  const double w0 = std::sqrt(k / m_eff);
  for (double e : {0.3, 0.5, 0.9}) {
    // A damping time that gives a damping rate of a third of critical, whatever e.
    const double eta = 2.0 * w0 / 3.0, T = -std::log(e) / eta;
    const double t_c = std::numbers::pi / std::sqrt(w0 * w0 - 0.25 * eta * eta);
    const InteractionTable table = paper_literal(e, T, ContactLaw::linear, k);
    for (double v : {0.01, 0.1, 1.0}) {
      const ImpactResult r = head_on_impact<Dim>(table, 0, dp, 0, dp, false, v, t_c / 2000.0);
      EXPECT_NEAR(r.restitution, std::exp(-0.5 * eta * t_c), 2e-3) << "e " << e << " v " << v;
      EXPECT_NEAR(r.duration, t_c, 2e-3 * t_c) << "e " << e << " v " << v;
    }
  }
}

/// On a fixed particle m* is the moving one's: the same rate damps it as a
/// pair of free particles is damped.
TYPED_TEST(MassVelocityDamping, FixedPartnerTakesTheMovingMass) {
  constexpr int Dim = TypeParam::value;
  const double m = particle_mass(dp, Material{}.density);
  const double k = 2e5 * m * 9.81 / dp;
  // Two free particles (m* = m/2, stiffness k) and one on a fixed one (m* = m, stiffness 2k) oscillate alike.
  const InteractionTable free_pair = paper_literal(0.5, 1e-4, ContactLaw::linear, k);
  const InteractionTable on_fixed = paper_literal(0.5, 1e-4, ContactLaw::linear, 2.0 * k);
  const ImpactResult a = head_on_impact<Dim>(free_pair, 0, dp, 0, dp, false, 0.1, 1e-7);
  const ImpactResult b = head_on_impact<Dim>(on_fixed, 0, dp, 0, dp, true, 0.1, 1e-7);
  EXPECT_NEAR(a.restitution, b.restitution, 1e-3);
  EXPECT_NEAR(a.duration, b.duration, 1e-3 * a.duration);
}

/// Hertz with the paper's numbers: the restitution rises with the impact
/// speed (the contact stiffens, the damping rate stays), never reaches e at
/// the paper's dt, and a slow impact is overdamped: the particles stay together.
TYPED_TEST(MassVelocityDamping, HertzRestitutionDependsOnSpeedAndDt) {
  constexpr int Dim = TypeParam::value;
  const double paper_dt = 1e-5;
  // Measured at a fine step, so that the law and not its integration is seen.
  const InteractionTable table = paper_literal(0.5, paper_dt);
  double last = -1.0;
  for (double v : {1.0, 3.0, 10.0}) {
    const ImpactResult r = head_on_impact<Dim>(table, 0, dp, 0, dp, false, v, testing::fine_dt(v));
    EXPECT_TRUE(r.parted) << v;
    EXPECT_GT(r.restitution, last) << v;
    EXPECT_LT(r.restitution, 0.5) << v;
    last = r.restitution;
  }
  for (double v : {0.01, 0.1, 0.3}) {  // overdamped: gamma_n above 2 sqrt(k m*) at these overlaps
    const ImpactResult slow = head_on_impact<Dim>(table, 0, dp, 0, dp, false, v, testing::fine_dt(v));
    EXPECT_FALSE(slow.parted) << v;
    EXPECT_EQ(slow.restitution, 0.0) << v;
  }
  // A damping time ten times longer (gamma_n ten times weaker) is far more elastic.
  const ImpactResult weak =
      head_on_impact<Dim>(paper_literal(0.5, 10.0 * paper_dt), 0, dp, 0, dp, false, 1.0, testing::fine_dt(1.0));
  EXPECT_GT(weak.restitution, 0.5);
}

/// e = 1: no damping in either form.
TYPED_TEST(MassVelocityDamping, ElasticStaysElastic) {
  constexpr int Dim = TypeParam::value;
  const ImpactResult r = head_on_impact<Dim>(paper_literal(1.0, 1e-5), 0, dp, 0, dp, false, 1.0, testing::fine_dt(1.0));
  EXPECT_NEAR(r.restitution, 1.0, 1e-3);
}

// The numbers tests/python/test_cli_lammps.py holds LAMMPS's `damping
// mass_velocity` to (its impacts at dt = 1e-8 s, the damping of the
// paper's dt = 1e-5 s): this engine's, so that a change on either side fails
// one of the two tests. Flow-flow at e = 0.5, on a fixed sphere at e = 0.7.
TEST(MassVelocityDampingLammps, TheRestitutionsLammpsIsHeldTo) {
  struct Case { double e; bool fixed; double v, want; };
  for (const Case& c : {Case{0.5, false, 0.5, 0.0280}, Case{0.5, false, 1.0, 0.0849}, Case{0.7, true, 0.5, 0.1993},
                        Case{0.7, true, 1.0, 0.2645}}) {
    const ImpactResult r = head_on_impact<3>(paper_literal(c.e, 1e-5), 0, dp, 0, dp, c.fixed, c.v, 1e-8);
    EXPECT_NEAR(r.restitution, c.want, 5e-4) << "e " << c.e << (c.fixed ? " on a fixed sphere" : " flow-flow") << " at "
                                             << c.v << " m/s";
  }
}

TEST(MassVelocityDampingTable, NegativeTimeIsRefused) {
  InteractionTable t = testing::one_species(0.5, 0.5);
  t.set_mass_damping_time(-1.0);
  EXPECT_THROW(t.validate(), InputError);
}

}  // namespace
}  // namespace dem
