/** @file
 * @brief Bagnold's profile: the fit recovers a synthetic profile exactly, and
 *  a steady non-slip 2D chute flow (a line of discs at eps = 0.4, Phi = 1,
 *  25 deg, 20 d_p of flow: the quick start's case) follows it and balances
 *  its weight (the rheology of core/chute/profiles.hpp: syy against the
 *  weight above within 2 %, -sxy against its stream-wise part within 3 %,
 *  over the middle half of the flow; the basal shear the weight's
 *  stream-wise part less the measured acceleration's, within 2 %). The
 *  flow run takes about ten seconds: the one long test of the suite.
 */
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/bases/generate.hpp"
#include "core/chute/chute_experiment.hpp"
#include "core/chute/measures.hpp"

namespace dem {
namespace {

TEST(Bagnold, FitRecoversASyntheticProfile) {
  const double dp = 0.005, h = 20 * dp, a = 40.0, u_b = 0.05;
  Profile p;
  for (int k = 0; k <= 200; ++k) {
    const double y = k * h / 200.0;
    p.y.push_back(y);
    p.vx.push_back(u_b + a * (std::pow(h, 1.5) - std::pow(h - y, 1.5)));
  }
  const BagnoldFit fit = fit_bagnold(p, h, dp);
  EXPECT_NEAR(fit.a, a, 1e-9 * a);
  EXPECT_NEAR(fit.u_b, u_b, 1e-9);
  EXPECT_NEAR(fit.r2, 1.0, 1e-12);
  // A linear (Couette) profile is not Bagnold's: the fit says so.
  for (std::size_t k = 0; k < p.y.size(); ++k) p.vx[k] = 10.0 * p.y[k];
  EXPECT_LT(fit_bagnold(p, h, dp).r2, fit.r2);
}

TEST(Bagnold, SteadyNonSlipFlowFollowsBagnold) {
  BaseRequest r;
  r.type = BaseType::line;
  r.eps = 0.4;  // R_a = 0.7 at Phi = 1: predicted non-slip
  const Base<2> base = generate_base<2>(r).base;
  ChuteConfig c;
  c.height_dp = 20.0;
  c.max_time = 10.0;
  c.snapshot_interval = 0.0;
  c.checkpoint_interval = 0.0;
  ChuteExperiment<2> e(c, base);
  while (!e.done()) e.advance();
  const ChuteResult res = e.result();
  ASSERT_EQ(res.state, FlowState::steady) << to_string(res.state);
  EXPECT_LT(res.measures.ratio, 0.15) << "v_xb/v_xs of a non-slip base";
  EXPECT_GT(res.measures.v_xs, 0.5) << "m/s: the flow moves";
  // The standard errors of both base velocities (batch means of the
  // window's instantaneous profiles): finite, and small against the value.
  for (const double err : {res.v_xb_error, res.v_xb_layer_error, res.v_xs_error}) {
    EXPECT_TRUE(std::isfinite(err));
    EXPECT_GT(err, 0.0);
  }
  EXPECT_LT(res.v_xb_layer_error, 0.3 * res.measures.v_xb_layer);
  EXPECT_LT(res.ratio_layer_error, 0.3 * res.measures.ratio_layer);
  EXPECT_GT(res.measures.bagnold.r2, 0.95);
  EXPECT_GT(res.measures.bagnold.a, 0.0);

  // Momentum balance of the steady flow.
  const Profile& p = res.profile;
  ASSERT_TRUE(p.has_contact_stress);
  const double theta = c.theta_for(2) * std::numbers::pi / 180.0, g = c.g, h = res.measures.height;
  std::vector<double> above(p.size(), 0.0);  // mass per length above y
  for (std::size_t k = p.size() - 1; k-- > 0;)
    above[k] = above[k + 1] + 0.5 * (p.density[k] * p.phi[k] + p.density[k + 1] * p.phi[k + 1]) * (p.y[k + 1] - p.y[k]);
  std::size_t checked = 0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    if (p.y[k] < 0.25 * h || p.y[k] > 0.75 * h) continue;
    const double normal = above[k] * g * std::cos(theta), shear = above[k] * g * std::sin(theta);
    EXPECT_NEAR(p.stress(1, k), normal, 0.02 * normal) << "syy at y/d_p = " << p.y[k] / c.dp;
    EXPECT_NEAR(-p.stress(3, k), shear, 0.03 * shear) << "-sxy at y/d_p = " << p.y[k] / c.dp;
    ++checked;
  }
  EXPECT_GT(checked, 50u);
  ASSERT_TRUE(res.basal.measured);
  // The basal shear carries the weight's stream-wise part less the mass
  // times the flow's measured acceleration (the momentum balance over the
  // window: a window the test calls steady still drifts by a per cent of
  // g sin theta, which moves the ratio from tan theta by up to 2.5 %).
  ASSERT_TRUE(std::isfinite(res.acceleration));
  const double shear = res.weight_tangential - res.mass_per_area * res.acceleration;
  EXPECT_NEAR(res.basal.tangential, shear, 0.02 * shear);
  EXPECT_NEAR(res.basal.normal, res.weight_normal, 0.02 * res.weight_normal);
  EXPECT_NEAR(res.measures.mu_bulk, std::tan(theta), 0.05 * std::tan(theta)) << "steady: mu = tan theta";
}

}  // namespace
}  // namespace dem
