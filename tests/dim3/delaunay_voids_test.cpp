/** @file
 * @brief 3D only: Hero's formula, the periodic Delaunay voids by CGAL (both
 *  methods give the same voids, each once), and the numbers of the paper for
 *  dense hexagonal layers.
 */
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <tuple>

#include <omp.h>

#include "core/bases/lattice.hpp"
#include "core/common/errors.hpp"
#include "core/roughness/roughness.hpp"
#include "dim3/hero.hpp"

namespace dem {
namespace {

using Lateral = DimTraits<3>::Lateral;
constexpr double d = 0.005;

SlipThresholds thresholds() { return load_slip_thresholds(DEM_TEST_DATA_DIR "/slip_thresholds.json"); }

std::vector<Lateral> random_points(int n, double lx, double lz, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Lateral> p(n);
  for (auto& q : p) q = {u(rng) * lx, u(rng) * lz};
  return p;
}

PeriodicBox<3> box(double lx, double lz) {
  PeriodicBox<3> b;
  b.length = {lx, lz};
  return b;
}

/// Voids as sorted (vertex triple, area) for comparison.
std::vector<std::tuple<int, int, int, double>> canonical(const VoidSet<3>& v) {
  std::vector<std::tuple<int, int, int, double>> out;
  for (std::size_t i = 0; i < v.n_voids(); ++i) {
    auto t = v.vertices[i];
    std::sort(t.begin(), t.end());
    out.emplace_back(t[0], t[1], t[2], v.size[i]);
  }
  std::sort(out.begin(), out.end());
  return out;
}

TEST(Hero, AreasOfKnownTriangles) {
  EXPECT_DOUBLE_EQ(dim3::hero_area(3.0, 4.0, 5.0), 6.0);
  EXPECT_DOUBLE_EQ(dim3::hero_area(5.0, 3.0, 4.0), 6.0);
  EXPECT_NEAR(dim3::hero_area(1.0, 1.0, 1.0), std::sqrt(3.0) / 4.0, 1e-16);
  EXPECT_EQ(dim3::hero_area(1.0, 2.0, 3.0), 0.0);  // collinear
  EXPECT_EQ(dim3::hero_area(1.0, 1.0, 3.0), 0.0);  // impossible sides
  // needle: base 1e-8, sides 1 -> area 0.5e-8 sqrt(1 - 0.25e-16)
  EXPECT_NEAR(dim3::hero_area(1.0, 1.0, 1e-8), 0.5e-8, 1e-22);
}

TEST(DelaunayVoids3D, EveryVoidOnceAndTheBoxTiled) {
  for (int n : {3, 4, 7, 20, 500, 5000}) {
    const double lx = 0.15, lz = 0.05;
    const VoidSet<3> v = find_voids<3>(random_points(n, lx, lz, 40 + n), box(lx, lz));
    EXPECT_EQ(v.n_voids(), 2u * n) << n;  // Euler on the torus
    double area = 0.0;
    for (double a : v.size) area += a;
    EXPECT_NEAR(area, lx * lz, 1e-10 * lx * lz) << n;
  }
}

TEST(DelaunayVoids3D, ImagesAndCgalPeriodicGiveTheSameVoids) {
  struct Case {
    int n;
    double lx, lz;
  };
  for (const Case c : {Case{60, 0.05, 0.05}, Case{400, 0.1, 0.1}, Case{300, 0.15, 0.05},
                       Case{250, 0.04, 0.06}}) {
    const auto pts = random_points(c.n, c.lx, c.lz, 1000 + c.n);
    const auto a = canonical(find_voids<3>(pts, box(c.lx, c.lz), Triangulation::images));
    const auto b = canonical(find_voids<3>(pts, box(c.lx, c.lz), Triangulation::periodic));
    ASSERT_EQ(a.size(), b.size()) << c.n;
    for (std::size_t i = 0; i < a.size(); ++i) {
      EXPECT_EQ(std::get<0>(a[i]), std::get<0>(b[i]));
      EXPECT_EQ(std::get<1>(a[i]), std::get<1>(b[i]));
      EXPECT_EQ(std::get<2>(a[i]), std::get<2>(b[i]));
      EXPECT_NEAR(std::get<3>(a[i]), std::get<3>(b[i]), 1e-12 * c.lx * c.lz);
    }
  }
}

TEST(DelaunayVoids3D, PeriodicMethodRefusesIncommensurateBoxes) {
  const auto pts = random_points(50, 0.1, 0.1 * std::numbers::pi, 2);
  EXPECT_THROW(find_voids<3>(pts, box(0.1, 0.1 * std::numbers::pi), Triangulation::periodic),
               InputError);
}

TEST(DelaunayVoids3D, CocircularSquareLatticeIsTriangulatedOnce) {
  // Every four neighbours are cocircular: the degenerate case.
  const int n = 7;
  const double s = 1.3 * d;
  std::vector<Lateral> pts;
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < n; ++k) pts.push_back({i * s, k * s});
  const VoidSet<3> v = find_voids<3>(pts, box(n * s, n * s));
  ASSERT_EQ(v.n_voids(), 2u * n * n);
  for (double a : v.size) EXPECT_NEAR(a, s * s / 2.0, 1e-9 * s * s);
}

TEST(DelaunayVoids3D, LayersOfOneAndTwoParticlesTileTheBox) {
  // A stray particle on top of a poured base is a layer of its own: a
  // periodic layer of N particles has 2N voids covering the box.
  for (const auto& [lx, lz] : {std::pair{0.1, 0.1}, std::pair{0.15, 0.05}}) {
    for (int n : {1, 2}) {
      for (unsigned seed : {1u, 2u, 3u}) {
        const VoidSet<3> v = find_voids<3>(random_points(n, lx, lz, seed), box(lx, lz));
        ASSERT_EQ(v.n_voids(), 2u * n);
        double sum = 0.0;
        for (double a : v.size) sum += a;
        EXPECT_NEAR(sum, lx * lz, 1e-12 * lx * lz) << n << ' ' << seed;
      }
    }
    // Two particles on a centred lattice (the second at the cell centre):
    // four equal voids (a square box makes them cocircular: the jitter decides).
    const VoidSet<3> c = find_voids<3>({{0.0, 0.0}, {lx / 2.0, lz / 2.0}}, box(lx, lz));
    ASSERT_EQ(c.n_voids(), 4u);
    for (double a : c.size) EXPECT_NEAR(a, lx * lz / 4.0, 1e-9 * lx * lz);  // after the 1e-10 jitter
  }
  EXPECT_THROW(find_voids<3>({}, box(0.1, 0.1)), InputError);
}

TEST(Roughness3D, DenseHexagonalLayerBothOrientationsAndConventions) {
  for (HexOrientation o : {HexOrientation::streamwise, HexOrientation::spanwise}) {
    const Base<3> dense = hexagonal_layer(d, d, 10, 8, o, {0.0, 0.0}, d / 2.0);
    for (double phi : {0.5, 1.0, 2.0}) {
      RoughnessOptions opt;
      opt.phi = phi;
      const auto g = compute_roughness(dense, d, opt, thresholds());
      EXPECT_NEAR(g.layers[1].ra_mean, 2.0 / (std::sqrt(3.0) * (1.0 + phi)), 1e-12);
      EXPECT_EQ(g.layers[1].n_voids, 160u);
      opt.convention = Convention::printed;
      const auto p = compute_roughness(dense, d, opt, thresholds());
      EXPECT_NEAR(p.layers[1].ra_mean, 1.0 / ((1.0 + phi) * (1.0 + phi)), 1e-12);
    }
    RoughnessOptions one;
    one.phi = 1.0;
    const auto r = compute_roughness(dense, d, one, thresholds());
    EXPECT_NEAR(r.ra, 0.58, 0.005);  // section IV.C
    EXPECT_EQ(r.slip_class, SlipClass::transition);
  }
}

TEST(Roughness3D, TwoLayerOptimalExample) {
  const Base<3> base = example_base<3>();
  double lo = 1e9, hi = -1e9;
  for (const auto& p : base.particles) {
    lo = std::min(lo, p.centre[1] - d / 2.0);
    hi = std::max(hi, p.centre[1] + d / 2.0);
  }
  EXPECT_NEAR((hi - lo) / d, 1.82, 0.005);  // Fig. 10b
  RoughnessOptions opt;
  opt.phi = 1.0;
  const auto r = compute_roughness(base, d, opt, thresholds());
  ASSERT_EQ(r.layers.size(), 3u);
  EXPECT_NEAR(r.layers[2].eta, std::numbers::pi / (9.0 * std::sqrt(3.0)), 1e-12);  // Eq. (10)
  EXPECT_NEAR(r.layers[2].w, 1.0, 1e-12);
  EXPECT_NEAR(r.ra, 1.0, 1e-12);  // the upper bound at Phi = 1
  // Caps of full height (delta = 1) are whole spheres: Eq. (5) again.
  opt.critical = {CriticalModel::Kind::arcs, 1.0};
  EXPECT_NEAR(compute_roughness(base, d, opt, thresholds()).ra, r.ra, 1e-12);
}

}  // namespace
}  // namespace dem

namespace dem {
namespace {

/// The voids of `pts` with the triangulation on `threads` threads (strips of the box).
std::vector<std::tuple<int, int, int, double>> voids_on(int threads, const std::vector<Lateral>& pts, double lx,
                                                        double lz) {
  const int before = omp_get_max_threads();
  omp_set_num_threads(threads);
  const VoidSet<3> v = find_voids<3>(pts, box(lx, lz), Triangulation::images);
  omp_set_num_threads(before);
  EXPECT_EQ(v.n_voids(), 2 * pts.size()) << threads;
  return canonical(v);
}

// A layer of 50,000 centres and more is triangulated in strips, one a
// thread, merged: the same voids (vertices and areas) as the whole box in
// one, on random centres, a hexagonal lattice with vacancies and the
// cocircular square lattice (perturbed, as in one strip).
TEST(DelaunayVoids3D, StripsOnSeveralThreadsGiveTheOneThreadVoids) {
  const double lx = 0.3, lz = 0.1;
  std::vector<std::pair<const char*, std::vector<Lateral>>> layers;
  layers.emplace_back("random", random_points(60'000, lx, lz, 77));
  {
    std::vector<Lateral> hex;
    const double s = 0.75e-3, h = s * std::sqrt(3.0) / 2.0;
    std::mt19937_64 rng(5);
    std::bernoulli_distribution vacancy(0.1);
    for (int row = 0; row * h < lz - 1e-12; ++row)
      for (int i = 0; (i + 0.5) * s < lx - 1e-12; ++i)
        if (!vacancy(rng)) hex.push_back({(i + 0.5 * (row % 2)) * s, row * h});
    layers.emplace_back("hexagonal with vacancies", hex);
  }
  {
    std::vector<Lateral> square;
    const int nx = 600, nz = 100;
    for (int i = 0; i < nx; ++i)
      for (int k = 0; k < nz; ++k) square.push_back({i * lx / nx, k * lz / nz});
    layers.emplace_back("square lattice", square);
  }
  for (const auto& [name, pts] : layers) {
    ASSERT_GE(pts.size(), 50'000u) << name;
    const auto one = voids_on(1, pts, lx, lz);
    for (int threads : {2, 3}) {
      const auto many = voids_on(threads, pts, lx, lz);
      ASSERT_EQ(many.size(), one.size()) << name << ", " << threads << " threads";
      std::size_t differ = 0;
      for (std::size_t i = 0; i < one.size(); ++i)
        if (std::get<0>(one[i]) != std::get<0>(many[i]) || std::get<1>(one[i]) != std::get<1>(many[i]) ||
            std::get<2>(one[i]) != std::get<2>(many[i]) ||
            std::abs(std::get<3>(one[i]) - std::get<3>(many[i])) > 1e-12 * std::get<3>(one[i]))
          ++differ;
      EXPECT_EQ(differ, 0u) << name << ", " << threads << " threads";
    }
  }
}

// R_a of such a layer on two threads: one thread's to round-off.
TEST(Roughness3D, TwoThreadsGiveOneThreadsRoughness) {
  Base<3> base;
  const double lx = 0.3, lz = 0.12;
  base.box.length = {lx, lz};
  for (const auto& c : random_points(60'000, lx, lz, 91)) base.particles.push_back({{c[0], d / 2.0, c[1]}, d});
  base.origin = "random layer";
  RoughnessOptions options;
  const int before = omp_get_max_threads();
  omp_set_num_threads(1);
  const auto one = compute_roughness<3>(base, d, options, thresholds());
  omp_set_num_threads(2);
  const auto two = compute_roughness<3>(base, d, options, thresholds());
  omp_set_num_threads(before);
  EXPECT_NEAR(two.ra, one.ra, 1e-12 * one.ra);
  EXPECT_NEAR(two.rp, one.rp, 1e-12 * one.rp);
  EXPECT_EQ(two.layers.size(), one.layers.size());
}

}  // namespace
}  // namespace dem
