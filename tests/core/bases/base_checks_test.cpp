/** @file
 * @brief fit_base_to_box: a base repeated to fill the chute box a whole
 *  number of periods, refused otherwise; find_overlaps the same on any
 *  thread count.
 */
#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include "core/bases/base_checks.hpp"
#include "core/common/errors.hpp"
#include "core/engine/threads.hpp"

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

// A sparse layer of 80,000 spheres (columns scanned in blocks, one a
// thread) with overlapping pairs and copies in several blocks: the report
// of two threads is the one of one thread, the first pairs by input order.
TEST(FindOverlaps, TheReportIsTheSameOnAnyThreadCount) {
  Base<3> b;
  const double d = 1.0, L = 400.0;
  b.box.length = {L, L};
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, L);
  for (int i = 0; i < 80000; ++i) {
    BaseParticle<3> p;
    p.centre = Eigen::Vector3d(u(rng), 0.0, u(rng));
    p.diameter = d;
    b.particles.push_back(p);
  }
  for (const int k : {7, 31000, 52000, 79000}) {  // a copy, and a half-overlapping neighbour
    BaseParticle<3> copy = b.particles[k], near = b.particles[k];
    near.centre[0] += 0.5 * d;
    b.particles.push_back(copy);
    b.particles.push_back(near);
  }
  OverlapReport one, two;
  {
    ThreadCountScope scope(1);
    one = find_overlaps(b, d);
  }
  {
    ThreadCountScope scope(2);
    two = find_overlaps(b, d);
  }
  EXPECT_GE(one.n_pairs, 12u);
  EXPECT_EQ(one.n_coincident, 4u);
  EXPECT_EQ(two.n_pairs, one.n_pairs);
  EXPECT_EQ(two.n_coincident, one.n_coincident);
  EXPECT_EQ(two.max_overlap, one.max_overlap);
  EXPECT_EQ(two.first_i, one.first_i);
  EXPECT_EQ(two.first_j, one.first_j);
  EXPECT_EQ(two.coincident_i, one.coincident_i);
  EXPECT_EQ(two.coincident_j, one.coincident_j);
  EXPECT_TRUE(two.complete && one.complete);
}

}  // namespace
}  // namespace dem
