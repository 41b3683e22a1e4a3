/** @file
 * @brief fit_base_to_box: a base repeated to fill the chute box a whole
 *  number of periods, refused otherwise.
 */
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/bases/base_checks.hpp"
#include "core/common/errors.hpp"

namespace dem {
namespace {

Base<2> line_of(int n, double d, double period) {
  Base<2> b;
  for (int i = 0; i < n; ++i) {
    BaseParticle<2> p;
    p.centre = Eigen::Vector2d((i + 0.5) * period / n, 0.0);
    p.diameter = d;
    b.particles.push_back(p);
  }
  b.box.length[0] = period;
  b.origin = "test line";
  return b;
}

TEST(FitBaseToBox, RepeatsAWholeNumberOfPeriods) {
  Base<2> b = line_of(4, 0.005, 0.02);
  std::vector<std::string> warnings;
  fit_base_to_box(b, {BoxLength{0.06, "length"}}, warnings);
  EXPECT_EQ(b.particles.size(), 12u);
  EXPECT_DOUBLE_EQ(b.box.length[0], 0.06);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("repeated 3 times"), std::string::npos) << warnings[0];
  // The copies continue the lattice: the fifth particle one period after the first.
  EXPECT_NEAR(b.particles[4].centre[0] - b.particles[0].centre[0], 0.02, 1e-15);
}

TEST(FitBaseToBox, KeepsItsOwnBoxAndRefusesWhatDoesNotFit) {
  std::vector<std::string> warnings;
  Base<2> own = line_of(4, 0.005, 0.02);
  fit_base_to_box(own, {BoxLength{std::nullopt, "length"}}, warnings);
  EXPECT_EQ(own.particles.size(), 4u);
  EXPECT_TRUE(warnings.empty());
  Base<2> b = line_of(4, 0.005, 0.02);
  EXPECT_THROW(fit_base_to_box(b, {BoxLength{0.025, "length"}}, warnings), InputError);  // 1.25 periods
  EXPECT_THROW(fit_base_to_box(b, {BoxLength{0.01, "length"}}, warnings), InputError);   // narrower than the base
  EXPECT_THROW(fit_base_to_box(b, {BoxLength{-1.0, "length"}}, warnings), InputError);
  Base<2> boxless = line_of(4, 0.005, 0.02);
  boxless.box.length[0] = 0.0;
  try {
    fit_base_to_box(boxless, {BoxLength{std::nullopt, "length"}}, warnings);
    FAIL() << "a base without a box and no length was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--length"), std::string::npos) << e.what();
  }
  fit_base_to_box(boxless, {BoxLength{0.03, "length"}}, warnings);
  EXPECT_DOUBLE_EQ(boxless.box.length[0], 0.03);
}

}  // namespace
}  // namespace dem
