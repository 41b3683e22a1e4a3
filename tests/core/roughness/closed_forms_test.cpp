/** @file
 * @brief Closed forms of the paper against the numbers it reports
 *  (roughness notes §2-3): bounds (Fig. 9), Phi_0, optimal packings
 *  (Eq. 10), two-layer thickness, the fold (Eq. 9), slip classes.
 */
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>

#include "core/common/errors.hpp"
#include "core/roughness/bounds.hpp"
#include "core/roughness/fold.hpp"
#include "core/roughness/local_roughness.hpp"
#include "core/roughness/packing.hpp"
#include "core/roughness/slip_class.hpp"
#include "dims.hpp"

namespace dem {
namespace {

using std::numbers::pi;
using std::numbers::sqrt3;

TEST(Bounds3D, DenseLayerAtPhiOneIsPointFiftyEight) {
  // Section IV.C: R_a = 0.58 of a dense hexagonal layer at Phi = 1.
  const RoughnessBounds b = roughness_bounds<3>(1.0, Convention::geometric);
  EXPECT_NEAR(b.lower, 1.0 / sqrt3, 1e-12);
  EXPECT_NEAR(b.lower, 0.58, 0.005);
  // The printed Eq. (3) gives 0.25 there (notes §1).
  EXPECT_NEAR(roughness_bounds<3>(1.0, Convention::printed).lower, 0.25, 1e-12);
}

TEST(Bounds3D, BothBoundsAreOneBelowPhiZero) {
  EXPECT_NEAR(phi_0(), 0.1547, 1e-4);
  for (double phi : {0.05, 0.1, 0.15, phi_0()}) {
    const RoughnessBounds b = roughness_bounds<3>(phi, Convention::geometric);
    EXPECT_NEAR(b.lower, 1.0, 1e-12) << phi;
    EXPECT_NEAR(b.upper, 1.0, 1e-12) << phi;
  }
  // Folded on the flat plane a dense layer keeps a weight below 1 (notes §3).
  EXPECT_LT(roughness_bounds<3>(0.1, Convention::geometric).dense_on_flat, 0.95);
  EXPECT_LT(roughness_bounds<3>(0.2, Convention::geometric).lower, 1.0);
}

TEST(Bounds3D, ClosedFormsAgainstPhi) {
  for (double phi : {0.2, 0.5, 0.9, 1.0, 1.25, 2.0, 4.0}) {
    const RoughnessBounds g = roughness_bounds<3>(phi, Convention::geometric);
    const RoughnessBounds p = roughness_bounds<3>(phi, Convention::printed);
    EXPECT_NEAR(g.lower, std::min(1.0, 2.0 / (sqrt3 * (1.0 + phi))), 1e-12);
    EXPECT_NEAR(p.lower, 1.0 / ((1.0 + phi) * (1.0 + phi)), 1e-12);
    if (phi >= 1.0) {
      EXPECT_NEAR(g.upper, 2.0 * std::sqrt(phi) / (1.0 + phi), 1e-12);
      EXPECT_NEAR(p.upper, 3.0 * phi / ((1.0 + phi) * (1.0 + phi)), 1e-12);
    } else {
      EXPECT_NEAR(g.upper, 1.0, 1e-12);
      EXPECT_NEAR(p.upper, 1.0, 1e-12);
    }
    EXPECT_LE(g.lower, g.upper + 1e-15);
  }
  // Both bounds fall towards zero as Phi grows (flat plane limit).
  EXPECT_LT(roughness_bounds<3>(100.0, Convention::geometric).upper, 0.2);
}

TEST(Bounds3D, CriticalAreaIsContinuousAtPhiOneOnlyInTheGeometricConvention) {
  const double below = critical_void<3>(1.0 - 1e-9, 1.0, Convention::geometric, {});
  const double above = critical_void<3>(1.0, 1.0, Convention::geometric, {});
  EXPECT_NEAR(below, above, 1e-8);
  EXPECT_NEAR(above, 3.0 * sqrt3 / 4.0, 1e-12);  // Eq. (5)
  const double printed_below = critical_void<3>(1.0 - 1e-9, 1.0, Convention::printed, {});
  EXPECT_GT(std::abs(printed_below - above), 0.4);
}

TEST(Optimal3D, Equation10AndItsLimits) {
  EXPECT_NEAR(optimal_density<3>(1.0, Convention::geometric), pi / (9.0 * sqrt3), 1e-12);
  EXPECT_NEAR(optimal_density<3>(1.0, Convention::geometric), 0.2, 0.002);
  EXPECT_NEAR(optimal_density<3>(2.0, Convention::geometric), pi / (9.0 * sqrt3) / 2.0, 1e-12);
  // Phi < 1: the critical void is A_m, 0.358 at Phi = 0.5 (notes §3), not 0.403.
  EXPECT_NEAR(optimal_density<3>(0.5, Convention::geometric), 0.358, 5e-4);
  EXPECT_NEAR(optimal_density<3>(0.5, Convention::geometric),
              4.0 * pi / (9.0 * sqrt3 * 2.25), 1e-12);
  // Never denser than close packing, pi / (3 sqrt 3).
  EXPECT_NEAR(optimal_density<3>(0.1, Convention::geometric), pi / (3.0 * sqrt3), 1e-12);
}

TEST(Optimal2D, AreaFractionAtPhiOne) {
  EXPECT_NEAR(optimal_density<2>(1.0, Convention::geometric), pi / 8.0, 1e-12);
  EXPECT_NEAR(optimal_density<2>(1.0, Convention::geometric), 0.39, 0.005);
}

TEST(Optimal, TwoLayerThickness) {
  EXPECT_NEAR(optimal_two_layer_thickness<3>(1.0), 1.82, 0.005);
  EXPECT_NEAR(optimal_two_layer_thickness<2>(1.0), 1.87, 0.005);
}

TEST(Bounds2D, ClosedFormsAgainstPhi) {
  for (double phi : {0.3, 0.5, 1.0, 1.5, 2.0, 3.0}) {
    const RoughnessBounds b = roughness_bounds<2>(phi, Convention::geometric);
    EXPECT_NEAR(b.lower, 1.0 / (1.0 + phi), 1e-12);
    EXPECT_NEAR(b.upper, phi >= 1.0 ? 2.0 * std::sqrt(phi) / (1.0 + phi) : 1.0, 1e-12);
    // A touching line never exceeds the critical length: full weight.
    EXPECT_NEAR(b.dense_on_flat, b.lower, 1e-12);
  }
}

TEST(Packing, DensityAndCompactness) {
  PeriodicBox<3> box3;
  box3.length = {2.0, 3.0};
  EXPECT_NEAR(packing_density<3>(10, 0.1, box3), 10 * pi * 0.01 / (6.0 * 6.0), 1e-15);
  EXPECT_NEAR(packing_density<3>(10, 0.1, box3) / compactness<3>(10, 0.1, box3), 2.0 / 3.0, 1e-14);
  PeriodicBox<2> box2;
  box2.length[0] = 2.0;
  EXPECT_NEAR(packing_density<2>(10, 0.1, box2) / compactness<2>(10, 0.1, box2), pi / 4.0, 1e-14);
  // Eq. (11): A_j = pi d^2 / (12 eta_j).
  EXPECT_NEAR(equivalent_void<3>(0.3, 0.1), pi * 0.01 / (12.0 * 0.3), 1e-15);
  EXPECT_NEAR(equivalent_void<2>(0.3, 0.1), pi * 0.1 / (4.0 * 0.3), 1e-15);
}

TEST(Fold, Equation9FromTheBottomUp) {
  // Flat plane (0) -> layer (R 0.9, w 0.5) -> layer (R 0.6, w 0.8).
  const std::vector<LayerMean> layers{{0.9, 0.5}, {0.6, 0.8}};
  const auto flat = fold_layers(layers, Substrate::flat);
  ASSERT_EQ(flat.size(), 2u);
  EXPECT_DOUBLE_EQ(flat[0], 0.45);
  EXPECT_DOUBLE_EQ(flat[1], 0.8 * 0.6 + 0.2 * 0.45);
  const auto deep = fold_layers(layers, Substrate::repeat);
  EXPECT_DOUBLE_EQ(deep[0], 0.9);
  EXPECT_DOUBLE_EQ(deep[1], 0.8 * 0.6 + 0.2 * 0.9);
  // A layer with full weight shields everything beneath it.
  EXPECT_DOUBLE_EQ(fold_layers({{0.3, 1.0}, {0.7, 1.0}}, Substrate::flat).back(), 0.7);
  EXPECT_TRUE(fold_layers({}, Substrate::flat).empty());
}

TEST(SlipClasses, ThresholdsComeFromTheDataFile) {
  const SlipThresholds t = load_slip_thresholds(DEM_TEST_DATA_DIR "/slip_thresholds.json");
  // Paper III.E, III.F, IV.A.
  EXPECT_DOUBLE_EQ(t.slip_below, 0.51);
  EXPECT_DOUBLE_EQ(t.non_slip_from, 0.62);
  EXPECT_DOUBLE_EQ(t.rp_non_slip_above, 0.8);
  EXPECT_EQ(classify_ra(0.0, t), SlipClass::slip);
  EXPECT_EQ(classify_ra(0.509, t), SlipClass::slip);
  EXPECT_EQ(classify_ra(0.51, t), SlipClass::transition);
  EXPECT_EQ(classify_ra(0.58, t), SlipClass::transition);
  EXPECT_EQ(classify_ra(0.62, t), SlipClass::non_slip);
  EXPECT_FALSE(rp_predicts_non_slip(0.8, t));
  EXPECT_TRUE(rp_predicts_non_slip(0.81, t));
  EXPECT_EQ(to_string(SlipClass::non_slip), "non-slip");
}

TEST(SlipClasses, BadThresholdFilesAreRefused) {
  EXPECT_THROW(load_slip_thresholds("/nonexistent/thresholds.json"), IoError);
  const std::string path = ::testing::TempDir() + "/bad_thresholds.json";
  {
    std::ofstream(path) << "{\"Ra_slip_below\": 0.5}";
  }
  try {
    load_slip_thresholds(path);
    FAIL() << "missing key accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("Ra_non_slip_from"), std::string::npos);
  }
  {
    std::ofstream(path) << "{ not json";
  }
  EXPECT_THROW(load_slip_thresholds(path), InputError);
}

}  // namespace
}  // namespace dem

namespace dem {
namespace {

// The report's R_a never reads as the other side of a threshold.
TEST(RaText, MoreDigitsWhereFourWouldCrossAThreshold) {
  SlipThresholds t;
  t.slip_below = 0.51, t.non_slip_from = 0.62;
  EXPECT_EQ(ra_text(0.619976, t), "0.61998");
  EXPECT_EQ(ra_text(0.62, t), "0.62");
  EXPECT_EQ(ra_text(0.57735, t), "0.5774");
  EXPECT_EQ(ra_text(0.5099999, t), "0.5099999");
  EXPECT_EQ(ra_text(1.0, t), "1");
}

}  // namespace
}  // namespace dem
