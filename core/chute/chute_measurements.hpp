#pragma once
/** @file
 * @brief The measurements a chute experiment composes, each with its own
 *  state to checkpoint: the time series (one row a sample), the flow
 *  phase's search for a steady state, the measurement window (the measure
 *  phase: the averaged profile, the means of the series, the per-sample
 *  base and surface velocities for the error bars) and the run's final
 *  window (the rheology of a flow that never became steady).
 *
 * ChuteExperiment (core/chute/chute_experiment.hpp) decides when each
 * measurement takes a sample; a new measurement is a new type here, saved
 * in its place of ChuteExperiment's state list.
 */
#include <cstdint>
#include <limits>
#include <vector>

#include "core/chute/measures.hpp"
#include "core/chute/profiles.hpp"
#include "core/chute/steady_state.hpp"
#include "core/engine/simulation.hpp"

namespace dem {

/** @brief One row of the time series (one sample). */
struct TimeseriesRow {
  double time = 0.0;         ///< simulated time, s
  int phase = 0;             ///< ChutePhase
  double kinetic = 0.0;      ///< kinetic energy of the flow particles, J
  double energy_ratio = 0.0; ///< kinetic energy per particle / (m g d_p)
  double flow_rate = 0.0;    ///< mass_flow_rate()
  double mean_vx = 0.0;      ///< mean x velocity of the flow particles, m/s
  double order = 0.0;        ///< mean order parameter of the flow particles
  double n_trapped = 0.0;    ///< flow particles with centre below the base top
  double max_overlap = 0.0;  ///< largest overlap / d of the last force pass
  /// v_xb, v_xs (FlowMeasures, m/s) and v_xb/v_xs of this sample's
  /// instantaneous profile, after the tilt (NaN before it, and in rows of
  /// checkpoints of format 7 and older).
  double v_xb = std::numeric_limits<double>::quiet_NaN();
  double v_xs = std::numeric_limits<double>::quiet_NaN();
  double ratio = std::numeric_limits<double>::quiet_NaN();
};

/** @brief The stream-wise acceleration of the rows' mean velocity between
 *  t0 and t1 (least-squares line through (time, mean_vx)), m/s^2; NaN with
 *  fewer than three rows there. */
double streamwise_acceleration(const std::vector<TimeseriesRow>& rows, double t0, double t1);

/** @brief The flow phase's state: the samples after the tilt (time,
 *  kinetic energy per particle, flow rate) that steady_state() judges, and
 *  its latest verdict. */
struct SteadyStateSearch {
  std::vector<double> t, e, q;
  SteadyVerdict verdict;

  void push(const TimeseriesRow& r) {
    t.push_back(r.time);
    e.push_back(r.energy_ratio);
    q.push_back(r.flow_rate);
  }
  /** @brief steady_state() over the samples so far. */
  const SteadyVerdict& judge(double t0, double window, double tolerance, double arrest_level, bool final) {
    verdict = steady_state(t, e, q, t0, window, tolerance, arrest_level, final);
    return verdict;
  }
  template <class Self, class Archive>
  static void serialize(Self& s, Archive& ar) {
    ar.vector(s.t);
    ar.vector(s.e);
    ar.vector(s.q);
    ar.pod(s.verdict);
  }
};

/** @brief Standard errors of a window's v_xb, v_xs, v_xb_layer and of the
 *  two ratios (NaN: too few samples, or not averaged). */
struct WindowErrors {
  double v_xb = std::numeric_limits<double>::quiet_NaN();
  double v_xs = std::numeric_limits<double>::quiet_NaN();
  double v_xb_layer = std::numeric_limits<double>::quiet_NaN();
  double ratio = std::numeric_limits<double>::quiet_NaN();
  double ratio_layer = std::numeric_limits<double>::quiet_NaN();
};

/** @brief The measure phase's state: the profile averaged over the window's
 *  samples, the sums of the series' flow rate, order and trapped count, the
 *  first sample's kinetic energy, and each sample's instantaneous v_xb,
 *  v_xs, v_xb_layer (for the batch-means errors). */
template <int Dim>
class MeasurementWindow {
 public:
  /** @brief Opens the window on an empty accumulator's grid. */
  void start(ProfileAccumulator<Dim> grid) { acc_ = std::move(grid); }
  /** @brief Forgets every sample (a window that failed the test). */
  void discard();
  /** @brief Adds the current state as a sample: its profile, its
   *  instantaneous v_xb, v_xs (written into `row`, whose other fields are
   *  filled) and the row's values to the means. */
  void add(const Simulation<Dim>& sim, const std::vector<double>& order, double dp, TimeseriesRow& row);
  void add_contacts(const Simulation<Dim>& sim, const std::vector<ContactSample<Dim>>& contacts) {
    acc_.add_contacts(sim, contacts);
  }

  long samples() const { return n_; }
  const ProfileAccumulator<Dim>& accumulator() const { return acc_; }
  ProfileAccumulator<Dim>& accumulator() { return acc_; }
  double flow_rate() const { return q_ / n_; }
  double order() const { return order_ / n_; }
  double n_trapped() const { return trapped_ / n_; }
  /** @brief The kinetic energy's relative change from the first sample to `last`. */
  double energy_drift(double last) const { return e_first_ > 0.0 ? last / e_first_ - 1.0 : 0.0; }
  /** @brief The errors of the window's measures `m` (its averaged profile's). */
  WindowErrors errors(const FlowMeasures& m) const;

  /// The state in two pieces, in their places of the checkpoint's list:
  /// the profile sums, and the samples' sums and series (format 5 lacks
  /// the v_xb_layer series: its error NaN).
  template <class Self, class Archive>
  static void serialize_profile(Self& w, Archive& ar) {
    ProfileAccumulator<Dim>::serialize(w.acc_, ar);
  }
  template <class Self, class Archive>
  static void serialize_samples(Self& w, Archive& ar, std::uint32_t version) {
    ar.value(w.q_), ar.value(w.order_), ar.value(w.trapped_);
    ar.template as<std::int64_t>(w.n_);
    ar.value(w.e_first_);
    ar.vector(w.vxb_);
    ar.vector(w.vxs_);
    if (version >= 6) ar.vector(w.vxb_layer_);
    else if constexpr (Archive::reading)
      w.vxb_layer_.assign(w.vxb_.size(), std::numeric_limits<double>::quiet_NaN());
  }

 private:
  ProfileAccumulator<Dim> acc_;
  double q_ = 0.0, order_ = 0.0, trapped_ = 0.0;
  long n_ = 0;
  double e_first_ = 0.0;
  std::vector<double> vxb_, vxs_, vxb_layer_;
};

/** @brief The run's final window (its last measure_window before the
 *  maximum time): a profile accumulated in case the flow never becomes
 *  steady, so that its rheology is still an average. Its grid is made at
 *  its first sample. */
template <int Dim>
class FinalWindow {
 public:
  /** @brief The accumulator, made on the grid `make_grid()` returns at
   *  first use. */
  template <class MakeGrid>
  ProfileAccumulator<Dim>& accumulator(MakeGrid make_grid) {
    if (acc_.grid_points() == 0) acc_ = make_grid();
    return acc_;
  }
  const ProfileAccumulator<Dim>& accumulator() const { return acc_; }
  bool empty() const { return acc_.empty(); }

  template <class Self, class Archive>
  static void serialize(Self& w, Archive& ar) {
    ProfileAccumulator<Dim>::serialize(w.acc_, ar);
  }

 private:
  ProfileAccumulator<Dim> acc_;
};

extern template class MeasurementWindow<2>;
extern template class MeasurementWindow<3>;

}  // namespace dem
