/** @file
 * @brief The neighbour list against a brute-force search over every pair and
 *  every periodic image, in both dimensions, for periodic axes of two, three
 *  and many cells, polydisperse particles and fixed ones.
 */
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <random>
#include <tuple>
#include <vector>

#include "core/engine/neighbor_list.hpp"
#include "dims.hpp"
#include "engine_setup.hpp"

namespace dem {
namespace {

using testing::DimNames;
using testing::Dims;
using testing::dp;

template <class D>
class NeighborLists : public ::testing::Test {};
TYPED_TEST_SUITE(NeighborLists, Dims, DimNames);

/// Every pair (i < j, not both fixed) with an image of j closer than
/// r_i + r_j + skin, with that image's shift; none may have two.
template <int Dim>
std::vector<std::tuple<int, int, std::array<double, Dim>>> brute_force(const Particles<Dim>& p,
                                                                       const SimulationBox<Dim>& box, double skin) {
  using Vec = typename DimTraits<Dim>::Vec;
  std::vector<std::tuple<int, int, std::array<double, Dim>>> pairs;
  const int images = Dim == 2 ? 9 : 27;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      if (p.fixed[i] && p.fixed[j]) continue;
      const double reach = p.radius[i] + p.radius[j] + skin;
      int found = 0;
      for (int code = 0; code < images; ++code) {
        Vec shift = Vec::Zero();
        bool skip = false;
        for (int a = 0, c = code; a < Dim; ++a, c /= 3) {
          const int s = c % 3 - 1;
          if (s != 0 && !box.periodic[a]) skip = true;
          shift[a] = s * box.length[a];
        }
        if (skip || (p.x[i] - p.x[j] - shift).squaredNorm() >= reach * reach) continue;
        std::array<double, Dim> s{};
        for (int a = 0; a < Dim; ++a) s[a] = shift[a];
        pairs.emplace_back(static_cast<int>(i), static_cast<int>(j), s);
        ++found;
      }
      EXPECT_LE(found, 1) << "pair " << i << ", " << j << " within reach through two images";
    }
  return pairs;
}

TYPED_TEST(NeighborLists, HoldExactlyThePairsWithinReachThroughTheirImage) {
  constexpr int Dim = TypeParam::value;
  using Vec = typename DimTraits<Dim>::Vec;
  const double skin = 0.1 * dp;
  // Periodic lengths of 2, 3 and 7 cells of the interaction range (about
  // 1.3 dp with the largest diameter 1.2 dp); the vertical axis open.
  for (const double cells : {2.2, 3.3, 7.5}) {
    SimulationBox<Dim> box = SimulationBox<Dim>::chute(Vec::Constant(cells * 1.31 * dp));
    std::mt19937_64 rng(static_cast<unsigned>(cells * 10));
    std::uniform_real_distribution<double> u(0.0, 1.0);
    Particles<Dim> p;
    const int n = Dim == 2 ? 60 : 150;
    for (int k = 0; k < n; ++k) {
      Vec x;
      for (int a = 0; a < Dim; ++a) x[a] = (a == 1 ? 4.0 * dp : box.length[a]) * u(rng);
      // Some outside the box along periodic axes: the build wraps them.
      x[0] += (k % 5 == 0 ? 1.0 : 0.0) * box.length[0];
      const double d = dp * (0.6 + 0.6 * u(rng));
      p.add(x, Vec::Zero(), d, 2500.0, 0, k % 4 == 0, Inertia::sphere);
    }
    NeighborList<Dim> list(skin);
    list.build(p, box);
    const auto expected = brute_force(p, box, skin);
    std::vector<std::tuple<int, int, std::array<double, Dim>>> got;
    for (std::size_t i = 0; i < p.size(); ++i) {
      for (std::size_t e = list.begin(i); e < list.end(i); ++e) {
        std::array<double, Dim> s{};
        for (int a = 0; a < Dim; ++a) s[a] = list.shift(e)[a];
        got.emplace_back(static_cast<int>(i), list.neighbor(e), s);
        if (e > list.begin(i)) {
          EXPECT_LT(list.neighbor(e - 1), list.neighbor(e)) << "sorted, no duplicates";
        }
      }
    }
    EXPECT_GT(expected.size(), static_cast<std::size_t>(n / 2)) << cells << " cells";
    EXPECT_EQ(got, expected) << cells << " cells";
  }
}

}  // namespace
}  // namespace dem
