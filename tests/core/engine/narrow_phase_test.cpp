/** @file
 * @brief The AVX-512 narrow phase against the test of one list entry at a
 *  time: the same touching pairs in the same order (owner, neighbour,
 *  entry), their separations bitwise, and the same stale entries, over
 *  chunks of every size of a polydisperse layer with periodic images
 *  (image codes above and below 16), fixed particles, held flags set at
 *  random, and pairs at the contact distance to the last bit.
 */
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "core/engine/narrow_phase.hpp"
#include "core/engine/neighbor_list.hpp"
#include "dims.hpp"
#include "engine_setup.hpp"

namespace dem {
namespace {

using testing::dp;
using testing::cpu_has_avx512;

DEM_TYPED_SUITE(NarrowPhases);

TYPED_TEST(NarrowPhases, Avx512IsTheTestOfOneEntryAtATime) {
  constexpr int Dim = TypeParam::value;
  using Vec = typename DimTraits<Dim>::Vec;
  const NarrowPhase<Dim> narrow = narrow_phase_avx512<Dim>();
  if (narrow == nullptr || !cpu_has_avx512()) GTEST_SKIP() << "no AVX-512 narrow phase in this build or on this machine";
  constexpr int S = NarrowPhaseArgs<Dim>::position_stride;
  // Periodic lengths of 2.7, 3.7 and 6.1 interaction ranges (1.6 dp with
  // the largest diameter, 1.2 dp, and the skin).
  for (const double cells : {3.3, 4.5, 7.5}) {
    SimulationBox<Dim> box = SimulationBox<Dim>::chute(Vec::Constant(cells * 1.31 * dp));
    std::mt19937_64 rng(static_cast<unsigned>(cells * 10));
    std::uniform_real_distribution<double> u(0.0, 1.0);
    Particles<Dim> p;
    const int n = static_cast<int>((Dim == 2 ? 8.0 : 30.0) * cells * (Dim == 2 ? 1.0 : cells));
    for (int k = 0; k < n; ++k) {
      Vec x;
      for (int a = 0; a < Dim; ++a) x[a] = (a == 1 ? 3.0 * dp : box.length[a]) * u(rng);
      p.add(x, Vec::Zero(), dp * (0.6 + 0.6 * u(rng)), 2500.0, 0, k % 7 == 0, Inertia::sphere);
    }
    NeighborList<Dim> list(0.4 * dp);  // a wide skin: many entries apart
    list.build(p, box);
    ASSERT_GT(list.n_entries(), static_cast<std::size_t>(n));
    // A neighbour moved to exactly touch its owner for some entries (the
    // distance test's edge), held flags at random.
    for (std::size_t i = 0; i < p.size(); i += 5)
      if (list.end(i) > list.begin(i)) {
        const std::size_t e = list.begin(i);
        const int j = list.neighbor(e);
        const Vec d = p.x[i] - p.x[j] - list.shift(e);
        p.x[j] = p.x[i] - list.shift(e) - d * ((p.radius[i] + p.radius[j]) / d.norm());
      }
    for (std::size_t e = 0; e < list.n_entries(); ++e) list.held(e) = u(rng) < 0.5 ? 1 : 0;
    std::vector<double> position(p.size() * S, 0.0);
    for (std::size_t i = 0; i < p.size(); ++i) {
      for (int a = 0; a < Dim; ++a) position[i * S + a] = p.x[i][a];
      position[i * S + Dim] = p.radius[i];
    }
    std::vector<double> table(Dim * 32, 0.0);
    for (int code = 0; code < 27; ++code)
      for (int a = 0; a < Dim; ++a) table[a * 32 + code] = list.image_shift(code)[a];
    int upper_images = 0, touching = 0, stale_total = 0;
    for (std::size_t chunk : {1, 3, 8, 64}) {
      for (std::size_t c0 = 0; c0 < p.size(); c0 += chunk) {
        const std::size_t c1 = std::min(p.size(), c0 + chunk);
        const std::size_t room = list.begin(c1) - list.begin(c0) + 8;
        std::vector<int> ci(room, -1), cj(room, -1);
        std::vector<std::size_t> ce(room), stale(room);
        std::array<std::vector<double>, Dim> dx;
        NarrowPhaseArgs<Dim> a;
        a.position = position.data();
        a.offsets = list.offsets_data();
        a.neighbors = list.neighbors_data();
        a.owners = list.owners_data();
        a.images = list.images_data();
        a.held = list.held_data();
        a.shift_table = table.data();
        a.c0 = c0, a.c1 = c1;
        a.contact_i = ci.data(), a.contact_j = cj.data(), a.contact_e = ce.data(), a.stale = stale.data();
        for (int d = 0; d < Dim; ++d) dx[d].assign(room, 0.0), a.dx[d] = dx[d].data();
        const std::size_t n_c = narrow(a);
        std::size_t k = 0, s = 0;
        for (std::size_t i = c0; i < c1; ++i)
          for (std::size_t e = list.begin(i); e < list.end(i); ++e) {
            const int j = list.neighbor(e);
            const Vec d = p.x[i] - p.x[j] - list.shift(e);
            const double rsum = p.radius[i] + p.radius[j];
            const bool touch = d.squaredNorm() < rsum * rsum;
            if (chunk == 1 && touch && list.shift(e) != list.image_shift(13)) {
              int code = 0;
              while (list.image_shift(code) != list.shift(e)) ++code;
              upper_images += code >= 16 ? 1 : 0;
            }
            if (touch) {
              ASSERT_LT(k, n_c) << "entry " << e;
              EXPECT_EQ(ci[k], static_cast<int>(i));
              EXPECT_EQ(cj[k], j);
              EXPECT_EQ(ce[k], e);
              for (int a2 = 0; a2 < Dim; ++a2) EXPECT_EQ(dx[a2][k], d[a2]) << "entry " << e << ", axis " << a2;
              ++k;
            } else if (list.held(e)) {
              ASSERT_LT(s, a.n_stale) << "entry " << e;
              EXPECT_EQ(stale[s], e);
              ++s;
            }
          }
        EXPECT_EQ(n_c, k);
        EXPECT_EQ(a.n_stale, s);
        if (chunk == 1) touching += static_cast<int>(k), stale_total += static_cast<int>(s);
      }
    }
    EXPECT_GT(touching, n / 2) << cells << " cells";
    EXPECT_GT(stale_total, n / 2) << cells << " cells";
    if constexpr (Dim == 3) {
      EXPECT_GT(upper_images, 0) << "no touching pair through an image code of 16 or more";
    }
  }
}

}  // namespace
}  // namespace dem
