/** @file
 * @brief Properties of R_a shared by both dimensions: invariances, ordered
 *  bases against their closed forms, caps and weights.
 */
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "core/roughness/bounds.hpp"
#include "core/roughness/local_roughness.hpp"
#include "core/roughness/roughness.hpp"
#include "dims.hpp"
#include "ordered_bases.hpp"

namespace dem {
namespace {


constexpr double d = 0.005;

SlipThresholds thresholds() { return load_slip_thresholds(DEM_TEST_DATA_DIR "/slip_thresholds.json"); }

template <int Dim>
RoughnessReport<Dim> roughness(const Base<Dim>& base, double phi,
                               Convention c = Convention::geometric, bool keep = false) {
  RoughnessOptions o;
  o.phi = phi;
  o.convention = c;
  o.keep_voids = keep;
  return compute_roughness(base, d, o, thresholds());
}

/// A two-layer random base: a denser lower layer and a sparse upper one.
template <int Dim>
Base<Dim> two_random_layers(unsigned seed) {
  const double length = Dim == 2 ? 40 * d : 12 * d;
  const int n_low = Dim == 2 ? 30 : 120;
  const int n_high = Dim == 2 ? 12 : 40;
  Base<Dim> base = testing::random_layer<Dim>(d, n_low, length, 0.2 * d, seed);
  Base<Dim> top = testing::random_layer<Dim>(d, n_high, length, 0.2 * d, seed + 1);
  for (auto p : top.particles) {
    p.centre[DimTraits<Dim>::vertical_axis] += 0.9 * d;
    base.particles.push_back(p);
  }
  return base;
}

template <int Dim>
void expect_same_report(const RoughnessReport<Dim>& a, const RoughnessReport<Dim>& b) {
  EXPECT_NEAR(a.ra, b.ra, 1e-12);
  EXPECT_NEAR(a.rp, b.rp, 1e-12);
  ASSERT_EQ(a.layers.size(), b.layers.size());
  for (std::size_t j = 0; j < a.layers.size(); ++j) {
    EXPECT_EQ(a.layers[j].n_particles, b.layers[j].n_particles);
    EXPECT_EQ(a.layers[j].n_voids, b.layers[j].n_voids);
    EXPECT_NEAR(a.layers[j].ra_mean, b.layers[j].ra_mean, 1e-12);
    EXPECT_NEAR(a.layers[j].ra_std, b.layers[j].ra_std, 1e-9);
    EXPECT_NEAR(a.layers[j].ra_min, b.layers[j].ra_min, 1e-12);
    EXPECT_NEAR(a.layers[j].ra_max, b.layers[j].ra_max, 1e-12);
    EXPECT_NEAR(a.layers[j].w, b.layers[j].w, 1e-12);
  }
}

DEM_TYPED_SUITE(RoughnessInvariance);

TYPED_TEST(RoughnessInvariance, TranslationLeavesRoughnessUnchanged) {
  constexpr int Dim = TypeParam::value;
  const Base<Dim> base = two_random_layers<Dim>(7);
  Base<Dim> moved = base;
  typename DimTraits<Dim>::Vec shift;
  shift.setConstant(0.3 * d);
  shift[DimTraits<Dim>::vertical_axis] = -0.37;
  for (auto& p : moved.particles) p.centre += shift;
  for (double phi : {0.5, 1.0, 2.0}) expect_same_report(roughness(base, phi), roughness(moved, phi));
}

TYPED_TEST(RoughnessInvariance, PeriodicShiftAcrossTheBoundaryLeavesRoughnessUnchanged) {
  constexpr int Dim = TypeParam::value;
  const Base<Dim> base = two_random_layers<Dim>(11);
  for (double fraction : {0.25, 0.5, 0.999}) {
    Base<Dim> shifted = base;
    for (auto& p : shifted.particles)
      for (int k = 0; k < DimTraits<Dim>::n_lateral; ++k) {
        const int a = DimTraits<Dim>::lateral_axes[k];
        p.centre[a] = PeriodicBox<Dim>::wrap(p.centre[a] + fraction * base.box.length[k],
                                             base.box.length[k]);
      }
    expect_same_report(roughness(base, 1.0), roughness(shifted, 1.0));
  }
}

TYPED_TEST(RoughnessInvariance, ReorderingParticlesLeavesRoughnessUnchanged) {
  constexpr int Dim = TypeParam::value;
  const Base<Dim> base = two_random_layers<Dim>(3);
  Base<Dim> shuffled = base;
  std::mt19937 rng(5);
  std::shuffle(shuffled.particles.begin(), shuffled.particles.end(), rng);
  expect_same_report(roughness(base, 0.8), roughness(shuffled, 0.8));
}

TYPED_TEST(RoughnessInvariance, CloseDenseLayerGivesTheLowerBound) {
  constexpr int Dim = TypeParam::value;
  const Base<Dim> dense = testing::regular_layer<Dim>(d, d, 8);
  for (Convention c : {Convention::geometric, Convention::printed})
    for (double phi : {0.1, 0.5, 1.0, 1.5, 2.0}) {
      const auto r = roughness(dense, phi, c);
      const RoughnessBounds b = roughness_bounds<Dim>(phi, c);
      ASSERT_EQ(r.layers.size(), 2u);
      EXPECT_NEAR(r.layers[1].ra_mean, b.lower, 1e-9) << "phi " << phi;
      EXPECT_NEAR(r.layers[1].ra_std, 0.0, 1e-7);
      EXPECT_NEAR(r.ra, b.dense_on_flat, 1e-9) << "phi " << phi;
    }
}

TYPED_TEST(RoughnessInvariance, OptimalLayerReachesTheUpperBoundWithFullWeight) {
  constexpr int Dim = TypeParam::value;
  for (Convention c : {Convention::geometric, Convention::printed})
    for (double phi : {0.6, 1.0, 1.25, 2.0}) {
      const double a_cr = critical_void<Dim>(phi, d, c, CriticalModel{});
      const double side = regular_void_side<Dim>(a_cr);
      if (side < d) continue;  // cannot be built denser than close packing
      const Base<Dim> optimal = testing::regular_layer<Dim>(d, side, 6);
      const auto r = roughness(optimal, phi, c);
      const RoughnessBounds b = roughness_bounds<Dim>(phi, c);
      EXPECT_NEAR(r.ra, b.upper, 1e-9) << "phi " << phi;
      EXPECT_NEAR(r.layers[1].w, 1.0, 1e-9);
      EXPECT_NEAR(r.layers[1].eta, b.optimal_density, 1e-9);
    }
}

TYPED_TEST(RoughnessInvariance, CapsAndWeightsLimitEveryVoid) {
  constexpr int Dim = TypeParam::value;
  for (unsigned seed : {1u, 2u, 3u})
    for (double phi : {0.3, 1.0, 1.7}) {
      const Base<Dim> base = two_random_layers<Dim>(seed);
      const auto r = roughness(base, phi, Convention::geometric, true);
      const VoidScale<Dim> scale(phi, d, Convention::geometric, CriticalModel{});
      ASSERT_EQ(r.voids.size(), r.layers.size() - 1);
      for (const auto& layer : r.voids)
        for (std::size_t v = 0; v < layer.voids.n_voids(); ++v) {
          EXPECT_LE(layer.roughness[v], scale.cap + 1e-15);
          EXPECT_GE(layer.roughness[v], 0.0);
          EXPECT_GT(layer.weight[v], 0.0);
          EXPECT_LE(layer.weight[v], 1.0);
          // a void larger than the critical one is capped and shares its weight
          if (layer.voids.size[v] > scale.critical) {
            EXPECT_DOUBLE_EQ(layer.roughness[v], scale.cap);
            EXPECT_NEAR(layer.weight[v] * layer.voids.size[v], scale.critical, 1e-12 * scale.critical);
          }
        }
      for (const auto& l : r.layers) {
        EXPECT_LE(l.ra_min, l.ra_mean + 1e-15);
        EXPECT_LE(l.ra_mean, l.ra_max + 1e-15);
      }
      EXPECT_GE(r.ra, 0.0);
      EXPECT_LE(r.ra, scale.cap + 1e-15);
    }
}

TYPED_TEST(RoughnessInvariance, SimplifiedRpEqualsRaOnARegularLayer) {
  constexpr int Dim = TypeParam::value;
  // Eq. (11) assumes a regular triangulation: exact on a regular layer.
  for (double spacing : {1.0, 1.3, 1.9, 2.6})
    for (double phi : {0.5, 1.0, 2.0}) {
      const auto r = roughness(testing::regular_layer<Dim>(d, spacing * d, 6), phi);
      EXPECT_NEAR(r.rp, r.ra, 1e-9) << "spacing " << spacing << " phi " << phi;
    }
}

TYPED_TEST(RoughnessInvariance, VoidsThatAdmitAFlowParticleAreCountedAndWarned) {
  constexpr int Dim = TypeParam::value;
  // A flow particle passes through a void whose vertices are (1+Phi)d/2 from
  // its centre: a gap L = (1+Phi)d (2D), an equilateral triangle of
  // circumradius (1+Phi)d/2, side sqrt(3)/2 (1+Phi)d (3D).
  for (double phi : {0.5, 1.0, 2.0}) {
    const double open = (Dim == 2 ? 1.0 : std::sqrt(3.0) / 2.0) * (1.0 + phi) * d;
    const auto closed = roughness(testing::regular_layer<Dim>(d, 0.99 * open, 6), phi);
    EXPECT_EQ(closed.layers.back().open_fraction, 0.0) << "phi " << phi;
    EXPECT_TRUE(closed.warnings.empty()) << "phi " << phi;
    const auto wide = roughness(testing::regular_layer<Dim>(d, 1.01 * open, 6), phi);
    EXPECT_EQ(wide.layers.back().open_fraction, 1.0) << "phi " << phi;
    ASSERT_EQ(wide.warnings.size(), 1u) << "phi " << phi;
    EXPECT_NE(wide.warnings[0].find("trapped"), std::string::npos) << wide.warnings[0];
  }
}

TYPED_TEST(RoughnessInvariance, RepeatedSubstrateGivesTheLayerMean) {
  constexpr int Dim = TypeParam::value;
  RoughnessOptions o;
  o.phi = 1.0;
  o.substrate = Substrate::repeat;
  const Base<Dim> sparse = testing::regular_layer<Dim>(d, 2.5 * d, 6);
  const auto r = compute_roughness(sparse, d, o, thresholds());
  ASSERT_EQ(r.layers.size(), 1u);  // no flat plane
  EXPECT_LT(r.layers[0].w, 1.0);
  EXPECT_NEAR(r.ra, r.layers[0].ra_mean, 1e-12);
  const auto on_flat = roughness(sparse, 1.0);
  EXPECT_NEAR(on_flat.ra, on_flat.layers[1].w * on_flat.layers[1].ra_mean, 1e-12);
}

}  // namespace
}  // namespace dem
