/** @file
 * @brief Random insertion and settling (core/engine/sampling.hpp).
 */
#include <gtest/gtest.h>

#include <random>

#include "core/engine/sampling.hpp"
#include "tests/dims.hpp"
#include "tests/engine_setup.hpp"

namespace dem::testing {
namespace {

template <int Dim>
Simulation<Dim> small_box() {
  using Vec = typename DimTraits<Dim>::Vec;
  Vec length = Vec::Constant(6 * dp);
  Simulation<Dim> sim(SimulationBox<Dim>::chute(length), one_species(0.5, 0.5), SimulationConfig{});
  sim.add_wall(PlaneWall{1, 0.0, 1, 0});
  sim.set_gravity(9.81, 0.0);
  return sim;
}

DEM_TYPED_SUITE(SampleTest);

TYPED_TEST(SampleTest, InsertsWithoutOverlapAndReproducibly) {
  constexpr int Dim = TypeParam::value;
  Simulation<Dim> a = small_box<Dim>(), b = small_box<Dim>();
  InsertionSpec spec;
  spec.n = 40;
  spec.d = dp;
  spec.y_min = 0.5 * dp;
  spec.y_max = 20 * dp;
  std::mt19937_64 ra(7), rb(7);
  ASSERT_EQ(insert_random(a, spec, ra), spec.n);
  ASSERT_EQ(insert_random(b, spec, rb), spec.n);
  const auto& p = a.particles();
  const double L = 6 * dp;
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_EQ(p.x[i], b.particles().x[i]);
    EXPECT_GE(p.x[i][1], spec.y_min);
    EXPECT_LE(p.x[i][1], spec.y_max);
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      auto dx = (p.x[i] - p.x[j]).eval();
      for (int k : DimTraits<Dim>::lateral_axes) dx[k] -= L * std::round(dx[k] / L);
      EXPECT_GE(dx.norm(), dp * (1 - 1e-12)) << i << " " << j;
    }
  }
}

TYPED_TEST(SampleTest, FullRegionReportsFewerAndSettleComesToRest) {
  constexpr int Dim = TypeParam::value;
  Simulation<Dim> sim = small_box<Dim>();
  InsertionSpec spec;
  spec.n = 10000;  // far more than fit
  spec.d = dp;
  spec.y_min = 0.5 * dp;
  spec.y_max = 3.5 * dp;  // a few layers: a lone sphere on a plane rolls for ever
  spec.max_attempts = 200;
  std::mt19937_64 rng(1);
  const std::size_t n = insert_random(sim, spec, rng);
  EXPECT_GT(n, 0u);
  EXPECT_LT(n, spec.n);
  SettleOptions o;
  o.max_time = 2.0;
  const SettleResult r = settle(sim, o);
  EXPECT_TRUE(r.at_rest) << r.energy_ratio;
  EXPECT_LT(r.energy_ratio, o.tolerance);
  EXPECT_LT(r.time, o.max_time);
}

TYPED_TEST(SampleTest, BadSpecIsRefused) {
  constexpr int Dim = TypeParam::value;
  Simulation<Dim> sim = small_box<Dim>();
  InsertionSpec spec;
  spec.n = 1;
  spec.d = 0.0;
  std::mt19937_64 rng(1);
  EXPECT_THROW(insert_random(sim, spec, rng), InputError);
}

}  // namespace
}  // namespace dem::testing
