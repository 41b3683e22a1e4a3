// The phase steps of a chute experiment on made-up samples: each decides
// its phase's end as its documentation says, without a simulation.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/chute/chute_experiment.hpp"
#include "core/chute/chute_phases.hpp"

namespace dem {
namespace {

ChuteConfig config() {
  ChuteConfig c;
  c.settle_tolerance = 1e-4;
  c.settle_max_time = 1.0;
  c.max_time = 5.0;
  c.steady_tolerance = 0.02;
  c.steady_window = 0.5 / c.time_unit();   // 0.5 s
  c.measure_window = 0.4 / c.time_unit();  // 0.4 s
  return c;
}

TimeseriesRow row(double t, double energy, double flow_rate) {
  TimeseriesRow r;
  r.time = t;
  r.energy_ratio = energy;
  r.flow_rate = flow_rate;
  return r;
}

TEST(ChutePhases, SettlingTiltsAtRestOrAtItsTimeWithAWarning) {
  const ChuteConfig c = config();
  ChuteResult r;
  EXPECT_EQ(settling_step(c, {0.5, row(0.5, 1e-3, 0.0)}, r).next, ChutePhase::settle);
  EXPECT_EQ(settling_step(c, {0.6, row(0.6, 1e-5, 0.0)}, r).next, ChutePhase::flow);
  EXPECT_TRUE(r.settled);
  EXPECT_EQ(r.tilt_time, 0.6);
  EXPECT_TRUE(r.warnings.empty());
  ChuteResult late;
  EXPECT_EQ(settling_step(c, {1.0, row(1.0, 1e-3, 0.0)}, late).next, ChutePhase::flow);
  EXPECT_FALSE(late.settled);
  ASSERT_EQ(late.warnings.size(), 1u);
  EXPECT_NE(late.warnings[0].find("did not come to rest"), std::string::npos);
}

/// Samples every 0.01 s after `t0` (kinetic energy `energy(t)`, a constant
/// flow rate) through `step` until it leaves `phase`: its last step and time.
template <class Energy, class Step>
std::pair<PhaseStep, double> until_it_leaves(ChutePhase phase, double t0, Energy energy, double window_t0, Step step) {
  for (int k = 1;; ++k) {
    const double t = t0 + 0.01 * k;
    const TimeseriesRow sample = row(t, energy(t), 1.0);
    const PhaseStep s = step(PhaseSample{t, sample, window_t0});
    if (s.next != phase) return {s, t};
  }
}

/// The search after a tilt at 0.
template <class Energy>
std::pair<PhaseStep, double> search_until_it_ends(const ChuteConfig& c, SteadyStateSearch& search, ChuteResult& r,
                                                  Energy energy, double window_t0 = -1.0) {
  return until_it_leaves(ChutePhase::flow, 0.0, energy, window_t0,
                         [&](const PhaseSample& s) { return steady_search_step(c, s, search, r); });
}

TEST(ChutePhases, TheSearchEndsSteadyOnceItsWindowIsFlatArrestedOrAtItsTime) {
  const ChuteConfig c = config();
  {
    SteadyStateSearch search;
    ChuteResult r;
    const auto [step, t] = search_until_it_ends(c, search, r, [](double) { return 0.3; });
    EXPECT_EQ(step.next, ChutePhase::measure);
    EXPECT_NEAR(t, 0.5, 1e-9);  // as soon as the window is filled
    EXPECT_EQ(r.state, FlowState::steady);
    EXPECT_EQ(r.measure_start, t);
    EXPECT_EQ(r.steady_time, t);
  }
  {
    SteadyStateSearch search;
    ChuteResult r;
    const auto [step, t] = search_until_it_ends(c, search, r, [](double) { return 1e-8; });
    EXPECT_EQ(step.next, ChutePhase::done);
    EXPECT_EQ(r.state, FlowState::arrested);
  }
  {
    SteadyStateSearch search;
    ChuteResult r;
    const auto [step, t] = search_until_it_ends(c, search, r, [](double t) { return std::exp(t); });
    EXPECT_EQ(step.next, ChutePhase::done);
    EXPECT_NEAR(t, c.max_time, 1e-9);
    EXPECT_EQ(r.state, FlowState::accelerating);
  }
  {  // a replay's given window starts the measurement at its start, steady or not
    SteadyStateSearch search;
    ChuteResult r;
    const auto [step, t] = search_until_it_ends(c, search, r, [](double t) { return std::exp(t); }, 1.25);
    EXPECT_EQ(step.next, ChutePhase::measure);
    EXPECT_NEAR(t, 1.25, 1e-9);
  }
}

/// A window opened at `t0` on `search`'s samples.
template <class Energy>
std::pair<PhaseStep, double> measure_until_it_ends(const ChuteConfig& c, SteadyStateSearch& search, ChuteResult& r,
                                                   double t0, Energy energy, double window_t0 = -1.0) {
  r.measure_start = t0;
  return until_it_leaves(ChutePhase::measure, t0, energy, window_t0,
                         [&](const PhaseSample& s) { return measuring_step(c, s, search, r); });
}

TEST(ChutePhases, AWindowIsAveragedIfSteadyElseDiscardedAndTheSearchGoesOn) {
  const ChuteConfig c = config();
  {
    SteadyStateSearch search;
    ChuteResult r;
    const auto [step, t] = measure_until_it_ends(c, search, r, 1.0, [](double) { return 0.3; });
    EXPECT_EQ(step.next, ChutePhase::done);
    EXPECT_FALSE(step.discard_window);
    EXPECT_NEAR(t - 1.0, 0.4, 1e-9);
    EXPECT_EQ(r.measure_end, t);
    EXPECT_EQ(search.t.size(), 40u);  // the window's samples joined the search's
  }
  {
    SteadyStateSearch search;
    ChuteResult r;
    const auto [step, t] = measure_until_it_ends(c, search, r, 1.0, [](double t) { return std::exp(t); });
    EXPECT_EQ(step.next, ChutePhase::flow);
    EXPECT_TRUE(step.discard_window);
    EXPECT_EQ(r.state, FlowState::running);
    ASSERT_EQ(r.warnings.size(), 1u);
    EXPECT_NE(r.warnings[0].find("discarded; the search for a steady state goes on"), std::string::npos);
  }
  {  // at the maximum time the discarded window ends the run
    SteadyStateSearch search;
    ChuteResult r;
    const auto [step, t] = measure_until_it_ends(c, search, r, c.max_time - 0.4, [](double t) { return std::exp(t); });
    EXPECT_EQ(step.next, ChutePhase::done);
    EXPECT_TRUE(step.discard_window);
    EXPECT_EQ(r.state, FlowState::accelerating);
  }
  {  // a replay's given window is averaged as asked, reported as not steady
    SteadyStateSearch search;
    ChuteResult r;
    const auto [step, t] = measure_until_it_ends(c, search, r, 1.0, [](double t) { return std::exp(t); }, 1.0);
    EXPECT_EQ(step.next, ChutePhase::done);
    EXPECT_FALSE(step.discard_window);
    EXPECT_EQ(r.state, FlowState::forced_unsteady);
  }
}

}  // namespace
}  // namespace dem
