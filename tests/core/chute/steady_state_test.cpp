/** @file
 * @brief The steady-state criterion on synthetic series: constant, noisy
 *  without a trend, drifting, and stopped.
 */
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/chute/steady_state.hpp"

namespace dem {
namespace {

struct Series {
  std::vector<double> t, e, q;
};

/** 200 samples over 2 s: value(t) plus Gaussian noise of relative size `noise`. */
template <class F>
Series series(F value, double noise, unsigned seed = 3) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0.0, 1.0);
  Series s;
  for (int k = 1; k <= 200; ++k) {
    const double t = 0.01 * k;
    s.t.push_back(t);
    s.e.push_back(value(t) * (1.0 + noise * n(rng)));
    s.q.push_back(2.0 * value(t) * (1.0 + noise * n(rng)));
  }
  return s;
}

constexpr double window = 1.0, tolerance = 0.02, arrest = 1e-6;

TEST(SteadyState, ConstantFlowIsSteady) {
  const Series s = series([](double) { return 5.0; }, 0.001);
  const SteadyVerdict v = steady_state(s.t, s.e, s.q, 0.0, window, tolerance, arrest, false);
  EXPECT_EQ(v.state, FlowState::steady);
  EXPECT_LT(std::abs(v.energy_change), tolerance);
}

TEST(SteadyState, FluctuationsWithoutTrendAreSteady) {
  // 10 % noise per sample: half-means differ by more than 2 % by chance,
  // but within the fluctuations' standard error.
  int steady = 0;
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const Series s = series([](double) { return 5.0; }, 0.10, seed);
    steady += steady_state(s.t, s.e, s.q, 0.0, window, tolerance, arrest, false).state == FlowState::steady;
  }
  EXPECT_GE(steady, 17) << "of 20 noisy steady series";
}

TEST(SteadyState, DriftIsNotSteadyAndAtTheEndIsAccelerating) {
  // 20 % growth over the window, little noise.
  const Series s = series([](double t) { return 5.0 * (1.0 + 0.2 * t); }, 0.005);
  EXPECT_EQ(steady_state(s.t, s.e, s.q, 0.0, window, tolerance, arrest, false).state, FlowState::running);
  const SteadyVerdict v = steady_state(s.t, s.e, s.q, 0.0, window, tolerance, arrest, true);
  EXPECT_EQ(v.state, FlowState::accelerating);
  EXPECT_GT(v.energy_change, 0.05);
  // Also with noise as large as the drift per half-window: the block fit
  // removes the trend from the noise estimate, so the drift is still seen.
  const Series noisy = series([](double t) { return 5.0 * (1.0 + 0.2 * t); }, 0.03);
  EXPECT_NE(steady_state(noisy.t, noisy.e, noisy.q, 0.0, window, tolerance, arrest, false).state,
            FlowState::steady);
}

TEST(SteadyState, StoppedFlowIsArrestedAndShortSeriesUndecided) {
  const Series s = series([](double) { return 1e-8; }, 0.0);
  EXPECT_EQ(steady_state(s.t, s.e, s.q, 0.0, window, tolerance, arrest, false).state, FlowState::arrested);
  // The window is not filled yet: running, or unsteady at the end.
  EXPECT_EQ(steady_state(s.t, s.e, s.q, 1.5, window, tolerance, arrest, false).state, FlowState::running);
  EXPECT_EQ(steady_state(s.t, s.e, s.q, 1.5, window, tolerance, arrest, true).state, FlowState::unsteady);
}

}  // namespace
}  // namespace dem
