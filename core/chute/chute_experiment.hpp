#pragma once
/** @file
 * @brief ChuteExperiment<Dim>: a base, flow particles sampled above it and
 *  settled, the tilt, the run to a steady state and the measurement window.
 *
 * A scenario composed of the engine and core/chute's pieces, stepped by a
 * driver (core/chute/chute_output.hpp) that writes the outputs. Its phases
 * (settle, flow, measure) hand over at a sample, each decided by its step
 * (core/chute/chute_phases.hpp); the flow phase's state is
 * a SteadyStateSearch, the measure phase's a MeasurementWindow, and the
 * final window's a FinalWindow (core/chute/chute_measurements.hpp): a new
 * measurement is a type there and one entry of the state list here. Its whole state
 * can be saved and restored (save()/load()): a restarted experiment
 * continues bitwise like an unbroken one at the same thread count.
 */
#include <chrono>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry/base.hpp"
#include "core/chute/chute_config.hpp"
#include "core/chute/chute_measurements.hpp"
#include "core/chute/chute_phases.hpp"
#include "core/chute/measures.hpp"
#include "core/chute/profiles.hpp"
#include "core/engine/simulation.hpp"
#include "core/io/checkpoint.hpp"
#include "core/io/binary_stream.hpp"

namespace dem {

/** @brief Everything the summary reports. */
struct ChuteResult {
  bool settled = false;          ///< the sample came to rest before settle_max_time
  double settle_time = 0.0;      ///< s of settling
  double tilt_time = 0.0;        ///< simulated time of the tilt, s
  FlowState state = FlowState::running;
  double steady_time = 0.0;      ///< time after the tilt when steady, s (0: never)
  double measure_start = 0.0, measure_end = 0.0;  ///< window averaged, simulated s
  Profile profile;               ///< averaged over the window (steady) or the last state
  bool profile_averaged = false; ///< false: instantaneous profile of the last state
  FlowMeasures measures;
  /// Where the rheology (summary `rheology`) was averaged: "measurement
  /// window" (steady), "final window" (a run that did not become steady:
  /// its last measure_window), "last state".
  std::string rheology_window = "last state";
  FlowMeasures rheology_measures;  ///< measures of the rheology's profile (bulk mu, I, ...)
  BasalTraction basal;           ///< the flow's force per area on the base, averaged like the rheology
  /// The flow's weight per base area (trapped particles included), normal
  /// and stream-wise, Pa (2D: N/m); its mass per area.
  double weight_normal = 0.0, weight_tangential = 0.0, mass_per_area = 0.0;
  /// Stream-wise acceleration of the flow's mean velocity over the window
  /// (linear fit), m/s^2; NaN when not averaged.
  double acceleration = std::numeric_limits<double>::quiet_NaN();
  /// Standard errors of v_xb, v_xs and their ratio over the window, from
  /// batch means of the samples' instantaneous profiles (NaN: not averaged
  /// or too few samples; core/chute/batch_means.hpp).
  double v_xb_error = std::numeric_limits<double>::quiet_NaN();
  double v_xs_error = std::numeric_limits<double>::quiet_NaN();
  double ratio_error = std::numeric_limits<double>::quiet_NaN();
  /// The same of the second base velocity (FlowMeasures::v_xb_layer) and
  /// of ratio_layer.
  double v_xb_layer_error = std::numeric_limits<double>::quiet_NaN();
  double ratio_layer_error = std::numeric_limits<double>::quiet_NaN();
  double flow_rate = 0.0;        ///< mean over the window (or last value)
  double energy_drift = 0.0;     ///< relative change of the kinetic energy over the window
  double order_mean = 0.0;       ///< mean order parameter over the window
  double n_trapped = 0.0;        ///< mean over the window
  std::size_t n_flow = 0, n_base = 0;
  double base_top = 0.0;         ///< y of the base top before shifting it to 0 (m, input frame)
  double base_bottom = 0.0;      ///< y of the flat plane in the chute frame (<= 0)
  double wall_seconds = 0.0;     ///< wall-clock time of the run (all restarts), s
  long steps = 0;                ///< time steps taken
  double particle_steps_per_second = 0.0;
  std::vector<std::string> warnings;
  /// The restitution the run's contact table gives on single head-on
  /// impacts at the run's dt (head_on_impact), at restitution_speeds:
  /// flow-flow, and flow-base (a flow particle on a fixed base particle of
  /// the base's mean diameter; the flat plane's contact where there is none).
  std::vector<double> restitution_flow, restitution_base;
};

/** @brief The normal speeds, m/s, of ChuteResult's measured restitutions. */
inline constexpr double restitution_speeds[] = {0.01, 0.1, 1.0};

template <int Dim>
class ChuteExperiment {
 public:
  using Lateral = typename DimTraits<Dim>::Lateral;

  /** @brief Builds the chute: the base (shifted so that its top is y = 0)
   *  over the flat plane, the box of the base, and `n` flow particles for
   *  a height `H` at the configured packing, inserted at random above the
   *  base (seeded) at a loose packing of 0.3 and left to settle under
   *  gravity normal to the base.
   *  @throws InputError on a bad config or base. */
  ChuteExperiment(const ChuteConfig& config, const Base<Dim>& base);

  /** @brief An experiment that analyses a run made elsewhere (`analyze`):
   *  no flow particles inserted, no stepping; the flow phase starts at
   *  `tilt_time` and observe() feeds it the snapshots, which the same
   *  record, steady-state search, window and profiles then measure.
   *  @throws InputError on a bad config or base. */
  static ChuteExperiment replay(const ChuteConfig& config, const Base<Dim>& base, double tilt_time);

  /** @brief A snapshot of the flow particles for replay(): positions (in the
   *  base's frame, as the base was given: the base top is not yet at y = 0),
   *  velocities, angular velocities (may be empty), diameters. */
  struct Snapshot {
    double time = 0.0;
    std::vector<typename DimTraits<Dim>::Vec> x, v;
    std::vector<typename DimTraits<Dim>::Omega> w;
    std::vector<double> d;
    /// The contact forces at this time, when the run wrote them: i and j
    /// index x, j = -1 the base (one of its particles, or the flat wall);
    /// force on i, branch from j (its periodic image, or the wall's contact
    /// point) to i, in the base's frame. They give the contact stress and
    /// the basal traction as this engine's contacts do.
    std::optional<std::vector<ContactSample<Dim>>> contacts;
  };
  /** @brief Takes the next snapshot of a replayed run as the next sample.
   *  @throws InputError when its particle count differs from the first
   *  snapshot's, or its time does not increase. */
  void observe(const Snapshot& s);
  /** @brief A replay averaged over the given window [t0, t1] (simulated s)
   *  instead of searching for a steady state: the samples from t0 on are
   *  measured until t1, and kept even where the window fails the
   *  steady-state test (a warning says so). */
  void set_replay_window(double t0, double t1);
  /** @brief Ends a replay whose snapshots ran out before it was decided. */
  void finish_replay();
  /** @brief A replay's basal traction measured by the run itself (LAMMPS's
   *  force on the base at every step, averaged over the rheology's window)
   *  instead of from its snapshots' contacts.
   *  @throws std::logic_error for an experiment that is not a finished replay. */
  void set_basal_traction(const BasalTraction& t);

  /** @brief The number of flow particles the constructor inserts: the
   *  packing times the height H d_p over the base area, in particles. */
  static double flow_particle_count(const ChuteConfig& config, const Base<Dim>& base);

  /** @brief Rebuilds an experiment from save()'s bytes, of checkpoint
   *  format `version` (read_checkpoint()): of version 5, the measurement
   *  window's v_xb_layer series is unknown, and so its error (NaN). */
  static ChuteExperiment load(const std::string& bytes, std::uint32_t version = checkpoint_version);
  /** @brief The whole state (config, base, simulation, accumulators). */
  std::string save() const;

  /** @brief Runs one sample interval and updates the phase. */
  void advance();
  bool done() const { return phase_ == ChutePhase::done; }
  /** @brief True right after the advance() that ended on a checkpoint step
   *  (the neighbour list is then rebuilt at the next step, in unbroken and
   *  restarted runs alike). */
  bool checkpoint_due() const { return checkpoint_due_; }
  bool snapshot_due() const { return snapshot_due_; }

  ChutePhase phase() const { return phase_; }
  const ChuteConfig& config() const { return config_; }
  const Base<Dim>& base() const { return base_; }
  const Simulation<Dim>& simulation() const { return sim_; }
  Simulation<Dim>& simulation() { return sim_; }
  const std::vector<TimeseriesRow>& timeseries() const { return rows_; }
  /** @brief The result so far (final once done()). */
  ChuteResult result() const;
  /** @brief The time between samples, s: the sample interval of a run, the
   *  mean spacing of the snapshots of a replay. */
  double sampled_every() const;
  /** @brief The simulated time between two snapshots, s: the requested
   *  `snapshot_interval` rounded to a whole number of samples (0: no
   *  snapshots). */
  double snapshot_spacing() const {
    return static_cast<double>(samples_per_snapshot_) * static_cast<double>(steps_per_sample_) * config_.dt;
  }
  bool replayed() const { return replay_; }
  /** @brief Simulated time left at most, s, for an ETA: the rest of the
   *  phase's longest duration (settling --settle-time, the search for a
   *  steady state --time after the tilt) and the measurement window after
   *  it; the measuring phase's own end once steady. */
  double time_left() const;
  /** @brief Latest steady-state verdict. */
  const SteadyVerdict& verdict() const { return search_.verdict; }
  /** @brief Adds wall-clock seconds to the run's total (the driver times). */
  void add_wall_seconds(double s) { result_.wall_seconds += s; }
  /** @brief Adds a warning to the result (kept in checkpoints). */
  void add_warning(std::string w) { result_.warnings.push_back(std::move(w)); }
  /** @brief Snapshots written so far (time, file), for the .pvd. */
  std::vector<std::pair<double, std::string>>& snapshots() { return snapshots_; }
  const std::vector<std::pair<double, std::string>>& snapshots() const { return snapshots_; }

 private:
  /// save()'s and load()'s list of the state (`Self` const for save).
  template <class Self, class Archive>
  static void serialize_state(Self& e, Archive& ar, std::uint32_t version);
  explicit ChuteExperiment(const ChuteConfig& config, const Base<Dim>& base, bool insert);
  static Simulation<Dim> make_simulation(const ChuteConfig& config, const Base<Dim>& base,
                                         double& base_top, double& base_bottom);
  void record();
  /** Fills the result's restitution_flow and restitution_base. */
  void measure_restitution();
  /** The phase logic after a sample (shared by advance() and observe()). */
  void after_sample();
  /// What the phase that follows a step needs (core/chute/chute_phases.hpp):
  /// the tilt after settling, the window opened, discarded or finished.
  void enter(const PhaseStep& step);
  /** Whether time `t` (default: now) lies in the run's final window. */
  bool in_final_window(double t = -1.0) const;
  /** An empty profile accumulator on the grid of the current state: from
   *  the flat plane to 2 d_p above the highest moving particle. */
  ProfileAccumulator<Dim> profile_grid() const;
  /** The final window's accumulator, made on first use on the grid of the current state. */
  ProfileAccumulator<Dim>& final_accumulator();
  void finish_profile();

  ChuteConfig config_;
  Base<Dim> base_;
  ChuteResult result_;  ///< before sim_: its constructor writes base_top and base_bottom
  Simulation<Dim> sim_;
  ChutePhase phase_ = ChutePhase::settle;
  long steps_per_sample_ = 1, samples_per_checkpoint_ = 0, samples_per_snapshot_ = 0;
  long n_samples_ = 0;
  bool checkpoint_due_ = false, snapshot_due_ = false;
  std::vector<TimeseriesRow> rows_;
  SteadyStateSearch search_;       ///< the flow phase's: the samples after the tilt, the verdict
  MeasurementWindow<Dim> measurement_;///< the measure phase's: the averaged window
  FinalWindow<Dim> final_;         ///< the run's last measure_window, for a flow never steady
  std::vector<ContactSample<Dim>> contacts_;  ///< scratch of the contact samples (not state)
  /// A replay's last snapshot's contacts (simulation indices), and whether it had them (not state: a replay has no checkpoint).
  std::vector<ContactSample<Dim>> last_contacts_;
  bool replay_contacts_ = false;
  bool replay_ = false;
  double window_t0_ = -1.0;  ///< set_replay_window (replays only; negative: search)
  std::vector<std::pair<double, std::string>> snapshots_;
};

extern template class ChuteExperiment<2>;
extern template class ChuteExperiment<3>;

}  // namespace dem
