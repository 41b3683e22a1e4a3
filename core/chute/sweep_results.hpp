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
  /// The second base velocity (FlowMeasures::v_xb_layer) and its ratio.
  double v_xb_layer = none, ratio_layer = none;
  /// Bulk rheology of the summary (`rheology`): mu and I over the middle
  /// half of the flow, the basal traction's ratio.
  double mu_bulk = none, inertial_number_bulk = none, basal_ratio = none;
  /// The base (summary `base`): H_b/d, and of its top particle layer (the
  /// base surface) the packing density eta_s and the fraction of voids
  /// that trap a flow particle (1: the flow runs on trapped particles).
  double hb_over_d = none, eta_s = none, open_fraction_s = none;
};

/** @brief The spread of v_xb/v_xs that one contact parameter causes on one
 *  base: the paper's Eq. 12 (sigma_mu, over `mu-base`) and Eq. 13 (sigma_e,
 *  over `e-base`). */
struct Sensitivity {
  /// sqrt(1/N sum (v_i - mean)^2) over the N cases of the group (the
  /// paper's population form, N = 3 there); NaN when undefined.
  double sigma = SweepRow::none;
  int cases = 0;       ///< N: the cases of the group
  int not_steady = 0;  ///< of them, flows that were not steady, counted at their last state
  /// The group's first row: the one that stands for it (one point a group in a figure).
  bool first_of_group = false;
};

/** @brief For each row, the sensitivity of its group: the rows that differ
 *  from it in the parameter `axis` ("mu-base" or "e-base") and in nothing
 *  else the sweep varies (other parameters, seed). v_i is the steady ratio,
 *  or the last state's for a flow that is not steady (the paper's e = 1 flows
 *  are "plug-like, unsteady" and are in its Fig. 15b). sigma is NaN when
 *  `axis` is not varied, the group has fewer than two cases, or one of them
 *  has no ratio (arrested: v_xb/v_xs is 0/0; unfinished). */
std::vector<Sensitivity> sensitivity(const std::vector<SweepRow>& rows, const std::string& axis);

/** @brief Reads `case_dir/summary.json` into a row (finished = false with
 *  the reason when it is missing, unreadable or cut, not a chute summary,
 *  of another dimension than `dim` (0: any), or holds a value that is not
 *  a number where a number belongs). */
SweepRow read_sweep_row(const std::string& case_dir, const SweepCase& c, int dim = 0);

/** @brief The version of results.csv's layout, its last column
 *  `format_version`. 1 (no such column): may lack `Hb_over_d`, `eta_s`,
 *  `open_fraction_s`, `sigma_mu` and `sigma_e`; 2: all of them. */
inline constexpr int results_format_version = 2;

/** @brief Writes `results.csv` atomically: `case`, the varied parameters,
 *  then `Phi, theta_deg, mu_base, e_base, Ra, Rp, predicted_class, flow_state,
 *  v_xb, v_xs, ratio, flow_height_dp, flow_rate, order, steady_time,
 *  run_time, last_state_ratio, mu_bulk, inertial_number_bulk, basal_ratio,
 *  v_xb_layer, ratio_layer, Hb_over_d, eta_s, open_fraction_s,
 *  sigma_mu, sigma_e, error, format_version` (empty fields for NaN; sigma_mu and sigma_e:
 *  sensitivity() over mu-base and e-base, empty unless the sweep varies them). @throws IoError. */
void write_sweep_results(const std::string& path, const std::vector<SweepRow>& rows);

/** @brief Figures into `dir` with gnuplot, from the finished steady rows:
 *  `ratio_vs_Ra.svg` (Fig. 11/12, one series per theta or per Phi, the
 *  class thresholds marked; flows that are not steady as a series of their
 *  own, at their last state's ratio), `ratio_vs_<p>.svg` for each of hb, eta, eps
 *  that varies (Fig. 4a, 4b; series per Phi or base type),
 *  `phase_diagram.svg` (Fig. 13: theta against R_a, measured non-slip
 *  filled, slip open) and, when mu-base or e-base vary,
 *  `sensitivity_mu_e.svg` (the ratios) and `sigma_vs_Ra.svg` (Fig. 15a, b:
 *  sigma_mu and sigma_e against R_a). @return "" or a warning. */
std::string write_sweep_figures(const std::string& dir, const std::vector<SweepRow>& rows,
                                const SlipThresholds& thresholds, int dim);

}  // namespace dem
