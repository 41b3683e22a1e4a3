/** @file
 * @brief The two base velocities of measure_profile on profiles whose
 *  integrals are known in closed form.
 */
#include <gtest/gtest.h>

#include <algorithm>

#include "core/chute/measures.hpp"

namespace dem {
namespace {

/// A profile on a grid of d_p/200 through y = 0 and y = d_p: phi(y) and
/// u_x(y) given above the base top, nothing below.
template <class Phi, class U>
Profile make_profile(double dp, Phi phi, U u) {
  Profile p;
  for (int k = 0; k <= 26 * 200; ++k) {
    const double y = (k - 400) * (dp / 200.0);
    p.y.push_back(y);
    p.phi.push_back(y < 0.0 ? 0.0 : phi(y));
    p.vx.push_back(y < 0.0 ? 0.0 : u(y));
  }
  return p;
}

TEST(FlowMeasures, BaseVelocityAtHalfADiameterAndOverTheFirstLayer) {
  const double dp = 0.005, a = 40.0;  // u_x = a y: a shear flow from the base top
  // Uniform density: the layer mean of a y over (0, d_p] is a d_p / 2 = u(d_p/2).
  auto uniform = make_profile(dp, [](double) { return 0.6; }, [&](double y) { return a * y; });
  FlowMeasures m = measure_profile(uniform, dp);
  EXPECT_NEAR(m.v_xb, a * dp / 2.0, 1e-9);
  EXPECT_NEAR(m.v_xb_layer, a * dp / 2.0, 1e-5 * a * dp);
  // Density rising linearly from the base top over d_p (then flat): the
  // layer mean weights the faster top, int y * a y / int y = 2 a d_p / 3.
  auto ramp = make_profile(dp, [&](double y) { return 0.6 * std::min(1.0, y / dp); }, [&](double y) { return a * y; });
  m = measure_profile(ramp, dp);
  EXPECT_NEAR(m.v_xb, a * dp / 2.0, 1e-9);
  EXPECT_NEAR(m.v_xb_layer, 2.0 * a * dp / 3.0, 1e-5 * a * dp);
  // Density highest at the base top and falling (a layered first row):
  // phi = 1 - y/d_p over (0, d_p): int (1 - y) y / int (1 - y) = (1/6)/(1/2) = d_p/3.
  // (continuous at d_p, rising again above it to the bulk).
  auto falling = make_profile(
      dp, [&](double y) { return y < dp ? 0.6 * (1.0 - y / dp) : 0.6 * std::min(1.0, y / dp - 1.0); },
      [&](double y) { return a * y; });
  m = measure_profile(falling, dp);
  EXPECT_NEAR(m.v_xb_layer, a * dp / 3.0, 1e-5 * a * dp);
  EXPECT_NEAR(m.ratio_layer, m.v_xb_layer / m.v_xs, 1e-15);
}

}  // namespace
}  // namespace dem
