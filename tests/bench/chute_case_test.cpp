// The benchmark's chute case (bench/chute_case.hpp): the fixed base is the
// close-packed layer the README describes, with no seam at the periodic
// boundary, in both dimensions.
#include <gtest/gtest.h>

#include "bench/chute_case.hpp"
#include "dims.hpp"

namespace dem {
namespace {

DEM_TYPED_SUITE(BenchCase);

TYPED_TEST(BenchCase, BaseIsCloseHexagonalOrTouchingWithoutASeam) {
  constexpr int Dim = TypeParam::value;
  const Simulation<Dim> sim = bench::chute<Dim>(30, 10, 0);
  const auto& p = sim.particles();
  const auto& box = sim.box();
  const double d = bench::d;
  ASSERT_EQ(p.size(), Dim == 3 ? 34u * 10u : 30u);
  EXPECT_NEAR(box.length[0], Dim == 3 ? 34 * std::sqrt(3.0) / 2.0 * d : 30 * d, 1e-12);
  // Every base particle touches its nearest neighbours at exactly d (6 in
  // the hexagonal layer, 2 in the line), across the periodic boundary too,
  // and none is closer.
  for (std::size_t i = 0; i < p.size(); ++i) {
    int touching = 0;
    for (std::size_t j = 0; j < p.size(); ++j) {
      if (i == j) continue;
      typename DimTraits<Dim>::Vec dx = p.x[i] - p.x[j];
      for (int a = 0; a < Dim; ++a)
        if (box.periodic[a]) dx[a] -= box.length[a] * std::round(dx[a] / box.length[a]);
      const double r = dx.norm();
      ASSERT_GT(r, d * (1.0 - 1e-9)) << "base particles " << i << " and " << j << " overlap";
      touching += r < d * (1.0 + 1e-9);
    }
    EXPECT_EQ(touching, Dim == 3 ? 6 : 2) << "base particle " << i;
  }
}

}  // namespace
}  // namespace dem
