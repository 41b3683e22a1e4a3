/** @file
 * @brief ChuteExperiment's save() and load(): the configuration (the option
 *  table's key = value text from format 9, the frozen byte layout of
 *  formats 5-8 before), the base, the engine, then the experiment's state
 *  list (serialize_state).
 */
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>

#include "core/chute/chute_experiment.hpp"
#include "core/common/errors.hpp"
#include "core/io/binary_stream.hpp"
#include "core/io/checkpoint.hpp"

namespace dem {

namespace {

template <int Dim>
void put_base(ByteWriter& out, const Base<Dim>& b) {
  out.put<std::uint64_t>(b.particles.size());
  for (const auto& p : b.particles) {
    out.put(p.centre);
    out.put(p.diameter);
    out.put(p.label);
  }
  out.put(b.box.length);
  out.put_string(b.origin);
  out.put<std::uint8_t>(b.wall.has_value());
  out.put(b.wall.value_or(0.0));
  out.put<std::uint8_t>(b.critical.has_value());
  const CriticalModel critical = b.critical.value_or(CriticalModel{});
  out.put<std::uint32_t>(static_cast<std::uint32_t>(critical.kind));
  out.put(critical.delta);
}

template <int Dim>
Base<Dim> get_base(ByteReader& in) {
  Base<Dim> b;
  const auto n = in.get_count(Dim * sizeof(double) + sizeof(double) + sizeof(int));
  b.particles.resize(n);
  for (auto& p : b.particles) {
    in.get_into(p.centre);
    in.get_into(p.diameter);
    in.get_into(p.label);
  }
  in.get_into(b.box.length);
  b.origin = in.get_string();
  const bool has_wall = in.get<std::uint8_t>() != 0;
  const auto wall = in.get<double>();
  if (has_wall) b.wall = wall;
  const bool has_critical = in.get<std::uint8_t>() != 0;
  const auto kind = in.get<std::uint32_t>();
  const auto delta = in.get<double>();
  if (kind > static_cast<std::uint32_t>(CriticalModel::Kind::staggered))
    throw InputError("checkpoint: unknown critical-void model of the base");
  if (has_critical) b.critical = CriticalModel{static_cast<CriticalModel::Kind>(kind), delta};
  return b;
}

/// ChuteConfig's bytes as formats 5 to 8 stored them, frozen: the struct's
/// layout of format 8 (each older format a prefix of it).
struct ConfigBytes8 {
  double dp, length_dp, width_dp, height_dp, packing, theta_deg, g, dt;
  int dt_retries;
  double mu_flow, e_flow, mu_base, e_base;
  std::uint64_t seed;
  double settle_tolerance, settle_max_time, max_time, steady_window, steady_tolerance, measure_window,
      sample_interval;
  int stress_interval;
  double snapshot_interval, checkpoint_interval, profile_spacing, kernel_width;
  ContactLaw law;
  double stiffness, collision_time, tangential_stiffness_ratio, rolling_flow, rolling_base, skin;
  BaseSpin base_spin;
  Damping damping;
};

/// Calls f(stored, member) on each member of ConfigBytes8 and its ChuteConfig member.
template <class F>
void each_stored_member(ConfigBytes8& b, ChuteConfig& c, F f) {
  f(b.dp, c.dp); f(b.length_dp, c.length_dp); f(b.width_dp, c.width_dp); f(b.height_dp, c.height_dp);
  f(b.packing, c.packing); f(b.theta_deg, c.theta_deg); f(b.g, c.g); f(b.dt, c.dt); f(b.dt_retries, c.dt_retries);
  f(b.mu_flow, c.mu_flow); f(b.e_flow, c.e_flow); f(b.mu_base, c.mu_base); f(b.e_base, c.e_base); f(b.seed, c.seed);
  f(b.settle_tolerance, c.settle_tolerance); f(b.settle_max_time, c.settle_max_time); f(b.max_time, c.max_time);
  f(b.steady_window, c.steady_window); f(b.steady_tolerance, c.steady_tolerance);
  f(b.measure_window, c.measure_window); f(b.sample_interval, c.sample_interval);
  f(b.stress_interval, c.stress_interval); f(b.snapshot_interval, c.snapshot_interval);
  f(b.checkpoint_interval, c.checkpoint_interval); f(b.profile_spacing, c.profile_spacing);
  f(b.kernel_width, c.kernel_width); f(b.law, c.law); f(b.stiffness, c.stiffness);
  f(b.collision_time, c.collision_time); f(b.tangential_stiffness_ratio, c.tangential_stiffness_ratio);
  f(b.rolling_flow, c.rolling_flow); f(b.rolling_base, c.rolling_base); f(b.skin, c.skin);
  f(b.base_spin, c.base_spin); f(b.damping, c.damping);
}

ChuteConfig read_config_bytes(ByteReader& in, std::uint32_t version) {
  ChuteConfig c;  // what an older format lacks keeps its default
  ConfigBytes8 b;
  each_stored_member(b, c, [](auto& stored, const auto& member) { stored = member; });
  if (version >= 8) {
    in.get_pod(b);
  } else if (version >= 6) {  // formats 6 and 7: up to base_spin
    in.get_pod_prefix(b, offsetof(ConfigBytes8, base_spin));
  } else {  // format 5: without the skin (the old rule, 0)
    in.get_pod_prefix(b, offsetof(ConfigBytes8, skin));
    b.skin = 0.0;
  }
  if (static_cast<unsigned>(b.law) > static_cast<unsigned>(ContactLaw::linear) ||
      static_cast<unsigned>(b.base_spin) > 1u || static_cast<unsigned>(b.damping) > 1u)
    throw InputError("checkpoint: unknown contact law, base spin or damping (corrupt)");
  each_stored_member(b, c, [](const auto& stored, auto& member) { member = stored; });
  return c;
}

}  // namespace

/// The state after the configuration, the base and the engine, in one list
/// for save() and load(): the phase, the samples, the steady-state search,
/// the profile accumulators, the measurement, the result and the snapshots.
template <int Dim>
template <class Self, class Archive>
void ChuteExperiment<Dim>::serialize_state(Self& e, Archive& ar, std::uint32_t version) {
  ar.template as<int>(e.phase_);
  ar.template as<std::int64_t>(e.n_samples_);
  // Rows of format 7 and older end before v_xb (their instantaneous velocities unknown: NaN).
  const std::size_t row_bytes = version >= 8 ? sizeof(TimeseriesRow) : offsetof(TimeseriesRow, v_xb);
  const std::size_t n_rows = ar.count(e.rows_.size(), row_bytes);
  if constexpr (Archive::reading) e.rows_.resize(n_rows);
  for (auto& r : e.rows_) {
    if constexpr (Archive::reading) {
      if (version < 8) {
        ar.get_pod_prefix(r, row_bytes);
        continue;
      }
    }
    ar.pod(r);
  }
  // The measurements in the file's order: the search, the two windows'
  // profiles, the measurement window's samples.
  SteadyStateSearch::serialize(e.search_, ar);
  MeasurementWindow<Dim>::serialize_profile(e.measurement_, ar);
  FinalWindow<Dim>::serialize(e.final_, ar);
  MeasurementWindow<Dim>::serialize_samples(e.measurement_, ar, version);
  auto& r = e.result_;
  ar.value(r.settled), ar.value(r.settle_time), ar.value(r.tilt_time), ar.template as<int>(r.state);
  ar.value(r.steady_time), ar.value(r.measure_start), ar.value(r.measure_end), ar.value(r.wall_seconds);
  const std::size_t n_warn = ar.count(r.warnings.size(), sizeof(std::uint64_t));
  if constexpr (Archive::reading) {
    if (n_warn > 4096) throw InputError("checkpoint: implausible warning list");
    r.warnings.resize(n_warn);
  }
  for (auto& w : r.warnings) ar.string(w);
  const std::size_t n_snap = ar.count(e.snapshots_.size(), sizeof(double) + sizeof(std::uint64_t));
  if constexpr (Archive::reading) {
    e.snapshots_.clear();
    e.snapshots_.resize(n_snap);
  }
  for (auto& [t, file] : e.snapshots_) {
    ar.value(t);
    ar.string(file);
  }
}

template <int Dim>
std::string ChuteExperiment<Dim>::save() const {
  ByteWriter out;
  out.put_string(chute_config_text(config_));
  put_base(out, base_);
  save_simulation(out, sim_);
  serialize_state(*this, out, checkpoint_version);
  return out.bytes();
}

template <int Dim>
ChuteExperiment<Dim> ChuteExperiment<Dim>::load(const std::string& bytes, std::uint32_t version) {
  ByteReader in(bytes, "checkpoint");
  const ChuteConfig config = version >= 9 ? parse_chute_config_text(in.get_string(), "checkpoint: the configuration")
                                          : read_config_bytes(in, version);
  const Base<Dim> base = get_base<Dim>(in);
  ChuteExperiment e(config, base, false);
  load_simulation(in, e.sim_, version);
  serialize_state(e, in, version);
  if (!in.at_end()) throw InputError("checkpoint: unexpected data after the state (corrupt)");
  if (e.phase_ == ChutePhase::done) {  // the result again, from the same state
    if (e.measurement_.samples() == 0) e.measurement_.discard();
    e.finish_profile();
  }
  return e;
}

template std::string ChuteExperiment<2>::save() const;
template std::string ChuteExperiment<3>::save() const;
template ChuteExperiment<2> ChuteExperiment<2>::load(const std::string&, std::uint32_t);
template ChuteExperiment<3> ChuteExperiment<3>::load(const std::string&, std::uint32_t);

}  // namespace dem
