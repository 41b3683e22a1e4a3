#pragma once
/** @file
 * @brief The driver of a chute experiment and its outputs: summary.json,
 *  profile.csv, timeseries.csv, the VTK time series (chute.pvd +
 *  snapshots/chute_NNNNNN.vtp), checkpoint.bin and gnuplot plots, all written
 *  atomically into one directory.
 */
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/chute/chute_experiment.hpp"
#include "core/roughness/convention.hpp"

namespace dem {

/** @brief What the summary reports about the base besides the run. */
struct BaseSummary {
  bool has_roughness = false;
  double phi = 0.0, ra = 0.0, rp = 0.0;
  std::string predicted_class;  ///< slip / transition / non-slip
  bool rp_non_slip = false;
  CriticalModel critical;  ///< the critical-void model R_a was computed with
  Convention convention = Convention::geometric;  ///< the reading of A_m (Eq. 2b) R_a was computed with
  Substrate substrate = Substrate::flat;          ///< what lies under the lowest layer
  /// The base's geometry as `base --json` gives it: d, m; H_b/d
  /// (Base::thickness); the packing density of each particle layer and the
  /// fraction of its voids that trap a flow particle, bottom first.
  double d = 0.0, hb_over_d = 0.0;
  std::vector<double> eta, open_fraction;
};

/** @brief The roughness of a run's base at its Phi, for the summary (the
 *  flat plane alone: R_a = 0); its warnings (trapping voids, ...) are
 *  appended to `warnings`. */
template <int Dim>
BaseSummary summarize_base(const Base<Dim>& base, double d, double phi, std::vector<std::string>& warnings);
extern template BaseSummary summarize_base<2>(const Base<2>&, double, double, std::vector<std::string>&);
extern template BaseSummary summarize_base<3>(const Base<3>&, double, double, std::vector<std::string>&);

/** @brief Where the snapshots of an analysed run came from (`analyze`). */
struct ReplaySource {
  std::string dumps;          ///< the pattern or file given
  std::size_t frames = 0;     ///< snapshots read
  std::string format;         ///< of the snapshot files
  double first_time = 0.0, last_time = 0.0;
  std::string vertical;       ///< the files' axis taken as up, and why
};

/** @brief Where and how to write. */
struct ChuteOutputOptions {
  std::string dir;           ///< output directory (created)
  bool plots = true;         ///< run gnuplot at the end (skipped with a warning when missing)
  int threads = 1;           ///< reported
  std::string thread_placement;  ///< reported (set_threads)
  BaseSummary base;
  /// Set for `analyze`: the summary says what was analysed.
  std::optional<ReplaySource> replay;
  /// The engine that ran the flow after the tilt (`chute --engine`).
  std::string engine = "dem";
  /// Polled after every sample: when it says stop (a signal), the run
  /// writes its checkpoint and time series and ends with RunInterrupted.
  std::function<int()> stop_signal;
  /// Called about once per wall second and at the end with a progress line.
  std::function<void(const std::string&)> progress;
};

/** @brief A run stopped by a signal after its checkpoint was written. */
class RunInterrupted : public std::runtime_error {
 public:
  RunInterrupted(int signal, const std::string& what) : std::runtime_error(what), signal_(signal) {}
  int signal() const { return signal_; }

 private:
  int signal_;
};

/** @brief The times after the tilt, s, at which the summary's
 *  `ratio_after_tilt` gives the instantaneous v_xb, v_xs and ratio (the
 *  time series' sample nearest each). */
inline constexpr double ratio_sample_times[] = {1.0, 2.0, 3.0, 4.0, 6.0};

/** @brief A measured v_xb/v_xs below this counts as non-slip (the Bagnold
 *  fit is then reported as applicable). */
inline constexpr double non_slip_ratio = 0.1;

/** @brief Runs `e` to the end, writing snapshots and checkpoints on the
 *  way and every output at the end. Works for a fresh and for a restored
 *  experiment alike. A blow-up (BlowUpError) with `config().dt_retries > 0`
 *  discards the run and its outputs and runs again from the start over the
 *  same base at dt/2 (`e` is replaced; the warnings say why).
 *  @return the final result. @throws IoError, SimulationError */
template <int Dim>
ChuteResult run_chute(ChuteExperiment<Dim>& e, const ChuteOutputOptions& options);

/** @brief Writes the results of a finished experiment (`timeseries.csv`,
 *  `profile.csv`, the plots, `summary.json`, in that order, each
 *  atomically): the end of run_chute, and all that `analyze` writes.
 *  @param[in] files the files the summary lists as written
 *  @return the result as written (with a plot warning, if any). */
template <int Dim>
ChuteResult write_chute_results(const ChuteExperiment<Dim>& e, const ChuteOutputOptions& options,
                                const std::vector<std::string>& files);

/** @brief What analyze writes (chute_output_files less the snapshots and the
 *  checkpoint); its `base.csv` is the base as analysed, in this project's
 *  frame (a foreign file's vertical axis turned to y). */
inline const std::vector<std::string> analyze_output_files = {
    "summary.json", "profile.csv",          "timeseries.csv", "base.csv",    "base.vtp",
    "base_voids.vtp", "velocity_profile.svg", "energy.svg",     "rheology.svg", "plots.gp"};

/** @brief What run_chute writes in its directory (a trailing '/': a folder).
 *  `base.csv`: the base the run is on (write_base_csv), written when the run
 *  starts: a generated base (a poured one is a DEM pouring) is then kept
 *  with its results, and the case folder holds all a rerun needs; beside it
 *  `base.vtp` and (3D) `base_voids.vtp` for ParaView (write_run_base). */
inline const std::vector<std::string> chute_output_files = {
    "summary.json", "profile.csv", "timeseries.csv",       "chute.pvd",  "snapshots/",   "checkpoint.bin", "base.csv",
    "base.vtp",     "base_voids.vtp", "velocity_profile.svg", "energy.svg", "rheology.svg", "plots.gp"};

/** @brief The base of a run into its folder `dir`: `base.csv`
 *  (write_base_csv) and, for a base of particles whose roughness `summary`
 *  describes, `base.vtp` and (3D) `base_voids.vtp` with every void's
 *  R_aij, w_ij, area and layer (write_base_vtk_files), atomically.
 *  @throws IoError */
template <int Dim>
void write_run_base(const Base<Dim>& base, const BaseSummary& summary, const std::string& dir);
extern template void write_run_base<2>(const Base<2>&, const BaseSummary&, const std::string&);
extern template void write_run_base<3>(const Base<3>&, const BaseSummary&, const std::string&);

/** @brief Path of the checkpoint in an output directory. */
std::string checkpoint_path(const std::string& dir);

/** @brief A restart written into another folder `to` than its run's `from`:
 *  the run's snapshots and their collection (`chute.pvd`) copied there (a
 *  file already in `to` is kept), so that the series stays whole.
 *  @throws IoError naming what could not be copied. */
void copy_restart_outputs(const std::string& from, const std::string& to);

/** @brief The version of summary.json's layout, its key `format_version`.
 *  1 (no such key): may lack `base` (the base's H_b/d and layers), its
 *  `open_fraction`, `ratio_after_tilt` and `restitution_measured`; 2: all of
 *  them. Readers take what a version has; docs/chute.md lists the keys. */
inline constexpr int summary_format_version = 2;

/** @brief The summary as a JSON string (also written by run_chute). */
template <int Dim>
std::string chute_summary_json(const ChuteExperiment<Dim>& e, const ChuteResult& r,
                               const ChuteOutputOptions& options,
                               const std::vector<std::string>& files = chute_output_files);

extern template ChuteResult run_chute<2>(ChuteExperiment<2>&, const ChuteOutputOptions&);
extern template ChuteResult run_chute<3>(ChuteExperiment<3>&, const ChuteOutputOptions&);
extern template std::string chute_summary_json<2>(const ChuteExperiment<2>&, const ChuteResult&,
                                                  const ChuteOutputOptions&, const std::vector<std::string>&);
extern template std::string chute_summary_json<3>(const ChuteExperiment<3>&, const ChuteResult&,
                                                  const ChuteOutputOptions&, const std::vector<std::string>&);
extern template ChuteResult write_chute_results<2>(const ChuteExperiment<2>&, const ChuteOutputOptions&,
                                                   const std::vector<std::string>&);
extern template ChuteResult write_chute_results<3>(const ChuteExperiment<3>&, const ChuteOutputOptions&,
                                                   const std::vector<std::string>&);

}  // namespace dem
