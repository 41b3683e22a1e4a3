/** @file
 * @brief 3D only: the critical areas of spherical caps and of a staggered
 *  double layer (the 3D forms of section IV.D's Eq. 14-16, derived in
 *  docs/definitions.md), checked by the tangency they stand for, by their
 *  limits (Eq. 5), and by hand-computed R_a of generated bases.
 */
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/bases/generate.hpp"
#include "core/bases/lattice.hpp"
#include "core/common/errors.hpp"
#include "core/roughness/roughness.hpp"
#include "dim3/critical_area.hpp"

namespace dem {
namespace {

constexpr double d = 0.005;
using K = CriticalModel::Kind;

SlipThresholds thresholds() { return load_slip_thresholds(DEM_TEST_DATA_DIR "/slip_thresholds.json"); }

/// Circumradius squared of the equilateral triangle of area `a`.
double circumradius_squared(double a) { return 4.0 * a / (3.0 * std::numbers::sqrt3); }

TEST(CriticalArea3D, CapsAreTheTangencyOfTheFlowSphereWithThreeCapsAndThePlane) {
  // Caps: spheres of diameter d, centres at c = delta d - d/2 above the plane.
  // The flow sphere (diameter Phi d) on the plane, its centre at Phi d / 2,
  // above the centroid of an equilateral triangle of base centres whose area
  // is A_cr, must touch all three: distance (1 + Phi) d / 2.
  for (double delta : {0.25, 0.5, 0.75, 1.0})
    for (double phi : {1.0, 1.25, 2.0, 3.0}) {
      const double a = dim3::arcs_critical_area(phi, delta, d);
      const double rise = phi * d / 2.0 - (delta * d - d / 2.0);
      const double distance = std::sqrt(circumradius_squared(a) + rise * rise);
      EXPECT_NEAR(distance, (1.0 + phi) * d / 2.0, 1e-15) << delta << ' ' << phi;
    }
  // Staggered: the same with the plane at the top of the lower plane, d/2
  // above its centres, and the upper centres (delta - 1) d above them.
  for (double delta : {1.2, 1.5, 1.8, 2.0})
    for (double phi : {1.0, 2.0}) {
      const double a = dim3::staggered_critical_area(phi, delta, d);
      const double rise = (d / 2.0 + phi * d / 2.0) - (delta - 1.0) * d;
      EXPECT_NEAR(std::sqrt(circumradius_squared(a) + rise * rise), (1.0 + phi) * d / 2.0, 1e-15);
    }
}

TEST(CriticalArea3D, LimitsAreEquation5AndTheMostStableVoid) {
  const auto g = Convention::geometric;
  for (double phi : {1.0, 1.5, 2.0}) {
    const double eq5 = critical_void<3>(phi, d, g, {});
    EXPECT_NEAR(eq5, 3.0 * std::numbers::sqrt3 / 4.0 * phi * d * d, 1e-18);
    EXPECT_NEAR(critical_void<3>(phi, d, g, {K::arcs, 1.0}), eq5, 1e-18);       // full spheres
    EXPECT_NEAR(critical_void<3>(phi, d, g, {K::staggered, 2.0}), eq5, 1e-18);  // plane on a plane
  }
  // Hemispheres: 3 sqrt(3)/4 (1/2)(Phi + 1/2) d^2.
  EXPECT_NEAR(critical_void<3>(1.0, d, g, {K::arcs, 0.5}), 3.0 * std::numbers::sqrt3 / 4.0 * 0.75 * d * d, 1e-18);
  // At Phi = 2 delta - 1 the formula meets A_m (geometric); below it, A_m.
  for (double delta : {0.6, 0.8}) {
    const double phi = 2.0 * delta - 1.0;
    EXPECT_NEAR(dim3::arcs_critical_area(phi, delta, d), most_stable_void<3>(phi, d, g), 1e-18);
    EXPECT_DOUBLE_EQ(critical_void<3>(phi - 0.1, d, g, {K::arcs, delta}), most_stable_void<3>(phi - 0.1, d, g));
  }
  EXPECT_DOUBLE_EQ(critical_void<3>(0.5, d, g, {K::staggered, 1.9}), most_stable_void<3>(0.5, d, g));
  EXPECT_THROW(critical_void<3>(1.0, d, g, {K::arcs, 1.5}), InputError);
  EXPECT_THROW(critical_void<3>(1.0, d, g, {K::arcs, 0.0}), InputError);
  EXPECT_THROW(critical_void<3>(1.0, d, g, {K::staggered, 2.5}), InputError);
}

TEST(CriticalArea3D, StaggeredSpacing) {
  EXPECT_NEAR(dim3::staggered_spacing(1.0, d), std::numbers::sqrt3 * d, 1e-15);  // side by side
  EXPECT_NEAR(dim3::staggered_spacing(dim3::staggered_delta_max, d), d, 1e-12);  // close packed
  EXPECT_NEAR(dim3::staggered_delta_max, 1.0 + std::sqrt(2.0 / 3.0), 1e-15);
  EXPECT_THROW(dim3::staggered_spacing(1.9, d), InputError);
  EXPECT_THROW(dim3::staggered_spacing(0.9, d), InputError);
}

/// Centre distance, periodic images along x and z.
double distance(const Base<3>& base, const BaseParticle<3>& p, const BaseParticle<3>& q) {
  const double dx = base.box.minimum_image(p.centre[0] - q.centre[0], 0);
  const double dz = base.box.minimum_image(p.centre[2] - q.centre[2], 1);
  const double dy = p.centre[1] - q.centre[1];
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

double nearest(const Base<3>& base, int label_a, int label_b) {
  double best = 1e9;
  for (const auto& p : base.particles)
    for (const auto& q : base.particles)
      if (&p != &q && p.label == label_a && q.label == label_b) best = std::min(best, distance(base, p, q));
  return best;
}

TEST(StaggeredDoubleLayer3D, UpperSpheresTouchThreeAndRoughnessIsHandComputed) {
  const double delta = 1.2;
  const Base<3> base = staggered_planes(d, delta, 8, 6, HexOrientation::streamwise);
  const double side = dim3::staggered_spacing(delta, d);
  EXPECT_NEAR(base.thickness() / d, delta, 1e-12);
  EXPECT_NEAR(nearest(base, 0, 0), side, 1e-12);
  EXPECT_NEAR(nearest(base, 1, 1), side, 1e-12);
  EXPECT_NEAR(nearest(base, 1, 0), d, 1e-12);  // resting, touching
  int touching = 0;
  for (const auto& q : base.particles)
    if (q.label == 0) touching += std::abs(distance(base, base.particles.back(), q) - d) < 1e-12 ? 1 : 0;
  EXPECT_EQ(touching, 3);

  RoughnessOptions o;
  o.phi = 1.0;
  o.critical = {K::staggered, delta};
  const auto r = compute_roughness(base, d, o, thresholds());
  ASSERT_EQ(r.layers.size(), 3u);
  // Lower plane on the flat plane (Eq. 5 at Phi = 1: A_cr = A_m, cap 1):
  // R = sqrt(A_ij / A_m) = sqrt((sqrt3/4) 3 delta (2 - delta) / (3 sqrt3 / 4)).
  const double r_low = std::sqrt(delta * (2.0 - delta));
  EXPECT_NEAR(r.layers[1].ra_mean, r_low, 1e-12);
  // Upper plane: capped at sqrt(A_cr / A_m) = sqrt((delta - 1)(2 - (delta - 1))) = 0.6,
  // weight A_cr / A_ij = (delta - 1)(2 - (delta - 1)) / (delta (2 - delta)).
  const double cap = std::sqrt((delta - 1.0) * (2.0 - (delta - 1.0)));
  EXPECT_NEAR(cap, 0.6, 1e-12);
  const double w = cap * cap / (delta * (2.0 - delta));
  EXPECT_NEAR(r.layers[2].ra_mean, cap, 1e-12);
  EXPECT_NEAR(r.layers[2].w, w, 1e-12);
  EXPECT_NEAR(r.ra, w * cap + (1.0 - w) * r_low, 1e-12);
  // A deep stack of such planes: the fold's fixed point, the capped value.
  o.substrate = Substrate::repeat;
  EXPECT_NEAR(compute_roughness(base, d, o, thresholds()).ra, 0.6, 1e-12);
}

TEST(Hemispheres3D, DenseAndOpenLayersAreHandComputed) {
  BaseRequest req;
  req.type = BaseType::arcs;
  req.delta = 0.5;
  req.phi = 1.0;
  req.d = d;
  // Dense: R = sqrt((sqrt3/4) / (3 sqrt3/4)) = 1/sqrt3, below the cap sqrt(3/4).
  req.eps = 0.0;
  auto g = generate_base<3>(req);
  EXPECT_NEAR(g.base.thickness() / d, 0.5, 1e-12);
  ASSERT_TRUE(g.base.critical.has_value());
  EXPECT_NEAR(measure_base(g, thresholds()).ra, 1.0 / std::sqrt(3.0), 1e-12);
  // Spacing 2d: A_ij / A_m = 4/3 > A_cr / A_m = 3/4; w = (3/4) / (4/3).
  req.eps = 1.0;
  g = generate_base<3>(req);
  EXPECT_NEAR(measure_base(g, thresholds()).ra, (0.75 / (4.0 / 3.0)) * std::sqrt(0.75), 1e-12);
}

}  // namespace
}  // namespace dem
