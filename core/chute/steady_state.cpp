#include "core/chute/steady_state.hpp"

#include <algorithm>
#include <cmath>

namespace dem {

std::string to_string(FlowState s) {
  switch (s) {
    case FlowState::running: return "running";
    case FlowState::steady: return "steady";
    case FlowState::accelerating: return "accelerating";
    case FlowState::unsteady: return "unsteady";
    case FlowState::arrested: return "arrested";
    case FlowState::forced_unsteady: return "forced window, not steady";
  }
  return "unknown";
}

namespace {

/** Change between the half-window means of `x` over the samples [first,
 *  end) and, when there are enough samples (>= 16), the standard error of
 *  that change under the hypothesis of no trend: from the scatter of eight
 *  block means about their straight-line fit (so a trend does not inflate
 *  it), SE = s / sqrt(2) with four blocks per half. */
struct HalfChange {
  double change = 0.0, mean = 0.0, standard_error = 0.0;
};

HalfChange half_change(const std::vector<double>& t, const std::vector<double>& x, std::size_t first,
                       double t_start, double window) {
  HalfChange h;
  const std::size_t n = t.size() - first;
  const double t_mid = t_start + window / 2.0;
  double s1 = 0, s2 = 0;
  int n1 = 0, n2 = 0;
  constexpr int n_blocks = 8;
  double block_sum[n_blocks] = {}, block_t[n_blocks] = {};
  int block_n[n_blocks] = {};
  for (std::size_t k = first; k < t.size(); ++k) {
    if (t[k] > t_mid) s2 += x[k], ++n2;
    else s1 += x[k], ++n1;
    const int b = std::min(n_blocks - 1, static_cast<int>((t[k] - t_start) / window * n_blocks));
    block_sum[b] += x[k], block_t[b] += t[k], ++block_n[b];
  }
  if (n1 == 0 || n2 == 0) return h;
  h.mean = (s1 + s2) / (n1 + n2);
  h.change = s2 / n2 - s1 / n1;
  if (n < 16) return h;
  // Least-squares line through the block means; residual standard deviation.
  double sb = 0, st = 0, stt = 0, stb = 0;
  int m = 0;
  double bt[n_blocks], bx[n_blocks];
  for (int b = 0; b < n_blocks; ++b) {
    if (block_n[b] == 0) continue;
    bt[m] = block_t[b] / block_n[b], bx[m] = block_sum[b] / block_n[b];
    sb += bx[m], st += bt[m], stt += bt[m] * bt[m], stb += bt[m] * bx[m];
    ++m;
  }
  if (m < 4) return h;
  const double denom = m * stt - st * st;
  const double slope = denom != 0.0 ? (m * stb - st * sb) / denom : 0.0;
  const double icpt = (sb - slope * st) / m;
  double r2 = 0.0;
  for (int b = 0; b < m; ++b) r2 += (bx[b] - icpt - slope * bt[b]) * (bx[b] - icpt - slope * bt[b]);
  h.standard_error = std::sqrt(r2 / (m - 2)) / std::sqrt(2.0);
  return h;
}

/** Steady in `x`: the change is within the tolerance of the mean, or within
 *  two standard errors (a change the fluctuations explain). */
bool steady_in(const HalfChange& h, double tolerance) {
  const double scale = std::abs(h.mean);
  return std::abs(h.change) <= tolerance * scale || std::abs(h.change) <= 2.0 * h.standard_error;
}

}  // namespace

SteadyVerdict steady_state(const std::vector<double>& t, const std::vector<double>& e,
                           const std::vector<double>& q, double t0, double window,
                           double tolerance, double arrest_level, bool final) {
  SteadyVerdict v;
  if (t.empty() || t.back() - t0 < window * (1.0 - 1e-9)) {
    if (final) v.state = FlowState::unsteady;
    return v;
  }
  const double t_start = t.back() - window;
  std::size_t first = t.size();
  while (first > 0 && t[first - 1] > t_start) --first;
  const HalfChange he = half_change(t, e, first, t_start, window);
  const HalfChange hq = half_change(t, q, first, t_start, window);
  if (he.mean == 0.0 && he.change == 0.0 && first == t.size()) return v;
  v.energy_change = he.mean > 0.0 ? he.change / he.mean : 0.0;
  v.flow_change = hq.mean != 0.0 ? hq.change / std::abs(hq.mean) : 0.0;
  if (he.mean < arrest_level) v.state = FlowState::arrested;
  else if (steady_in(he, tolerance) && steady_in(hq, tolerance)) v.state = FlowState::steady;
  else if (final)
    v.state = v.energy_change > tolerance ? FlowState::accelerating : FlowState::unsteady;
  return v;
}

}  // namespace dem
