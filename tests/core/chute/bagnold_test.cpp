/** @file
 * @brief Bagnold's profile: the fit recovers a synthetic profile exactly, and
 *  a steady non-slip 2D chute flow (a line of discs at eps = 0.4, Phi = 1,
 *  25 deg, 20 d_p of flow: the quick start's case) follows it. The flow run
 *  takes about ten seconds: the one long test of the suite.
 */
#include <gtest/gtest.h>

#include <cmath>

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
  EXPECT_GT(res.measures.bagnold.r2, 0.95);
  EXPECT_GT(res.measures.bagnold.a, 0.0);
}

}  // namespace
}  // namespace dem
