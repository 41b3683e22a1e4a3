/** @file
 * @brief The neighbour list against a brute-force search over every pair and
 *  every periodic image, in both dimensions, for periodic axes of two, three
 *  and many cells, polydisperse particles and fixed ones; its rebuild rule
 *  against the contacts of flows that move as a whole or shear over a fixed
 *  layer.
 */
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <tuple>
#include <vector>

#include "core/engine/neighbor_list.hpp"
#include "core/engine/simulation.hpp"
#include "dims.hpp"
#include "engine_setup.hpp"

namespace dem {
namespace {

using testing::dp;
using testing::RestoreThreads;

DEM_TYPED_SUITE(NeighborLists);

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


// The build's passes run on the threads' shares of the particles, cells
// and pairs (above 1024 particles a thread): the list must not depend on
// the thread count. A random layer of 3,200 particles (fixed ones
// among them, some outside the box), built on 1, 2 and 3 threads: the same
// entries, images, owners and springs carried over from a list before,
// and the same as the brute-force search.
TYPED_TEST(NeighborLists, AreTheSameOnAnyThreadCount) {
  constexpr int Dim = TypeParam::value;
  using Vec = typename DimTraits<Dim>::Vec;
  const RestoreThreads restore;
  const double skin = 0.1 * dp;
  const int n = 3200;  // 3 threads from 3072 (threads_for)
  Vec length = Vec::Constant(Dim == 2 ? 60.0 * dp : 12.0 * dp);
  length[1] = 1.0;  // open
  const SimulationBox<Dim> box = SimulationBox<Dim>::chute(length);
  const double height = Dim == 2 ? n / 60.0 * dp : n / 144.0 * dp;
  auto particles = [&](double jitter) {
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    Particles<Dim> p;
    for (int k = 0; k < n; ++k) {
      Vec x;
      for (int a = 0; a < Dim; ++a) x[a] = (a == 1 ? height : length[a]) * u(rng);
      x[0] += (k % 7 == 0 ? 1.0 : 0.0) * length[0] + jitter * dp * (u(rng) - 0.5);
      const double d = dp * (0.8 + 0.4 * u(rng));
      p.add(x, Vec::Zero(), d, 2500.0, 0, x[1] < 1.5 * dp, Inertia::sphere);
    }
    return p;
  };
  struct Entry {
    int owner, j;
    std::array<double, Dim> shift, spring;
    bool operator==(const Entry&) const = default;
  };
  auto entries_on = [&](int threads) {
    omp_set_num_threads(threads);
    NeighborList<Dim> list(skin);
    Particles<Dim> p = particles(0.0);
    list.build(p, box);
    // Springs on every third entry, then a build of moved positions: the
    // pairs still in the list keep theirs.
    for (std::size_t e = 0; e < list.n_entries(); e += 3) {
      list.spring(e) = Vec::Constant(1e-6 * static_cast<double>(e % 97 + 1));
      list.held(e) = 1;
    }
    Particles<Dim> q = particles(0.05);
    list.build(q, box);
    std::vector<Entry> out;
    for (std::size_t i = 0; i < q.size(); ++i)
      for (std::size_t e = list.begin(i); e < list.end(i); ++e) {
        Entry en{list.owners_data()[e], list.neighbor(e), {}, {}};
        EXPECT_EQ(en.owner, static_cast<int>(i));
        for (int a = 0; a < Dim; ++a) en.shift[a] = list.shift(e)[a], en.spring[a] = list.spring(e)[a];
        out.push_back(en);
      }
    return std::pair{out, q};
  };
  const auto [one, q] = entries_on(1);
  const auto expected = brute_force(q, box, skin);
  ASSERT_EQ(one.size(), expected.size());
  for (std::size_t k = 0; k < one.size(); ++k) {
    ASSERT_EQ(one[k].owner, std::get<0>(expected[k])) << k;
    ASSERT_EQ(one[k].j, std::get<1>(expected[k])) << k;
    ASSERT_EQ(one[k].shift, std::get<2>(expected[k])) << k;
  }
  std::size_t carried = 0;
  for (const Entry& en : one) carried += en.spring[0] != 0.0 ? 1 : 0;
  EXPECT_GT(carried, one.size() / 5) << "springs carried over";
  for (const int threads : {2, 3}) {
    const auto [many, q_many] = entries_on(threads);
    EXPECT_TRUE(many == one) << threads << " threads";
  }
}

/// A loose periodic layer of spheres (discs) moving at `u(y)` along x with
/// random velocities of up to `thermal` on top, over a fixed layer when
/// `fixed_layer`; no gravity, no walls.
template <int Dim>
Simulation<Dim> moving_layer(double skin, bool fixed_layer, double (*u)(double), double thermal) {
  using Vec = typename DimTraits<Dim>::Vec;
  const int nx = 8, ny = 5, nz = Dim == 3 ? 5 : 1;
  const double spacing = 1.06 * dp;
  Vec length = Vec::Constant(nz * spacing);
  length[0] = nx * spacing;
  SimulationConfig c = testing::config_with_dt(1e-6);
  c.skin = skin;
  Simulation<Dim> sim(SimulationBox<Dim>::chute(length), testing::one_species(0.9, 0.5), c);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> r(-1.0, 1.0);
  for (int k = 0; k < nx * ny * nz; ++k) {
    const int ix = k % nx, iy = (k / nx) % ny, iz = k / (nx * ny);
    Vec x, v;
    x[0] = (ix + 0.5) * spacing;
    x[1] = (iy + 0.5) * spacing;
    if constexpr (Dim == 3) x[2] = (iz + 0.5) * spacing;
    const bool fixed = fixed_layer && iy == 0;
    for (int a = 0; a < Dim; ++a) v[a] = fixed ? 0.0 : thermal * r(rng);
    if (!fixed) v[0] += u(x[1]);
    sim.add_particle(x, v, dp, 0, fixed);
  }
  return sim;
}

// The list must hold every touching pair at every step whatever the rule
// lets it skip: checked against a brute-force search (every pair, every
// image) every few steps of a plug (the whole layer at 4 m/s with 0.5 m/s
// of random motion, no fixed particle) and of a shear over a fixed layer
// (u = 1000 y / s); and the rule must rebuild less often than "no particle
// moved half the skin" would: at most 0.6 times the builds that rule needs
// at the largest speed, v_max dt steps / (s / 2).
TYPED_TEST(NeighborLists, TheRebuildRuleMissesNoContact) {
  constexpr int Dim = TypeParam::value;
  const double skin = 0.1 * dp;
  struct Flow {
    const char* name;
    bool fixed_layer;
    double (*u)(double);
  };
  const Flow flows[] = {{"plug", false, [](double) { return 4.0; }},
                        {"shear over a fixed layer", true, [](double y) { return 1000.0 * y; }}};
  for (const Flow& f : flows) {
    Simulation<Dim> sim = moving_layer<Dim>(skin, f.fixed_layer, f.u, 0.5);
    const long steps = 2000;
    long checked = 0, touching = 0;
    double v_max = 0.0;
    for (long s = 0; s < steps; ++s) {
      sim.step();
      for (const auto& v : sim.particles().v) v_max = std::max(v_max, v.norm());
      if (s % 5 != 0) continue;
      const std::size_t expected = brute_force(sim.particles(), sim.box(), 0.0).size();
      ASSERT_EQ(sim.contact_stats().n_contacts, expected) << f.name << ", step " << s;
      touching += static_cast<long>(expected);
      ++checked;
    }
    EXPECT_GT(touching, checked) << f.name << ": contacts to miss";
    const double half_skin_builds = steps * v_max * sim.dt() / (0.5 * skin);
    EXPECT_GT(half_skin_builds, 10.0) << f.name;
    EXPECT_LT(sim.neighbor_list().n_builds(), 0.6 * half_skin_builds) << f.name;
  }
}

}  // namespace
}  // namespace dem
