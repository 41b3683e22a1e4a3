/** @file
 * @brief Bad engine input is refused with an InputError that says what was
 *  wrong: which species, pair, wall or option, and the value given.
 */
#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "core/common/errors.hpp"
#include "core/engine/simulation.hpp"
#include "dims.hpp"
#include "engine_setup.hpp"

namespace dem {
namespace {

using testing::dp;
using testing::vec;

/// `make` throws an InputError whose message holds every one of `parts`.
void expect_refused(const std::function<void()>& make, const std::vector<std::string>& parts) {
  try {
    make();
    ADD_FAILURE() << "accepted; expected an error with \"" << parts.front() << "\"";
  } catch (const InputError& e) {
    for (const std::string& part : parts)
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what() << " lacks " << part;
  }
}

TEST(InputChecks, TableNamesTheSpeciesOrPairAndTheValue) {
  InteractionTable t(2);
  Material soft;
  soft.youngs_modulus = -3.0;
  t.set_material(1, soft);
  expect_refused([&] { t.validate(); }, {"species 1", "Young's modulus", "-3"});

  InteractionTable u(2);
  PairProperties p;
  p.friction = -0.25;
  u.set_pair(1, 0, p);
  expect_refused([&] { u.validate(); }, {"species 0 and 1", "friction mu", "-0.25"});
  p = PairProperties{};
  p.restitution = 1.5;
  u.set_pair(0, 0, p);
  expect_refused([&] { u.validate(); }, {"species 0 and 0", "restitution e", "1.5"});

  expect_refused([&] { u.set_pair(0, 2, PairProperties{}); }, {"unknown species 2", "has 2"});
  expect_refused([&] { u.set_material(-1, Material{}); }, {"unknown species -1"});
}

DEM_TYPED_SUITE(InputChecksDim);

TYPED_TEST(InputChecksDim, SimulationNamesTheOptionAndTheValue) {
  constexpr int Dim = TypeParam::value;
  SimulationConfig c;
  c.dt = -1e-7;
  expect_refused([&] { Simulation<Dim>(SimulationBox<Dim>{}, InteractionTable(1), c); }, {"--dt", "-1e-07"});
  c = SimulationConfig{};
  c.overlap_limit = 2.0;
  expect_refused([&] { Simulation<Dim>(SimulationBox<Dim>{}, InteractionTable(1), c); },
                 {"overlap_limit", "got 2"});

  typename DimTraits<Dim>::Vec length = DimTraits<Dim>::Vec::Constant(10 * dp);
  Simulation<Dim> sim(SimulationBox<Dim>::chute(length), InteractionTable(1), SimulationConfig{});
  expect_refused([&] { sim.add_particle(vec<Dim>(0.0, 0.0), vec<Dim>(0.0, 0.0), -dp, 0); },
                 {"diameter", "-0.005"});
  expect_refused([&] { sim.add_particle(vec<Dim>(0.0, 0.0), vec<Dim>(0.0, 0.0), dp, 3); },
                 {"unknown species 3"});
  expect_refused([&] { sim.add_wall(PlaneWall{1, 0.0, 0, 0}); }, {"normal_sign", "got 0"});
  expect_refused([&] { sim.add_wall(PlaneWall{0, 0.0, 1, 0}); }, {"open (non-periodic) axis", "got 0"});
  expect_refused([&] { sim.add_wall(PlaneWall{1, 0.0, 1, 4}); }, {"unknown wall species 4"});
  EXPECT_EQ(sim.particles().size(), 0u);  // nothing half-added
}

}  // namespace
}  // namespace dem
