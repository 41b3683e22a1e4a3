/** @file
 * @brief The contact force of every law of the registry on a few fixed
 *  contacts, against tests/data/reference_forces.csv to round-off: any
 *  change to a law's force (its normal, damping or tangential part, its
 *  Coulomb cap, its history) shows here, law by law, with the case. The
 *  file holds one row a law, dimension and case; a law added to `Laws`
 *  fails until its rows are written:
 *
 *      DEM_WRITE_REFERENCE_FORCES=tests/data/reference_forces.csv \
 *        build/tests/dem_tests --gtest_filter='ReferenceForces.*'
 *
 *  (a change of the forces that is meant is written the same way, and the
 *  file's diff reviewed). Its Hertz rows are checked against the closed
 *  form of the static contact too.
 */
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <tuple>

#include "core/engine/laws/laws.hpp"
#include "core/engine/simulation.hpp"
#include "engine_setup.hpp"

namespace dem {
namespace {

using testing::dp;
using testing::vec;
using Key = std::tuple<std::string, int, std::string>;  // law, dimension, case

/// A contact of two flow particles: an overlap (in d), a normal and a
/// tangential relative velocity (m/s), run for some steps of 1e-8 s (the
/// tangential spring builds up).
struct Case {
  const char* name;
  double overlap, v_normal, v_tangential;
  long steps;
};
constexpr Case cases[] = {{"static", 1e-3, 0.0, 0.0, 1},
                          {"approaching", 1e-3, 0.5, 0.0, 1},
                          {"oblique", 1e-3, 0.5, 0.2, 50},
                          {"sliding", 2e-3, 0.0, 3.0, 200}};

template <class Law, int Dim>
std::array<double, 3> force_of(const Case& c) {
  InteractionTable t = testing::one_species(0.5, 0.5);
  if constexpr (Law::takes_stiffness) {
    PairProperties p = t.pair(0, 0);
    p.stiffness = 2e5 * particle_mass(dp, Material{}.density) * 9.81 / dp;
    t.set_pair(0, 0, p);
  }
  t.set_law(Law::id);
  Simulation<Dim> sim(SimulationBox<Dim>{}, t, testing::config_with_dt(1e-8));
  const double gap = dp * (1.0 - c.overlap);
  sim.add_particle(vec<Dim>(0.0, 0.0), vec<Dim>(c.v_normal / 2.0, c.v_tangential / 2.0), dp, 0);
  sim.add_particle(vec<Dim>(gap, 0.0), vec<Dim>(-c.v_normal / 2.0, -c.v_tangential / 2.0), dp, 0);
  sim.run(c.steps);
  const auto contacts = sim.contacts();
  EXPECT_EQ(contacts.size(), 1u) << Law::name << " " << c.name;
  std::array<double, 3> f{0.0, 0.0, 0.0};
  if (contacts.empty()) return f;
  const double sign = contacts[0].i == 0 ? 1.0 : -1.0;  // the force on particle 0
  for (int a = 0; a < Dim; ++a) f[a] = sign * contacts[0].force[a];
  return f;
}

/// Every row: (law, dim, case) -> force on particle 0.
std::map<Key, std::array<double, 3>> computed() {
  std::map<Key, std::array<double, 3>> out;
  for_each_law([&]<class Law>() {
    for (const Case& c : cases) {
      out[{Law::name, 2, c.name}] = force_of<Law, 2>(c);
      out[{Law::name, 3, c.name}] = force_of<Law, 3>(c);
    }
  });
  return out;
}

std::map<Key, std::array<double, 3>> read_reference(const std::string& path) {
  std::map<Key, std::array<double, 3>> out;
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::stringstream s(line);
    std::string law, dim, name, x, y, z;
    std::getline(s, law, ','), std::getline(s, dim, ','), std::getline(s, name, ',');
    std::getline(s, x, ','), std::getline(s, y, ','), std::getline(s, z, ',');
    out[{law, std::stoi(dim), name}] = {std::stod(x), std::stod(y), std::stod(z)};
  }
  return out;
}

const std::string reference_path = DEM_TEST_FIXTURES_DIR "/reference_forces.csv";

TEST(ReferenceForces, EveryLawGivesItsReferenceForcesToRoundOff) {
  const auto now = computed();
  if (const char* out = std::getenv("DEM_WRITE_REFERENCE_FORCES")) {
    std::ofstream f(out);
    f << "law,dim,case,fx,fy,fz\n# the force on particle 0 (N), tests/core/engine/reference_forces_test.cpp\n";
    f.precision(17);
    for (const auto& [key, v] : now)
      f << std::get<0>(key) << ',' << std::get<1>(key) << ',' << std::get<2>(key) << ',' << v[0] << ',' << v[1] << ','
        << v[2] << '\n';
    GTEST_SKIP() << "written: " << out;
  }
  const auto ref = read_reference(reference_path);
  for (const auto& [key, v] : now) {
    const auto it = ref.find(key);
    ASSERT_NE(it, ref.end()) << reference_path << " has no row for " << std::get<0>(key) << ", " << std::get<1>(key)
                             << "D, " << std::get<2>(key) << ": write it (this file's header says how)";
    const double scale = std::hypot(it->second[0], it->second[1], it->second[2]);
    for (int a = 0; a < 3; ++a)
      EXPECT_NEAR(v[a], it->second[a], 1e-11 * scale + 1e-300)
          << std::get<0>(key) << ", " << std::get<1>(key) << "D, " << std::get<2>(key) << ", component " << a;
  }
  EXPECT_EQ(ref.size(), now.size()) << "rows of laws or cases that are gone";
}

// The file's static Hertz rows are the closed form 4/3 E* sqrt(R*) delta^3/2
// (the damping adds nothing at rest), pushing particle 0 away along -x.
TEST(ReferenceForces, TheStaticHertzRowsAreTheClosedForm) {
  const auto ref = read_reference(reference_path);
  const Material m;
  const double e_star = m.youngs_modulus / (2.0 * (1.0 - m.poisson_ratio * m.poisson_ratio));
  const double delta = 1e-3 * dp;
  const double f = 4.0 / 3.0 * e_star * std::sqrt(dp / 4.0) * std::pow(delta, 1.5);
  for (int dim : {2, 3}) {
    const auto it = ref.find({"hertz", dim, "static"});
    ASSERT_NE(it, ref.end());
    EXPECT_NEAR(it->second[0], -f, 2e-3 * f) << dim;  // one step of 1e-8 s at rest: the overlap as set, to 1e-3
    EXPECT_EQ(it->second[1], 0.0);
  }
}

// The linear law's static rows are k_n delta with Silbert's k_n = 2e5 m g / d.
TEST(ReferenceForces, TheStaticLinearRowsAreHookesLaw) {
  const auto ref = read_reference(reference_path);
  const double k = 2e5 * particle_mass(dp, Material{}.density) * 9.81 / dp;
  const double f = k * 1e-3 * dp;
  for (int dim : {2, 3}) {
    const auto it = ref.find({"linear", dim, "static"});
    ASSERT_NE(it, ref.end());
    EXPECT_NEAR(it->second[0], -f, 2e-3 * f) << dim;
    EXPECT_EQ(it->second[1], 0.0);
  }
}

// Every row's tangential force obeys Coulomb, |F_t| <= mu |F_n| (mu = 0.5),
// and opposes the relative sliding (particle 0 moves in +y relative to 1);
// the Hertz sliding rows are at the cap: a contact sliding at 3 m/s.
TEST(ReferenceForces, TangentialForcesObeyCoulomb) {
  for (const auto& [key, f] : read_reference(reference_path)) {
    const double fn = std::abs(f[0]), ft = std::hypot(f[1], f[2]);
    EXPECT_LE(ft, 0.5 * fn * (1.0 + 1e-9)) << std::get<0>(key) << " " << std::get<2>(key);
    EXPECT_LE(f[1], 0.0) << std::get<0>(key) << " " << std::get<2>(key);
    if (std::get<0>(key) == "hertz" && std::get<2>(key) == "sliding") {
      EXPECT_GT(ft, 0.99 * 0.5 * fn) << std::get<1>(key) << "D";
    }
  }
}

}  // namespace
}  // namespace dem
