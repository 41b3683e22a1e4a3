/** @file
 * @brief Beads on a drum wall: arcs and their roughness (docs/definitions.md).
 */
#include "dim2/drum.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "core/common/errors.hpp"
#include "core/common/number_text.hpp"

namespace dem::dim2 {

namespace {

void check_drum(double d, double drum_radius) {
  if (!(d > 0.0) || !std::isfinite(d)) throw InputError("bead diameter must be positive, got " + number_text(d));
  if (!(drum_radius > d) || !std::isfinite(drum_radius))
    throw InputError("--drum-radius " + number_text(drum_radius) + " m must exceed the bead diameter (" + number_text(d) +
                     " m)");
}

}  // namespace

DrumBeads drum_ring(double d, double drum_radius, double eps) {
  check_drum(d, drum_radius);
  if (!(eps >= 0.0) || !std::isfinite(eps)) throw InputError("--eps must be >= 0, got " + number_text(eps));
  const double rho = drum_radius - d / 2.0;
  const double chord = (1.0 + eps) * d;
  if (chord > 2.0 * rho)
    throw InputError("--eps: a chord of " + number_text(chord) + " m does not fit a drum of radius " +
                     number_text(drum_radius) + " m");
  const double theta = 2.0 * std::asin(chord / (2.0 * rho));
  int n = static_cast<int>(std::lround(2.0 * std::numbers::pi / theta));
  // Round down when rounding up would make neighbours overlap.
  while (n > 3 && 2.0 * rho * std::sin(std::numbers::pi / n) < d) --n;
  if (n < 3 || 2.0 * rho * std::sin(std::numbers::pi / n) < d * (1.0 - 1e-12))
    throw InputError("a drum of radius " + number_text(drum_radius) + " m does not hold three beads of " + number_text(d) +
                     " m");
  DrumBeads b;
  b.d = d;
  b.drum_radius = drum_radius;
  for (int i = 0; i < n; ++i) b.angles.push_back(2.0 * std::numbers::pi * i / n);
  return b;
}

double drum_most_stable_arc(double phi, double d, double drum_radius) {
  check_drum(d, drum_radius);
  const double rho = drum_radius - d / 2.0;
  const double s = (1.0 + phi) * d / (4.0 * rho);
  if (!(phi > 0.0) || s > 1.0 || phi * d >= 2.0 * drum_radius)
    throw InputError("a flow disc of Phi = " + number_text(phi) + " does not fit between beads in a drum of radius " +
                     number_text(drum_radius) + " m");
  return rho * 4.0 * std::asin(s);
}

double drum_critical_arc(double phi, double d, double drum_radius) {
  const double l_m = drum_most_stable_arc(phi, d, drum_radius);
  if (phi < 1.0) return l_m;  // as Eq. 6: below Phi = 1 the disc passes the gap at l_m
  const double rho = drum_radius - d / 2.0;
  const double rho_p = drum_radius - phi * d / 2.0;
  const double contact = (1.0 + phi) * d / 2.0;
  const double c = (rho * rho + rho_p * rho_p - contact * contact) / (2.0 * rho * rho_p);
  return rho * 2.0 * std::acos(std::clamp(c, -1.0, 1.0));
}

DrumRoughness drum_roughness(const DrumBeads& beads, double phi) {
  check_drum(beads.d, beads.drum_radius);
  if (beads.angles.size() < 3) throw InputError("a drum base needs at least three beads");
  DrumRoughness r;
  r.l_m = drum_most_stable_arc(phi, beads.d, beads.drum_radius);
  r.l_cr = drum_critical_arc(phi, beads.d, beads.drum_radius);
  const double rho = beads.centre_radius();
  std::vector<double> a = beads.angles;
  for (double& x : a) x = std::fmod(std::fmod(x, 2.0 * std::numbers::pi) + 2.0 * std::numbers::pi,
                                    2.0 * std::numbers::pi);
  std::sort(a.begin(), a.end());
  const double cap = std::min(r.l_cr / r.l_m, 1.0);
  double sum_r = 0.0, sum_r2 = 0.0, sum_w = 0.0, sum_arc = 0.0, sum_chord = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double gap = (i + 1 < a.size() ? a[i + 1] : a[0] + 2.0 * std::numbers::pi) - a[i];
    const double chord = 2.0 * rho * std::sin(gap / 2.0);
    if (chord < beads.d * (1.0 - 1e-9))
      throw InputError("beads " + std::to_string(i) + " and " + std::to_string((i + 1) % a.size()) +
                       " overlap (centres " + number_text(chord) + " m apart, d = " + number_text(beads.d) + " m)");
    const double arc = rho * gap;
    const double local = std::min(arc / r.l_m, cap);
    sum_r += local;
    sum_r2 += local * local;
    sum_w += std::min(r.l_cr / arc, 1.0);
    sum_arc += arc;
    sum_chord += chord;
  }
  const double n = static_cast<double>(a.size());
  r.voids = a.size();
  r.arc_mean = sum_arc / n;
  r.eps_reached = sum_chord / n / beads.d - 1.0;
  r.ra_layer = sum_r / n;
  r.ra_std = std::sqrt(std::max(0.0, sum_r2 / n - r.ra_layer * r.ra_layer));
  r.w = sum_w / n;
  r.ra = r.w * r.ra_layer;
  return r;
}

}  // namespace dem::dim2
