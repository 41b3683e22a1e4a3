#include "core/chute/chute_phases.hpp"

#include <sstream>

#include "core/chute/chute_experiment.hpp"

namespace dem {

std::string to_string(ChutePhase p) {
  switch (p) {
    case ChutePhase::settle: return "settling";
    case ChutePhase::flow: return "flowing";
    case ChutePhase::measure: return "measuring";
    case ChutePhase::done: return "done";
  }
  return "unknown";
}

PhaseStep settling_step(const ChuteConfig& c, const PhaseSample& s, ChuteResult& r) {
  const double ratio = s.row.energy_ratio;
  const bool rest = ratio < c.settle_tolerance;
  if (!rest && s.t < c.settle_max_time) return {ChutePhase::settle};
  r.settled = rest;
  r.settle_time = s.t;
  if (!rest) {
    std::ostringstream msg;
    msg << "the sample did not come to rest in " << c.settle_max_time << " s (kinetic energy per particle " << ratio
        << " m g d_p, tolerance " << c.settle_tolerance << "); tilted anyway";
    r.warnings.push_back(msg.str());
  }
  r.tilt_time = s.t;
  return {ChutePhase::flow};
}

PhaseStep steady_search_step(const ChuteConfig& c, const PhaseSample& s, SteadyStateSearch& search, ChuteResult& r) {
  search.push(s.row);
  const bool last = s.t - r.tilt_time >= c.max_time;
  SteadyVerdict& verdict = search.verdict;
  search.judge(r.tilt_time, c.steady_window * c.time_unit(), c.steady_tolerance, arrest_level, last);
  if (s.window_t0 >= 0.0) verdict.state = s.t >= s.window_t0 ? FlowState::steady : FlowState::running;
  if (verdict.state == FlowState::steady) {
    r.state = FlowState::steady;
    r.steady_time = s.t - r.tilt_time;
    r.measure_start = s.t;
    return {ChutePhase::measure};
  }
  if (verdict.state == FlowState::running) return {ChutePhase::flow};
  r.state = verdict.state;
  return {ChutePhase::done};
}

PhaseStep measuring_step(const ChuteConfig& c, const PhaseSample& s, SteadyStateSearch& search,
                         ChuteResult& r) {
  search.push(s.row);
  const double window = c.measure_window * c.time_unit();
  if (s.t - r.measure_start < window * (1.0 - 1e-9)) return {ChutePhase::measure};
  // The averaged window must itself pass the steady-state test: a flow
  // that still drifts is not averaged, the search goes on.
  const SteadyVerdict check =
      steady_state(search.t, search.e, search.q, r.measure_start, window, c.steady_tolerance, arrest_level, false);
  const bool given = s.window_t0 >= 0.0;
  if (given && check.state != FlowState::steady) {
    std::ostringstream msg;
    msg << "the given window is not steady by the criterion (kinetic energy changed by "
        << 100.0 * check.energy_change << " %, flow rate by " << 100.0 * check.flow_change
        << " % between its halves): averaged as asked, reported as not steady";
    r.warnings.push_back(msg.str());
    r.state = FlowState::forced_unsteady;
  }
  if (check.state == FlowState::steady || given) {
    r.measure_end = s.t;
    return {ChutePhase::done};
  }
  std::ostringstream msg;
  msg << "the measurement window from " << r.measure_start - r.tilt_time << " s to " << s.t - r.tilt_time
      << " s after the tilt was not steady (kinetic energy changed by " << 100.0 * check.energy_change
      << " %, flow rate by " << 100.0 * check.flow_change << " % between its halves): discarded";
  if (s.t - r.tilt_time >= c.max_time) {
    r.state = check.energy_change > c.steady_tolerance ? FlowState::accelerating : FlowState::unsteady;
    r.warnings.push_back(msg.str() + "; the maximum time is reached");
    return {ChutePhase::done, true};
  }
  r.warnings.push_back(msg.str() + "; the search for a steady state goes on");
  r.state = FlowState::running;
  return {ChutePhase::flow, true};
}

}  // namespace dem
