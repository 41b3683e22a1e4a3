#include "core/chute/steady_state.hpp"

#include <cmath>

namespace dem {

std::string to_string(FlowState s) {
  switch (s) {
    case FlowState::running: return "running";
    case FlowState::steady: return "steady";
    case FlowState::accelerating: return "accelerating";
    case FlowState::unsteady: return "unsteady";
    case FlowState::arrested: return "arrested";
  }
  return "unknown";
}

SteadyVerdict steady_state(const std::vector<double>& t, const std::vector<double>& e,
                           const std::vector<double>& q, double t0, double window,
                           double tolerance, double arrest_level, bool final) {
  SteadyVerdict v;
  if (t.empty() || t.back() - t0 < window * (1.0 - 1e-9)) {
    if (final) v.state = FlowState::unsteady;
    return v;
  }
  const double t_start = t.back() - window, t_mid = t.back() - window / 2.0;
  double e1 = 0, e2 = 0, q1 = 0, q2 = 0;
  int n1 = 0, n2 = 0;
  for (std::size_t k = t.size(); k-- > 0 && t[k] > t_start;) {
    if (t[k] > t_mid) e2 += e[k], q2 += q[k], ++n2;
    else e1 += e[k], q1 += q[k], ++n1;
  }
  if (n1 == 0 || n2 == 0) return v;
  e1 /= n1, e2 /= n2, q1 /= n1, q2 /= n2;
  const double e_mean = (n1 * e1 + n2 * e2) / (n1 + n2);
  const double q_mean = (n1 * q1 + n2 * q2) / (n1 + n2);
  v.energy_change = e_mean > 0.0 ? (e2 - e1) / e_mean : 0.0;
  v.flow_change = q_mean != 0.0 ? (q2 - q1) / std::abs(q_mean) : 0.0;
  if (e_mean < arrest_level) v.state = FlowState::arrested;
  else if (std::abs(v.energy_change) <= tolerance && std::abs(v.flow_change) <= tolerance)
    v.state = FlowState::steady;
  else if (final)
    v.state = v.energy_change > tolerance ? FlowState::accelerating : FlowState::unsteady;
  return v;
}

}  // namespace dem
