#pragma once
/** @file
 * @brief The phases of a chute experiment and the decision each takes after
 *  a sample: settling (to rest, then the tilt), the search for a steady
 *  state (the flow phase: to a steady state, an arrest, or the maximum
 *  time) and the measurement window (averaged if the window is steady,
 *  else discarded and the search resumed). Each step reads the sample and
 *  its phase's state (SteadyStateSearch, core/chute/chute_measurements.hpp)
 *  and writes its verdict into the run's ChuteResult; ChuteExperiment does
 *  what the phase that follows needs (the tilt, opening or discarding the
 *  window, the final profile). A phase is tested here without a simulation.
 */
#include <string>

#include "core/chute/chute_config.hpp"
#include "core/chute/chute_measurements.hpp"

namespace dem {

enum class ChutePhase : int { settle = 0, flow = 1, measure = 2, done = 3 };
std::string to_string(ChutePhase p);

struct ChuteResult;

/// Kinetic energy per particle / (m g d_p) below which a flow is arrested.
inline constexpr double arrest_level = 1e-6;

/** @brief What a phase step sees of a sample: its time, its row of the
 *  time series, and a replay's given window start (negative: none, the
 *  window is searched for). */
struct PhaseSample {
  double t;
  const TimeseriesRow& row;
  double window_t0 = -1.0;
};

/** @brief What a phase step decides: the phase that follows (its own:
 *  it goes on), and whether the measurement window's samples are dropped. */
struct PhaseStep {
  ChutePhase next;
  bool discard_window = false;
};

/** @brief Settling: at rest (the row's energy_ratio below
 *  --settle-tolerance) or out of --settle-time, the chute is tilted (the
 *  flow phase follows); `r` gets the settling's verdict and the tilt's time
 *  (a warning when it was not at rest). */
PhaseStep settling_step(const ChuteConfig& c, const PhaseSample& s, ChuteResult& r);

/** @brief The search for a steady state: the sample joins `search`, which
 *  judges the last --steady-window; steady (or at a replay's given window):
 *  the measurement follows; arrested, or at --time after the tilt: done. */
PhaseStep steady_search_step(const ChuteConfig& c, const PhaseSample& s, SteadyStateSearch& search, ChuteResult& r);

/** @brief The measurement window: the sample joins `search`; once the
 *  window is --measure-window long it must itself pass the steady-state
 *  test to be averaged (done); else it is discarded and the search goes on,
 *  or at --time after the tilt the run ends unsteady or accelerating. A
 *  replay's given window is averaged as asked (reported as not steady when
 *  it fails the test). */
PhaseStep measuring_step(const ChuteConfig& c, const PhaseSample& s, SteadyStateSearch& search,
                         ChuteResult& r);

}  // namespace dem
