#pragma once
/** @file
 * @brief The steady-state criterion of a chute flow.
 */
#include <string>
#include <vector>

namespace dem {

/** @brief State of a flow after the tilt. */
enum class FlowState {
  running,       ///< not decided yet
  steady,        ///< steady by the criterion below
  accelerating,  ///< max time reached, kinetic energy still growing beyond the tolerance
  unsteady,      ///< max time reached, not steady, not growing (decaying or fluctuating)
  arrested,      ///< the flow stopped (kinetic energy per particle below 1e-6 m g d_p)
  /// `analyze --window`: the window given, averaged as asked, fails the
  /// steady-state test ("forced window, not steady"; not steady).
  forced_unsteady
};

std::string to_string(FlowState s);

/** @brief Verdict of steady_state() on a window of samples. */
struct SteadyVerdict {
  FlowState state = FlowState::running;
  double energy_change = 0.0;  ///< (mean of 2nd half - mean of 1st half) / mean, kinetic energy
  double flow_change = 0.0;    ///< the same for the flow rate
};

/** @brief The criterion. Over the samples of the last `window` seconds
 *  (`t`, increasing; the window must be filled, i.e. `t.back() - t0 >=
 *  window` where `t0` is the tilt), split into two halves by time: the flow
 *  is steady when, for both the kinetic energy `e` and the flow rate `q`,
 *  the means over the two halves differ by at most `tolerance` times their
 *  mean over the window, or by at most two standard errors of that
 *  difference (estimated, with 16 samples or more, from the scatter of
 *  eight block means about their straight-line fit): a change that the
 *  fluctuations of a small system explain is not a trend. Arrested when the window's mean `e` is below
 *  `arrest_level`. Otherwise running; with `final = true` (max time
 *  reached) accelerating when `e` grew by more than the tolerance, else
 *  unsteady. */
SteadyVerdict steady_state(const std::vector<double>& t, const std::vector<double>& e,
                           const std::vector<double>& q, double t0, double window,
                           double tolerance, double arrest_level, bool final);

}  // namespace dem
