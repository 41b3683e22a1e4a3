// The six-nearest search of psi_6 against the search over all pairs, and
// psi_6 on lattices whose value is known.
#include "core/geometry/bond_order.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace dem {
namespace {

using Points = std::vector<Eigen::Vector2d>;

/** The six nearest of `j` over all pairs, by squared distance then index. */
std::vector<SixNearest::Bond> brute_six(const SixNearest& grid, const Points& x, std::size_t j) {
  std::vector<SixNearest::Bond> all;
  for (std::size_t k = 0; k < x.size(); ++k)
    if (k != j) all.emplace_back(grid.bond(j, k).squaredNorm(), k);
  std::sort(all.begin(), all.end());
  all.resize(std::min<std::size_t>(6, all.size()));
  return all;
}

void expect_same_as_brute(const Points& x, const Eigen::Vector2d& box, std::array<bool, 2> periodic) {
  const SixNearest grid(x, box, periodic);
  std::vector<SixNearest::Bond> near;
  for (std::size_t j = 0; j < x.size(); ++j) {
    grid.of(j, near);
    const auto want = brute_six(grid, x, j);
    ASSERT_EQ(near.size(), want.size()) << "point " << j;
    for (std::size_t q = 0; q < want.size(); ++q) {
      EXPECT_EQ(near[q].second, want[q].second) << "point " << j << ", neighbour " << q;
      EXPECT_EQ(near[q].first, want[q].first);
    }
  }
}

Points random_points(std::size_t n, const Eigen::Vector2d& box, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Points x(n);
  for (auto& p : x) p = Eigen::Vector2d(u(rng) * box[0], u(rng) * box[1]);
  return x;
}

/** A triangular lattice of `rows` x `per` sites at spacing 1 (rows along the
 *  second axis), commensurate with its periodic box. */
Points lattice(int rows, int per, Eigen::Vector2d& box) {
  const double gap = std::numbers::sqrt3 / 2.0;
  box = Eigen::Vector2d(rows * gap, per);
  Points x;
  for (int r = 0; r < rows; ++r)
    for (int k = 0; k < per; ++k) x.emplace_back(r * gap, k + 0.5 * (r % 2));
  return x;
}

TEST(SixNearest, FindsTheSameSixAsTheSearchOverAllPairs) {
  for (std::array<bool, 2> periodic : {std::array{true, true}, std::array{false, false}, std::array{true, false}}) {
    for (const Eigen::Vector2d& box : {Eigen::Vector2d(10.0, 10.0), Eigen::Vector2d(40.0, 1.5),
                                      Eigen::Vector2d(0.8, 30.0)})
      for (std::size_t n : {7u, 12u, 60u, 500u}) {
        SCOPED_TRACE(::testing::Message() << "box " << box.transpose() << ", n " << n << ", periodic "
                                          << periodic[0] << periodic[1]);
        expect_same_as_brute(random_points(n, box, static_cast<unsigned>(n)), box, periodic);
      }
  }
}

TEST(SixNearest, BreaksTheLatticesTiesByIndex) {
  // A lattice with vacancies: every site has shells of exactly equal
  // distances, the sixth and seventh neighbours tied wherever one is missing.
  Eigen::Vector2d box;
  Points x = lattice(12, 10, box);
  std::mt19937_64 rng(3);
  std::shuffle(x.begin(), x.end(), rng);
  x.resize(x.size() * 3 / 4);
  expect_same_as_brute(x, box, {true, true});
  expect_same_as_brute(x, box, {false, false});
}

TEST(SixNearest, PointsOnALineHaveTheirNeighboursAlongIt) {
  Points x;
  for (int k = 0; k < 30; ++k) x.emplace_back(0.5 * k * k, 2.0);
  expect_same_as_brute(x, Eigen::Vector2d(1000.0, 4.0), {false, false});
}

TEST(HexaticOrder, IsOneOnAPerfectTriangularLattice) {
  Eigen::Vector2d box;
  const Points x = lattice(20, 17, box);
  const BondOrder order = hexatic_order(x, box, {true, true});
  EXPECT_NEAR(order.global, 1.0, 1e-12);
  EXPECT_NEAR(order.local, 1.0, 1e-12);
}

TEST(HexaticOrder, IsSmallOnRandomPointsAndEqualsTheSumOverAllPairs) {
  const Eigen::Vector2d box(40.0, 40.0);
  const Points x = random_points(1500, box, 11);
  const BondOrder order = hexatic_order(x, box, {true, true});
  // A liquid: global psi_6 of order 1/sqrt(N) = 0.026, local far below 1.
  EXPECT_LT(order.global, 0.08);
  EXPECT_GT(order.local, 0.2);
  EXPECT_LT(order.local, 0.6);
  const SixNearest grid(x, box, {true, true});
  std::complex<double> sum = 0.0;
  double local = 0.0;
  for (std::size_t j = 0; j < x.size(); ++j) {
    std::complex<double> psi = 0.0;
    for (const auto& [r2, k] : brute_six(grid, x, j)) psi += hexatic_phase(grid.bond(j, k));
    sum += psi / 6.0;
    local += std::abs(psi / 6.0);
  }
  EXPECT_NEAR(order.global, std::abs(sum) / x.size(), 1e-14);
  EXPECT_NEAR(order.local, local / x.size(), 1e-14);
}

}  // namespace
}  // namespace dem
