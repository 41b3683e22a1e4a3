/** @file
 * @brief Layer assignment (roughness notes §4): labels override, the
 *  height-tolerance rule is exact on ordered bases.
 */
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

#include "core/bases/lattice.hpp"
#include "core/common/errors.hpp"
#include "core/roughness/layers.hpp"
#include "dims.hpp"
#include "ordered_bases.hpp"

namespace dem {
namespace {


DEM_TYPED_SUITE(LayerAssignment);

TYPED_TEST(LayerAssignment, ExampleBaseHasTwoLayersOfTheRightSizes) {
  constexpr int Dim = TypeParam::value;
  const Base<Dim> base = example_base<Dim>();
  int n = 0;
  const auto layer = assign_layers(base, 0.005, 0.5, n);
  ASSERT_EQ(n, 2);
  const auto n_low = std::count(layer.begin(), layer.end(), 0);
  const auto n_high = std::count(layer.begin(), layer.end(), 1);
  EXPECT_EQ(n_low, Dim == 2 ? 30 : 288);
  EXPECT_EQ(n_high, Dim == 2 ? 15 : 96);
  for (std::size_t i = 0; i < base.n_particles(); ++i)
    EXPECT_EQ(layer[i], base.particles[i].centre[1] > 0.005 ? 1 : 0);
}

TYPED_TEST(LayerAssignment, ExplicitLabelsOverrideHeightsAndAreOrdinal) {
  constexpr int Dim = TypeParam::value;
  Base<Dim> base = testing::random_layer<Dim>(0.005, 20, 0.05, 0.0001, 3);
  for (std::size_t i = 0; i < base.n_particles(); ++i) base.particles[i].label = i % 2 ? 7 : 3;
  int n = 0;
  const auto layer = assign_layers(base, 0.005, 0.5, n);
  EXPECT_EQ(n, 2);
  for (std::size_t i = 0; i < base.n_particles(); ++i) EXPECT_EQ(layer[i], i % 2 ? 1 : 0);
}

TYPED_TEST(LayerAssignment, ToleranceRuleAndOrderIndependence) {
  constexpr int Dim = TypeParam::value;
  const double d = 0.005;
  Base<Dim> base = testing::random_layer<Dim>(d, 30, 0.05, 0.4 * d, 9);  // one rough layer
  Base<Dim> top = testing::random_layer<Dim>(d, 10, 0.05, 0.1 * d, 10);
  for (auto p : top.particles) {
    p.centre[1] += 0.95 * d;  // lowest top centroid is > 0.5 d above the lowest one
    base.particles.push_back(p);
  }
  int n = 0;
  auto layer = assign_layers(base, d, 0.5, n);
  ASSERT_EQ(n, 2);
  for (std::size_t i = 0; i < base.n_particles(); ++i) EXPECT_EQ(layer[i], i < 30 ? 0 : 1);
  EXPECT_THROW(assign_layers(base, d, 0.0, n), InputError);
  // Particles at exactly the same height: same result in any order.
  Base<Dim> flat = testing::regular_layer<Dim>(d, d, 6);
  std::mt19937 rng(1);
  std::shuffle(flat.particles.begin(), flat.particles.end(), rng);
  layer = assign_layers(flat, d, 0.5, n);
  EXPECT_EQ(n, 1);
}

TEST(LayerAssignment2D, StaggeredRowsNeedTheirLabelsOrATightTolerance) {
  Base<2> rows = staggered_rows(0.005, 1.2, 10);  // rows 0.2 d apart
  int n = 0;
  assign_layers(rows, 0.005, 0.5, n);
  EXPECT_EQ(n, 2);  // labelled
  for (auto& p : rows.particles) p.label = BaseParticle<2>::no_label;
  assign_layers(rows, 0.005, 0.5, n);
  EXPECT_EQ(n, 1);
  assign_layers(rows, 0.005, 0.1, n);
  EXPECT_EQ(n, 2);
}

/// The rule as documented: heights sorted (ties by index), a particle opens
/// a layer when it lies tolerance * d or more above the layer's floor.
template <int Dim>
std::vector<int> layers_by_the_rule(const Base<Dim>& base, double step, int& n_layers) {
  std::vector<std::size_t> order(base.n_particles());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return base.particles[a].centre[1] < base.particles[b].centre[1]; });
  std::vector<int> layer(order.size());
  double floor = 0.0;
  n_layers = 0;
  for (std::size_t k = 0; k < order.size(); ++k) {
    const double h = base.particles[order[k]].centre[1];
    if (k == 0 || h - floor >= step) floor = h, ++n_layers;
    layer[order[k]] = n_layers - 1;
  }
  return layer;
}

TYPED_TEST(LayerAssignment, TheBinnedFloorsGiveTheSortedRulesLayers) {
  // Heights at random in clusters, on a grid of 1e-4 d (ties), with heights
  // exactly tolerance * d apart and outliers far above; several tolerances.
  constexpr int Dim = TypeParam::value;
  const double d = 0.005;
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 40; ++trial) {
    Base<Dim> base = testing::random_layer<Dim>(d, 400, 0.2, 0.0, 5 + trial);
    const double tolerance = std::uniform_real_distribution<double>(0.05, 0.9)(rng);
    std::uniform_int_distribution<int> cluster(0, 1 + trial % 6), grain(0, 3000);
    for (auto& p : base.particles) {
      p.label = BaseParticle<Dim>::no_label;
      const double h = cluster(rng) * 0.8 * d + grain(rng) * 1e-4 * d;
      p.centre[1] = trial % 5 == 0 ? std::round(h / (tolerance * d)) * tolerance * d : h;
    }
    if (trial % 7 == 0) base.particles.front().centre[1] = 30.0 * d;
    int n = 0, n_rule = 0;
    const std::vector<int> layer = assign_layers(base, d, tolerance, n);
    EXPECT_EQ(layer, layers_by_the_rule(base, tolerance * d, n_rule)) << "trial " << trial;
    EXPECT_EQ(n, n_rule) << "trial " << trial;
  }
}

}  // namespace
}  // namespace dem
