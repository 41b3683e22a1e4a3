#pragma once
/** @file
 * @brief The results of a sweep: one row per case from its summary.json,
 *  the table `results.csv`, and the paper's figures (gnuplot).
 */
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "core/chute/sweep_plan.hpp"
#include "core/roughness/slip_class.hpp"

namespace dem {

/** @brief One case's outcome. Numbers are NaN where the summary has null
 *  (a flow that was not steady is not averaged). */
struct SweepRow {
  std::string name;
  std::vector<std::pair<std::string, std::string>> parameters;
  bool finished = false;   ///< summary.json was read
  std::string error;       ///< why not, when not
  std::string flow_state;  ///< steady, accelerating, ...
  static constexpr double none = std::numeric_limits<double>::quiet_NaN();
  double phi = none, theta = none, mu_base = none, e_base = none;
  double ra = none, rp = none;
  std::string predicted_class;
  double v_xb = none, v_xs = none, ratio = none, flow_height_dp = none, flow_rate = none, order = none;
  double steady_time = none, run_time = none;
  /// v_xb/v_xs of the last instantaneous profile (summary `last_state`),
  /// for flows that are not steady (accelerating, unsteady).
  double last_state_ratio = none;
  /// Bulk rheology of the summary (`rheology`): mu and I over the middle
  /// half of the flow, the basal traction's ratio.
  double mu_bulk = none, inertial_number_bulk = none, basal_ratio = none;
};

/** @brief Reads `case_dir/summary.json` into a row (finished = false with
 *  the reason when it is missing or unreadable). */
SweepRow read_sweep_row(const std::string& case_dir, const SweepCase& c);

/** @brief Writes `results.csv` atomically: `case`, the varied parameters,
 *  then `Phi, theta_deg, mu_base, e_base, Ra, Rp, predicted_class, flow_state,
 *  v_xb, v_xs, ratio, flow_height_dp, flow_rate, order, steady_time,
 *  run_time, last_state_ratio, mu_bulk, inertial_number_bulk, basal_ratio,
 *  error` (empty fields for NaN). @throws IoError. */
void write_sweep_results(const std::string& path, const std::vector<SweepRow>& rows);

/** @brief Figures into `dir` with gnuplot, from the finished steady rows:
 *  `ratio_vs_Ra.svg` (Fig. 11/12, one series per theta or per Phi, the
 *  class thresholds marked; flows that are not steady as a series of their
 *  own, at their last state's ratio), `ratio_vs_<p>.svg` for each of hb, eta, eps
 *  that varies (Fig. 4a, 4b; series per Phi or base type),
 *  `phase_diagram.svg` (Fig. 13: theta against R_a, measured non-slip
 *  filled, slip open) and, when mu-base or e-base vary,
 *  `sensitivity_mu_e.svg` (Fig. 15). @return "" or a warning. */
std::string write_sweep_figures(const std::string& dir, const std::vector<SweepRow>& rows,
                                const SlipThresholds& thresholds, int dim);

}  // namespace dem
