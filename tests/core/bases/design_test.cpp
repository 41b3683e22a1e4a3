/** @file
 * @brief Design for a target R_a: reached within 0.02 where the bounds
 *  allow, refused clearly where they do not.
 */
#include <gtest/gtest.h>

#include "core/bases/design.hpp"
#include "core/common/errors.hpp"
#include "core/roughness/slip_class.hpp"
#include "tests/dims.hpp"

namespace dem {
namespace {


DEM_TYPED_SUITE(BaseDesign);

TYPED_TEST(BaseDesign, ReachesTargetsWithinTheBounds) {
  constexpr int Dim = TypeParam::value;
  const auto thresholds = load_slip_thresholds(DEM_TEST_DATA_DIR "/slip_thresholds.json");
  for (double phi : {0.5, 1.0, 2.0}) {
    BaseRequest r;
    r.phi = phi;
    for (double target : {0.3, 0.55, 0.62, 0.8}) {
      const Design<Dim> design = design_base<Dim>(r, target, thresholds);
      if (target > design.largest) {
        EXPECT_FALSE(design.reached);
        continue;
      }
      EXPECT_TRUE(design.reached) << "Phi " << phi << " target " << target << ": " << design.message;
      EXPECT_NEAR(design.report.ra, target, 0.02) << "Phi " << phi;
      // The report is of the base returned: measuring it again gives the same.
      EXPECT_DOUBLE_EQ(measure_base(design.base, thresholds).ra, design.report.ra);
    }
  }
}

TYPED_TEST(BaseDesign, OptimalIsTheLargestAndOutOfReachIsSaid) {
  constexpr int Dim = TypeParam::value;
  const auto thresholds = load_slip_thresholds(DEM_TEST_DATA_DIR "/slip_thresholds.json");
  BaseRequest r;
  const Design<Dim> optimal = design_base<Dim>(r, std::nullopt, thresholds);
  EXPECT_TRUE(optimal.reached);
  EXPECT_EQ(optimal.base.request.layers, 2);
  EXPECT_DOUBLE_EQ(optimal.report.ra, optimal.largest);
  // At Phi = 1 the optimal base reaches R_a = 1, the most there is; at
  // Phi = 3 it does not, and a target between is out of reach.
  EXPECT_DOUBLE_EQ(optimal.largest, 1.0);
  BaseRequest coarse;
  coarse.phi = 3.0;
  const double largest = design_base<Dim>(coarse, std::nullopt, thresholds).largest;
  ASSERT_LT(largest, 0.95);
  const Design<Dim> beyond = design_base<Dim>(coarse, 0.5 * (largest + 1.0), thresholds);
  EXPECT_FALSE(beyond.reached);
  EXPECT_NE(beyond.message.find("not reachable"), std::string::npos);
  EXPECT_THROW(design_base<Dim>(r, -0.1, thresholds), InputError);
  EXPECT_THROW(design_base<Dim>(r, 1.2, thresholds), InputError);  // R_a <= 1 by definition
}

}  // namespace
}  // namespace dem
