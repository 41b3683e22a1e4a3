/** @file
 * @brief 2D only: the bases of section IV.D that are not a line of discs,
 *  triangular asperities (Fig. 17b) and beads on a drum wall (Fig. 17d):
 *  hand-computed cases, the resting geometry found numerically, and the
 *  flat line of discs (Eq. 4, 6) as the limit of an infinite drum.
 */
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/common/errors.hpp"
#include "dim2/drum.hpp"
#include "dim2/triangular_asperities.hpp"

namespace dem {
namespace {

using dim2::TriangularAsperities;

TEST(TriangularAsperities2D, HandComputedCases) {
  // Right-angled teeth (delta = 1/2, alpha = 45 deg), Phi = 1: L_flank =
  // sin 45 < b, so the disc always rests on the flanks, R_ai = sin 45;
  // it reaches the floor at L_cr = b + d_p tan 22.5 = sqrt 2.
  auto a = dim2::triangular_asperity_roughness({1.0, 0.5, 0.0});
  EXPECT_NEAR(a.flank_angle_deg, 45.0, 1e-12);
  EXPECT_FALSE(a.apex_contact);
  EXPECT_NEAR(a.l_cr, std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(a.ra, std::sqrt(0.5), 1e-12);
  a = dim2::triangular_asperity_roughness({1.0, 0.5, 1.0});  // L = 2 b: w = sqrt(2)/2
  EXPECT_NEAR(a.w, std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(a.ra, 0.5, 1e-12);
  // Tall teeth (delta = 2), Phi = 2, L = 1.5 b: on the apexes, R = L/d_p.
  a = dim2::triangular_asperity_roughness({2.0, 2.0, 0.5});
  EXPECT_TRUE(a.apex_contact);
  EXPECT_FALSE(a.critical_on_apexes);  // radius 1 b < height 2 b
  EXPECT_NEAR(a.ra, 0.75, 1e-12);
  EXPECT_NEAR(a.l_cr, 1.0 + 2.0 * (std::sqrt(17.0) - 1.0) / 4.0, 1e-12);
  // A big disc on slender teeth (delta = 1, Phi = 4): the floor is reached
  // on the apexes, L_cr = 2 sqrt(delta (Phi - delta)) = 2 sqrt 3 < L_flank.
  a = dim2::triangular_asperity_roughness({4.0, 1.0, 2.0});
  EXPECT_TRUE(a.critical_on_apexes);
  EXPECT_NEAR(a.l_cr, 2.0 * std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(a.ra, 0.75, 1e-12);
  a = dim2::triangular_asperity_roughness({4.0, 1.0, 4.0});  // L = 5 b
  EXPECT_NEAR(a.ra, (2.0 * std::sqrt(3.0) / 5.0) * (2.0 * std::sqrt(3.0) / 4.0), 1e-12);  // 0.6
  EXPECT_THROW(dim2::triangular_asperity_roughness({1.0, 0.0, 0.0}), InputError);
  EXPECT_THROW(dim2::triangular_asperity_roughness({1.0, 0.5, -0.1}), InputError);
  EXPECT_THROW(dim2::triangular_asperity_roughness({0.0, 0.5, 0.0}), InputError);
}

/// Distance from (x, y) to the segment (ax, ay)-(bx, by), and the nearest point.
double to_segment(double x, double y, double ax, double ay, double bx, double by, double& px, double& py) {
  const double vx = bx - ax, vy = by - ay;
  const double t = std::clamp(((x - ax) * vx + (y - ay) * vy) / (vx * vx + vy * vy), 0.0, 1.0);
  px = ax + t * vx;
  py = ay + t * vy;
  return std::hypot(x - px, y - py);
}

struct Rest {
  double sin_gamma;  ///< horizontal part of the contact normal
  bool on_floor;
};

/// The disc lowered on the void's midline until it touches the profile
/// (apexes at x = +-L/2, y = 0; flanks to the floor y = -delta at
/// x = +-(L/2 - 1/2); the floor between), by bisection on its height.
Rest rest_numerically(const TriangularAsperities& t) {
  const double r = t.phi / 2.0, half = (1.0 + t.eps) / 2.0;
  const double segs[3][4] = {{half, 0.0, half - 0.5, -t.delta},
                             {half - 0.5, -t.delta, -(half - 0.5), -t.delta},
                             {-(half - 0.5), -t.delta, -half, 0.0}};
  auto gap = [&](double yc, double& px, double& py, int& which) {
    double best = 1e300;
    for (int k = 0; k < 3; ++k) {
      double qx, qy;
      const double dist = to_segment(0.0, yc, segs[k][0], segs[k][1], segs[k][2], segs[k][3], qx, qy);
      if (dist < best) best = dist, px = qx, py = qy, which = k;
    }
    return best - r;
  };
  double lo = -t.delta + r - 1e-9, hi = r + 10.0;  // lo: the disc on the floor or below
  double px = 0.0, py = 0.0;
  int which = 0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (gap(mid, px, py, which) < 0.0 ? lo : hi) = mid;
  }
  gap(hi, px, py, which);
  return {std::abs(px) / r, which == 1 && std::abs(px) < half - 0.5 - 1e-9};
}

TEST(TriangularAsperities2D, ClosedFormsAgreeWithTheRestingDiscFoundNumerically) {
  for (double phi : {0.5, 1.0, 2.0, 4.0})
    for (double delta : {0.25, 0.5, 1.0, 2.0})
      for (double eps : {0.0, 0.3, 1.0, 2.5}) {
        const TriangularAsperities t{phi, delta, eps};
        const auto a = dim2::triangular_asperity_roughness(t);
        const Rest rest = rest_numerically(t);
        const std::string where = "Phi " + std::to_string(phi) + " delta " + std::to_string(delta) + " eps " +
                                  std::to_string(eps);
        EXPECT_EQ(rest.on_floor, a.l_ij > a.l_cr + 1e-9) << where;
        if (!rest.on_floor) {
          EXPECT_NEAR(rest.sin_gamma, a.r_ai, 1e-6) << where;
        }
        // The critical length is where the resting disc reaches the floor.
        const auto just_below = rest_numerically({phi, delta, a.l_cr * (1.0 - 1e-6) - 1.0});
        const auto just_above = rest_numerically({phi, delta, a.l_cr * (1.0 + 1e-6) - 1.0});
        EXPECT_FALSE(just_below.on_floor) << where;
        EXPECT_TRUE(just_above.on_floor) << where;
      }
}

TEST(Drum2D, MostStableAndCriticalArcsAreTheirTangencies) {
  const double d = 1.0;
  for (double drum : {5.0, 10.0, 40.0})
    for (double phi : {1.0, 1.5, 2.0}) {
      const double rho = drum - d / 2.0;
      // l_m: the flow centre on the centres' circle, half the arc from a bead.
      const double tm = dim2::drum_most_stable_arc(phi, d, drum) / rho;
      EXPECT_NEAR(2.0 * rho * std::sin(tm / 4.0), (1.0 + phi) * d / 2.0, 1e-12);
      // l_cr: the flow disc touching the wall, its centre at drum - d_p/2.
      const double tc = dim2::drum_critical_arc(phi, d, drum) / rho;
      const double rp = drum - phi * d / 2.0;
      const double dx = rp * std::cos(tc / 2.0) - rho, dy = rp * std::sin(tc / 2.0);
      EXPECT_NEAR(std::hypot(dx, dy), (1.0 + phi) * d / 2.0, 1e-12);
    }
  EXPECT_DOUBLE_EQ(dim2::drum_critical_arc(0.5, d, 10.0), dim2::drum_most_stable_arc(0.5, d, 10.0));
}

TEST(Drum2D, AnInfiniteDrumIsTheFlatLineOfDiscs) {
  const double d = 0.002;
  for (double phi : {0.5, 1.0, 2.0})
    for (double eps : {0.0, 0.4, 1.0}) {
      const auto beads = dim2::drum_ring(d, 2e4 * d, eps);
      const auto r = dim2::drum_roughness(beads, phi);
      EXPECT_NEAR(r.l_m / d, 1.0 + phi, 1e-6);
      EXPECT_NEAR(r.l_cr / d, phi >= 1.0 ? 2.0 * std::sqrt(phi) : 1.0 + phi, 1e-4);
      // Eq. 4, 6, 7 on a line of discs at spacing (1 + eps) d.
      const double l = 1.0 + eps, lcr = r.l_cr / d;
      const double flat = std::min(1.0, lcr / l) * std::min(l, lcr) / (1.0 + phi);
      EXPECT_NEAR(r.ra, flat, 1e-4) << phi << ' ' << eps;
      EXPECT_NEAR(r.eps_reached, eps, 1e-3);
    }
}

TEST(Drum2D, HandComputedDrumAndRefusals) {
  // Phi = 2, a drum of radius 10 d, touching beads (eps = 0): rho = 9.5 d,
  // cos(theta_cr/2) = (9.5^2 + 9^2 - 1.5^2) / (2 9.5 9) = 169/171.
  const double d = 1.0;
  const double lcr = 9.5 * 2.0 * std::acos(169.0 / 171.0);
  EXPECT_NEAR(dim2::drum_critical_arc(2.0, d, 10.0), lcr, 1e-12);
  const double lm = 9.5 * 4.0 * std::asin(3.0 / 38.0);
  EXPECT_NEAR(dim2::drum_most_stable_arc(2.0, d, 10.0), lm, 1e-12);
  const auto beads = dim2::drum_ring(d, 10.0, 0.0);
  const double n = static_cast<double>(beads.angles.size());
  EXPECT_EQ(beads.angles.size(), 59u);  // floor(2 pi / (2 asin(1/19))) = 59
  const auto r = dim2::drum_roughness(beads, 2.0);
  EXPECT_NEAR(r.ra, 9.5 * 2.0 * std::numbers::pi / n / lm, 1e-12);  // arcs below l_cr: w = 1
  EXPECT_THROW(dim2::drum_ring(d, 0.9, 0.0), InputError);           // smaller than a bead
  EXPECT_THROW(dim2::drum_ring(d, 1.05, 0.0), InputError);          // fewer than three beads
  dim2::DrumBeads overlapping = beads;
  overlapping.angles[1] = overlapping.angles[0] + 0.01;
  EXPECT_THROW(dim2::drum_roughness(overlapping, 2.0), InputError);
  EXPECT_THROW(dim2::drum_most_stable_arc(30.0, d, 10.0), InputError);  // the flow disc does not fit
}

}  // namespace
}  // namespace dem
