/** @file
 * @brief 2D only: gaps along x (Eq. 4), critical lengths (Eq. 6, 14, 15),
 *  the staggered spacing (Eq. 16) and the paper's R_a = 0.6 of the staggered
 *  delta = 1.2 base (section IV.D, roughness notes §2).
 */
#include <gtest/gtest.h>

#include <cmath>

#include "core/bases/lattice.hpp"
#include "core/common/errors.hpp"
#include "core/roughness/roughness.hpp"
#include "dim2/critical_length.hpp"

namespace dem {
namespace {

constexpr double d = 0.005;

SlipThresholds thresholds() { return load_slip_thresholds(DEM_TEST_DATA_DIR "/slip_thresholds.json"); }

CriticalModel model(CriticalModel::Kind k, double delta) { return CriticalModel{k, delta}; }

TEST(Gaps2D, PeriodicGapsAlongX) {
  PeriodicBox<2> box;
  box.length[0] = 1.0;
  std::vector<DimTraits<2>::Lateral> x(3);
  x[0][0] = 0.95;
  x[1][0] = 0.1;
  x[2][0] = 0.5;
  const VoidSet<2> v = find_voids<2>(x, box);
  ASSERT_EQ(v.n_voids(), 3u);
  std::vector<double> gaps = v.size;
  std::sort(gaps.begin(), gaps.end());
  EXPECT_NEAR(gaps[0], 0.15, 1e-12);
  EXPECT_NEAR(gaps[1], 0.4, 1e-12);
  EXPECT_NEAR(gaps[2], 0.45, 1e-12);
  // one particle: the gap to its own image
  const VoidSet<2> one = find_voids<2>({x[0]}, box);
  ASSERT_EQ(one.n_voids(), 1u);
  EXPECT_DOUBLE_EQ(one.size[0], 1.0);
  EXPECT_THROW(find_voids<2>({}, box), InputError);
}

TEST(CriticalLength2D, Equation6AndItsLimit) {
  EXPECT_DOUBLE_EQ(most_stable_void<2>(1.0, d, Convention::geometric), 2.0 * d);
  EXPECT_NEAR(critical_void<2>(2.0, d, Convention::geometric, {}), 2.0 * std::sqrt(2.0) * d, 1e-15);
  EXPECT_NEAR(critical_void<2>(0.5, d, Convention::geometric, {}), 1.5 * d, 1e-15);  // L_m
}

TEST(CriticalLength2D, ArcsEquation14) {
  using K = CriticalModel::Kind;
  for (double phi : {0.5, 1.0, 2.0}) {
    // semicircles: sqrt(2 Phi + 1) d; full circles: Eq. (6)
    EXPECT_NEAR(critical_void<2>(phi, d, Convention::geometric, model(K::arcs, 0.5)),
                std::sqrt(2.0 * phi + 1.0) * d, 1e-15);
    if (phi >= 1.0) {
      EXPECT_NEAR(critical_void<2>(phi, d, Convention::geometric, model(K::arcs, 1.0)),
                  2.0 * std::sqrt(phi) * d, 1e-15);
    }
  }
  // Outside Phi >= 2 delta - 1 the critical length is L_m (notes §3).
  EXPECT_NEAR(critical_void<2>(0.5, d, Convention::geometric, model(K::arcs, 1.0)), 1.5 * d, 1e-15);
  EXPECT_LT(dim2::arcs_critical_length(0.5, 1.0, d), 1.5 * d);
  EXPECT_THROW(critical_void<2>(1.0, d, Convention::geometric, model(K::arcs, 1.5)), InputError);
  EXPECT_THROW(critical_void<2>(1.0, d, Convention::geometric, model(K::arcs, 0.0)), InputError);
}

TEST(CriticalLength2D, StaggeredEquations15And16) {
  using K = CriticalModel::Kind;
  EXPECT_NEAR(critical_void<2>(1.0, d, Convention::geometric, model(K::staggered, 1.2)), 1.2 * d, 1e-15);
  EXPECT_NEAR(critical_void<2>(1.5, d, Convention::geometric, model(K::staggered, 2.0)),
              2.0 * std::sqrt(1.5) * d, 1e-15);
  EXPECT_NEAR(dim2::staggered_spacing(1.2, d), 1.96 * d, 0.001 * d);
  EXPECT_NEAR(dim2::staggered_spacing(dim2::staggered_delta_max, d), d, 1e-12);
  EXPECT_NEAR(dim2::staggered_spacing(1.0, d), 2.0 * d, 1e-15);
  EXPECT_THROW(dim2::staggered_spacing(1.9, d), InputError);
  EXPECT_THROW(dim2::staggered_spacing(0.9, d), InputError);
  // Outside Phi >= 2 delta - 3: L_m.
  EXPECT_NEAR(critical_void<2>(0.5, d, Convention::geometric, model(K::staggered, 1.9)), 1.5 * d, 1e-15);
  EXPECT_THROW(critical_void<2>(1.0, d, Convention::geometric, model(K::staggered, 2.5)), InputError);
}

TEST(Staggered2D, PaperValueIsTheDeepStackFixedPoint) {
  const double delta = 1.2;
  const Base<2> rows = staggered_rows(d, delta, 20);
  RoughnessOptions o;
  o.phi = 1.0;
  o.critical = model(CriticalModel::Kind::staggered, delta);
  // A deep stack of staggered rows (every row on a staggered row): 0.6.
  o.substrate = Substrate::repeat;
  const auto deep = compute_roughness(rows, d, o, thresholds());
  EXPECT_NEAR(deep.ra, 0.6, 1e-12);
  ASSERT_EQ(deep.layers.size(), 2u);
  const double spacing = 2.0 * std::sqrt(delta * (2.0 - delta));  // Eq. (16), in d
  const double w_top = 1.2 / spacing;                             // L_cr / L_ij
  EXPECT_NEAR(deep.layers[1].w, w_top, 1e-12);
  EXPECT_NEAR(w_top, 0.612, 0.001);
  EXPECT_NEAR(deep.layers[1].ra_mean, 0.6, 1e-12);  // capped L_cr / L_m
  // The two rows on a flat plane: the lower row's reference is the plane (Eq. 6).
  o.substrate = Substrate::flat;
  const auto flat = compute_roughness(rows, d, o, thresholds());
  const double r_low = spacing / 2.0;  // L_ij / L_m, below its cap 2/2
  EXPECT_NEAR(flat.layers[1].ra_mean, r_low, 1e-12);
  EXPECT_NEAR(flat.ra, w_top * 0.6 + (1.0 - w_top) * r_low, 1e-12);
}

TEST(Arcs2D, SemicircleLine) {
  RoughnessOptions o;
  o.phi = 1.0;
  o.critical = model(CriticalModel::Kind::arcs, 0.5);
  const double cap = std::sqrt(3.0) / 2.0;  // L_cr / L_m
  for (double spacing : {1.5, 2.0, 2.5}) {
    const auto r = compute_roughness(disc_line(d, spacing * d, 12, 0.0, 0.0), d, o, thresholds());
    const double w = std::min(1.0, std::sqrt(3.0) / spacing);
    EXPECT_NEAR(r.ra, w * std::min(spacing / 2.0, cap), 1e-12) << spacing;
  }
}

TEST(Roughness2D, Set11LineOfDiscs) {
  // Eq. (4) with (6): R_ai = (1 + eps) / (1 + Phi), capped at 2 sqrt(Phi) / (1 + Phi).
  RoughnessOptions o;
  for (double phi : {0.5, 1.0, 2.0})
    for (double eps : {0.0, 0.2, 0.4, 0.6, 0.8, 0.9, 1.0}) {
      o.phi = phi;
      const auto r = compute_roughness(disc_line(d, (1.0 + eps) * d, 10, 0.0, 0.0), d, o, thresholds());
      const double l_cr = phi >= 1.0 ? 2.0 * std::sqrt(phi) : 1.0 + phi;
      const double cap = l_cr / (1.0 + phi);
      const double w = std::min(1.0, l_cr / (1.0 + eps));
      EXPECT_NEAR(r.ra, w * std::min((1.0 + eps) / (1.0 + phi), cap), 1e-12)
          << "phi " << phi << " eps " << eps;
    }
}

}  // namespace
}  // namespace dem
