/** @file
 * @brief Closed forms of the triangular-asperity base (docs/definitions.md).
 */
#include "dim2/triangular_asperities.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/common/errors.hpp"
#include "core/common/number_text.hpp"

namespace dem::dim2 {

AsperityRoughness triangular_asperity_roughness(const TriangularAsperities& t) {
  if (!(t.phi > 0.0) || !std::isfinite(t.phi)) throw InputError("--phi must be positive, got " + number_text(t.phi));
  if (!(t.delta > 0.0) || !std::isfinite(t.delta))
    throw InputError("--delta (tooth height over width) must be positive, got " + number_text(t.delta));
  if (!(t.eps >= 0.0) || !std::isfinite(t.eps))
    throw InputError("--eps must be >= 0 (apex spacing (1 + eps) b), got " + number_text(t.eps));
  AsperityRoughness a;
  const double root = std::sqrt(1.0 + 4.0 * t.delta * t.delta);
  const double sin_alpha = 2.0 * t.delta / root;   // tan(alpha) = h / (b/2) = 2 delta
  const double tan_half = (root - 1.0) / (2.0 * t.delta);  // tan(alpha/2) = (1 - cos) / sin
  a.flank_angle_deg = std::atan(2.0 * t.delta) * 180.0 / std::numbers::pi;
  a.l_m = t.phi;
  a.l_flank = t.phi * sin_alpha;
  a.l_ij = 1.0 + t.eps;
  // On the apexes the disc's bottom lies r - sqrt(r^2 - L^2/4) below them and
  // reaches the floor (delta below) at L = 2 sqrt(delta (Phi - delta)), if
  // its radius exceeds the height and it still rests on the apexes there;
  // else on the flanks, at L = b + d_p tan(alpha/2).
  const double on_apexes = t.delta < t.phi / 2.0 ? 2.0 * std::sqrt(t.delta * (t.phi - t.delta))
                                                 : std::numeric_limits<double>::infinity();
  a.critical_on_apexes = on_apexes <= a.l_flank;
  a.l_cr = a.critical_on_apexes ? on_apexes : 1.0 + t.phi * tan_half;
  const auto local = [&](double l) { return std::min(l, a.l_flank) / a.l_m; };
  a.apex_contact = a.l_ij <= a.l_flank;
  a.r_ai = local(a.l_ij);
  a.cap = local(a.l_cr);
  a.w = std::min(a.l_cr / a.l_ij, 1.0);
  a.ra = a.w * std::min(a.r_ai, a.cap);
  return a;
}

}  // namespace dem::dim2
