/** @file
 * @brief What every contact law of the registry (laws/laws.hpp) must
 *  satisfy, for each law of `Laws` in both dimensions: its name round-trips
 *  through `--law`; a head-on impact gives the restitution asked for, and
 *  an elastic one lasts the law's collision time; its
 *  stable step is a fraction of its collision time; the normal energy is
 *  the integral of the elastic normal force. A new law is tested here by
 *  its entry in `Laws`.
 */
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>

#include "core/engine/impact.hpp"
#include "core/engine/laws/laws.hpp"
#include "dims.hpp"
#include "engine_setup.hpp"

namespace dem {
namespace {

using testing::dp;

DEM_TYPED_SUITE(EveryLaw);

/// One species of restitution `e` under `Law` (a stiffness of Silbert et
/// al.'s 2e5 m g / d where the law takes the pair's).
template <class Law>
InteractionTable table_of(double e) {
  InteractionTable t = testing::one_species(e, 0.5);
  if constexpr (Law::takes_stiffness) {
    PairProperties p = t.pair(0, 0);
    p.stiffness = 2e5 * particle_mass(dp, Material{}.density) * 9.81 / dp;
    t.set_pair(0, 0, p);
  }
  t.set_law(Law::id);
  return t;
}

TEST(EveryLawName, RoundTripsThroughTheOption) {
  for_each_law([]<class Law>() {
    std::ostringstream out;
    out << Law::id;
    EXPECT_EQ(out.str(), Law::name);
    std::istringstream in(Law::name);
    ContactLaw read{};
    ASSERT_TRUE(static_cast<bool>(in >> read)) << Law::name;
    EXPECT_EQ(read, Law::id);
    EXPECT_NE(contact_law_names().find(Law::name), std::string::npos);
  });
  std::istringstream bad("hookean");
  ContactLaw law{};
  EXPECT_FALSE(static_cast<bool>(bad >> law));
}

TYPED_TEST(EveryLaw, HeadOnImpactGivesTheRestitutionAskedFor) {
  constexpr int Dim = TypeParam::value;
  for_each_law([]<class Law>() {
    for (const double e : {0.3, 0.7, 1.0}) {
      const InteractionTable t = table_of<Law>(e);
      const double m = particle_mass(dp, t.material(0).density);
      const LawCoefficients<double> c = make_coefficients(Law::id, t.material(0), t.material(0), t.pair(0, 0));
      for (const double v : {0.1, 1.0}) {
        const double dt = collision_time(Law::id, c, m / 2.0, dp / 4.0, v) / 400.0;
        const ImpactResult r = head_on_impact<Dim>(t, 0, dp, 0, dp, false, v, dt);
        EXPECT_NEAR(r.restitution, e, 0.01) << Law::name << ", e " << e << ", v " << v;
        if (e == 1.0) {  // the collision time of every law holds for the elastic impact (Hertz's for that only)
          EXPECT_NEAR(r.duration, collision_time(Law::id, c, m / 2.0, dp / 4.0, v), 0.01 * r.duration)
              << Law::name << ", v " << v;
        }
      }
    }
  });
}

TEST(EveryLawStep, IsAFractionOfTheCollisionTime) {
  for_each_law([]<class Law>() {
    const InteractionTable t = table_of<Law>(0.5);
    const double m = particle_mass(dp, t.material(0).density);
    const LawCoefficients<double> c = make_coefficients(Law::id, t.material(0), t.material(0), t.pair(0, 0));
    const double step = stable_step(Law::id, c, m / 2.0, dp / 4.0);
    EXPECT_GT(step, 0.0) << Law::name;
    EXPECT_LE(step, 0.2 * collision_time(Law::id, c, m / 2.0, dp / 4.0, 1.0)) << Law::name;
  });
}

TEST(EveryLawEnergy, IsTheIntegralOfTheElasticForce) {
  for_each_law([]<class Law>() {
    const InteractionTable t = table_of<Law>(0.5);
    const LawCoefficients<double> c = make_coefficients(Law::id, t.material(0), t.material(0), t.pair(0, 0));
    const double r_eff = dp / 4.0, m_eff = particle_mass(dp, t.material(0).density) / 2.0;
    const double delta = 1e-3 * dp;
    const int n = 20000;
    double work = 0.0;  // midpoint rule over the elastic force (vn = 0)
    for (int i = 0; i < n; ++i) {
      const double x = (i + 0.5) * delta / n;
      work += Law::template normal<double>(c, x, 0.0, r_eff, m_eff).force * delta / n;
    }
    EXPECT_NEAR(Law::normal_energy(c, delta, r_eff), work, 1e-6 * work) << Law::name;
  });
}

}  // namespace
}  // namespace dem
