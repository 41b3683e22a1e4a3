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

/// Every field of two overlap reports equal, both complete.
void expect_same_report(const OverlapReport& got, const OverlapReport& want) {
  EXPECT_EQ(got.n_pairs, want.n_pairs);
  EXPECT_EQ(got.n_coincident, want.n_coincident);
  EXPECT_EQ(got.max_overlap, want.max_overlap);
  EXPECT_EQ(got.first_i, want.first_i);
  EXPECT_EQ(got.first_j, want.first_j);
  EXPECT_EQ(got.coincident_i, want.coincident_i);
  EXPECT_EQ(got.coincident_j, want.coincident_j);
  EXPECT_TRUE(got.complete && want.complete);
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
  expect_same_report(two, one);
}

/** The pairs closer than d (1 - 1e-6) over all pairs, minimum image. */
template <int Dim>
OverlapReport brute_overlaps(const Base<Dim>& b, double d) {
  OverlapReport r;
  for (std::size_t i = 0; i < b.particles.size(); ++i)
    for (std::size_t j = i + 1; j < b.particles.size(); ++j) {
      auto diff = (b.particles[j].centre - b.particles[i].centre).eval();
      for (int k = 0; k < DimTraits<Dim>::n_lateral; ++k) {
        const int ax = DimTraits<Dim>::lateral_axes[k];
        diff[ax] = b.box.minimum_image(diff[ax], k);
      }
      const double dist = diff.norm();
      if (!(dist < d * (1.0 - 1e-6))) continue;
      if (r.n_pairs++ == 0) r.first_i = static_cast<int>(i), r.first_j = static_cast<int>(j);
      if (dist < 1e-9 * d && r.n_coincident++ == 0) r.coincident_i = static_cast<int>(i), r.coincident_j = static_cast<int>(j);
      r.max_overlap = std::max(r.max_overlap, (d - dist) / d);
    }
  return r;
}

/** Random bases of several layers in boxes of 1 to 12 d a side (one, two,
 *  three columns and more along an axis), with copies: the scan's report is
 *  the one of the search over all pairs. */
template <int Dim>
void expect_overlaps_as_over_all_pairs() {
  const double d = 1.0;
  std::mt19937_64 rng(17);
  for (const double side : {1.2, 2.5, 3.4, 5.0, 12.0})
    for (const double layers : {1.0, 4.0}) {
      Base<Dim> b;
      for (int k = 0; k < DimTraits<Dim>::n_lateral; ++k) b.box.length[k] = k == 0 ? side : 0.7 * side + 1.0;
      double area = 1.0;
      for (int k = 0; k < DimTraits<Dim>::n_lateral; ++k) area *= b.box.length[k];
      const int n = std::max(3, static_cast<int>(0.8 * area * layers));
      std::uniform_real_distribution<double> u(0.0, 1.0);
      for (int i = 0; i < n; ++i) {
        BaseParticle<Dim> p;
        for (int k = 0; k < DimTraits<Dim>::n_lateral; ++k)
          p.centre[DimTraits<Dim>::lateral_axes[k]] = u(rng) * b.box.length[k];
        p.centre[DimTraits<Dim>::vertical_axis] = u(rng) * layers * d;
        p.diameter = d;
        b.particles.push_back(p);
      }
      b.particles.push_back(b.particles[n / 2]);  // a copy
      const OverlapReport want = brute_overlaps(b, d), got = find_overlaps(b, d);
      SCOPED_TRACE(::testing::Message() << Dim << "D, side " << side << " d, " << layers << " layers, " << n << " particles");
      EXPECT_GE(want.n_pairs, 1u);
      expect_same_report(got, want);
    }
}

TEST(FindOverlaps, FindsThePairsOfTheSearchOverAllPairs2D) { expect_overlaps_as_over_all_pairs<2>(); }
TEST(FindOverlaps, FindsThePairsOfTheSearchOverAllPairs3D) { expect_overlaps_as_over_all_pairs<3>(); }

/** A layer of 100 spheres of d = 1 on a 10 x 10 lattice, `raised` of them
 *  lifted by `lift` d, the others' heights graded over `spread` d. */
Base<3> layer_with_raised(int raised, double lift, double spread) {
  Base<3> b;
  b.box.length = {10.0, 10.0};
  for (int i = 0; i < 100; ++i) {
    BaseParticle<3> p;
    p.centre = Eigen::Vector3d(i % 10 + 0.5, 0.5 + spread * i / 99.0, i / 10 + 0.5);
    p.diameter = 1.0;
    b.particles.push_back(p);
  }
  for (int r = 0; r < raised; ++r) b.particles[37 + 11 * r].centre[1] += lift;
  return b;
}

std::vector<std::string> proud_warnings(Base<3> b) {
  std::vector<std::string> warnings, proud;
  check_base(b, false, warnings);
  for (const auto& w : warnings)
    if (w.find("stand proud") != std::string::npos) proud.push_back(w);
  return proud;
}

// k = 2 of 100: up to two particles more than d/4 above the third highest
// are warned about, the highest named; three are a part of the base.
TEST(BaseCheck, ParticlesStandingProudAreNamedAsTheFewAboveTheRest) {
  const auto one = proud_warnings(layer_with_raised(1, 0.37, 0.0));
  ASSERT_EQ(one.size(), 1u);
  EXPECT_NE(one[0].find("1 particle(s) stand proud"), std::string::npos) << one[0];
  EXPECT_NE(one[0].find("(particle 38 in input order) 0.37 d above"), std::string::npos) << one[0];
  const auto two = proud_warnings(layer_with_raised(2, 0.5, 0.1));
  ASSERT_EQ(two.size(), 1u);
  EXPECT_NE(two[0].find("2 particle(s) stand proud"), std::string::npos) << two[0];
  EXPECT_TRUE(proud_warnings(layer_with_raised(3, 0.5, 0.0)).empty());
  EXPECT_TRUE(proud_warnings(layer_with_raised(1, 0.2, 0.0)).empty());
  // Graded heights: the top 2 % spread over less than d/4, nothing stands proud.
  EXPECT_TRUE(proud_warnings(layer_with_raised(0, 0.0, 3.0)).empty());
  // One lifted above a graded layer whose top 2 % span more than d/4.
  const auto graded = proud_warnings(layer_with_raised(1, 3.0, 2.9));
  ASSERT_EQ(graded.size(), 1u) << "the lifted one stands 3 d above its row";
}

}  // namespace
}  // namespace dem
