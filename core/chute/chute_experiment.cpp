#include "core/chute/chute_experiment.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <iomanip>
#include <limits>
#include <numbers>
#include <random>
#include <sstream>

#include "core/chute/order_parameter.hpp"
#include "core/engine/impact.hpp"
#include "core/engine/laws/laws.hpp"
#include "core/engine/sampling.hpp"
#include "core/common/errors.hpp"
#include "core/io/checkpoint.hpp"

namespace dem {

namespace {

constexpr int flow_species = 0, base_species = 1;
constexpr double loose_packing = 0.3;  ///< insertion packing, below RSA jamming in 2D and 3D
constexpr double order_cutoff = 1.2;   ///< neighbours for the order parameter, in d_p

long steps_for(double seconds, double dt) {
  return std::max(1L, static_cast<long>(std::llround(seconds / dt)));
}

}  // namespace

template <int Dim>
Simulation<Dim> ChuteExperiment<Dim>::make_simulation(const ChuteConfig& c, const Base<Dim>& base,
                                                      double& base_top, double& base_bottom) {
  using Vec = typename DimTraits<Dim>::Vec;
  c.validate();
  for (int k = 0; k < DimTraits<Dim>::n_lateral; ++k) {
    const double L = base.box.length[k];
    if (!(L > 0.0)) throw InputError("the base has no periodic box");
    if (L < 2.2 * c.dp) {
      std::ostringstream m;
      m << std::setprecision(4) << "the box along " << "xz"[k] << " (" << L << " m) is narrower than 2.2 d_p: the flow "
        << "particles' diameter d_p is " << c.dp << " m (--dp, or --phi times the base's d)";
      throw InputError(m.str());
    }
  }
  InteractionTable table(2);
  PairProperties flow, with_base;
  flow.friction = c.mu_flow, flow.restitution = c.e_flow, flow.rolling_friction = c.rolling_flow;
  with_base.friction = c.mu_base, with_base.restitution = c.e_base, with_base.rolling_friction = c.rolling_base;
  for (PairProperties* p : {&flow, &with_base}) {
    p->stiffness = law_takes_stiffness(c.law) ? c.linear_stiffness() : 0.0;
    p->tangential_stiffness_ratio = c.tangential_stiffness_ratio;
  }
  table.set_law(c.law);
  if (c.damping == Damping::paper_literal) table.set_mass_damping_time(c.dt);
  table.set_pair(flow_species, flow_species, flow);
  table.set_pair(flow_species, base_species, with_base);
  table.set_pair(base_species, base_species, with_base);
  SimulationConfig sc;
  sc.dt = c.dt;
  sc.skin = c.skin * c.dp;  // 0: the engine's default
  sc.reorder_interval = flow_reorder_interval;
  Simulation<Dim> sim(SimulationBox<Dim>::chute(base.box), table, sc);
  // The base's top and its flat plane (given, or under the lowest particle).
  base_top = base.top_height();
  const double bottom = base.wall_height();
  for (const auto& bp : base.particles) {
    Vec x = bp.centre;
    for (int k = 0; k < DimTraits<Dim>::n_lateral; ++k) {
      const int a = DimTraits<Dim>::lateral_axes[k];
      const double L = base.box.length[k];
      if (x[a] < -1e-9 * L || x[a] > L * (1 + 1e-9)) {
        std::ostringstream msg;
        msg << "the base is wider than the box: a base particle at " << x[a] << " m along "
            << (a == 0 ? "x" : "z") << " lies outside [0, " << L << ")";
        throw InputError(msg.str());
      }
    }
    x[1] -= base_top;
    sim.add_particle(x, Vec::Zero(), bp.diameter, base_species, true, c.base_spin == BaseSpin::free);
  }
  base_bottom = bottom - base_top;
  // The flat plane under the base (the paper's layer 1), or the whole base.
  sim.add_wall(PlaneWall{1, base_bottom, 1, base_species});
  sim.set_gravity(c.g, 0.0);
  return sim;
}

template <int Dim>
ChuteExperiment<Dim>::ChuteExperiment(const ChuteConfig& config, const Base<Dim>& base)
    : ChuteExperiment(config, base, true) {}

template <int Dim>
ChuteExperiment<Dim>::ChuteExperiment(const ChuteConfig& config, const Base<Dim>& base, bool insert)
    : config_(config),
      base_(base),
      sim_(make_simulation(config, base, result_.base_top, result_.base_bottom)) {
  config_.theta_deg = config_.theta_for(Dim);  // the angle run, for every reader of config()
  const ChuteConfig& c = config_;
  const double tu = c.time_unit();
  steps_per_sample_ = steps_for(c.sample_interval * tu, c.dt);
  const double sample_s = steps_per_sample_ * c.dt;
  samples_per_checkpoint_ =
      c.checkpoint_interval > 0.0 ? std::max(1L, std::lround(c.checkpoint_interval / sample_s)) : 0;
  samples_per_snapshot_ =
      c.snapshot_interval > 0.0 ? std::max(1L, std::lround(c.snapshot_interval / sample_s)) : 0;
  result_.n_base = base.particles.size();
  const double area = base.box.lateral_measure();
  const double volume = DimTraits<Dim>::particle_volume(c.dp);
  const double n_real = flow_particle_count(c, base);
  if (n_real < 1.0 || c.height_dp < 1.0) {
    std::ostringstream msg;
    msg << "--height " << c.height_dp << " d_p cannot hold one flow particle (" << n_real
        << " particles at packing " << c.packing << " over the base)";
    throw InputError(msg.str());
  }
  const std::size_t n = static_cast<std::size_t>(std::llround(n_real));
  result_.n_flow = n;
  measure_restitution();
  if (!insert) return;  // a restart's warnings are its checkpoint's; a replay's are not this engine's
  std::mt19937_64 rng(c.seed);
  InsertionSpec spec;
  spec.d = c.dp;
  spec.species = flow_species;
  spec.gap = 0.01;
  spec.max_attempts = 2000;
  const double slab = n * volume / (loose_packing * area);
  spec.y_min = 0.5 * c.dp * 1.02;
  spec.y_max = spec.y_min + slab;
  std::size_t placed = 0;
  for (int round = 0; round < 20 && placed < n; ++round) {
    spec.n = n - placed;
    placed += insert_random(sim_, spec, rng);
    spec.y_min = spec.y_max;
    spec.y_max += slab / 2.0;
  }
  if (placed < n) throw SimulationError("could not insert the flow particles");
  if (c.damping == Damping::paper_literal) {
    std::ostringstream msg;
    msg << std::setprecision(3) << "--damping paper-literal (gamma_n = ln e / dt, dt = " << c.dt
        << " s): the restitution measured on single impacts at";
    for (const double v : restitution_speeds) msg << ' ' << v;
    msg << " m/s is";
    for (const double e : result_.restitution_flow) msg << ' ' << e;
    msg << " flow-flow (e-flow " << c.e_flow << ") and";
    for (const double e : result_.restitution_base) msg << ' ' << e;
    msg << " flow-base (e-base " << c.e_base << ")";
    result_.warnings.push_back(msg.str());
  }
  // The engine's words on the step, of the flow it moves (hence after the
  // insertion), and the options that act on them.
  for (const auto& w : sim_.time_step_warnings())
    result_.warnings.push_back(w + " (" +
                               (config_.law == ChuteConfig{}.law && config_.dt == 1e-5
                                    ? "1e-5 s is the paper's step, which its results used; "
                                    : "") +
                               "--retry-dt N reruns at dt/2 after a blow-up)");
}

template <int Dim>
void ChuteExperiment<Dim>::measure_restitution() {
  const ChuteConfig& c = config_;
  double d_base = 0.0;
  for (const auto& bp : base_.particles) d_base += bp.diameter;
  // The flat plane as a fixed sphere a thousand times larger (R* within 0.1 % of the wall's).
  d_base = base_.particles.empty() ? 1000.0 * c.dp : d_base / base_.particles.size();
  const InteractionTable& table = sim_.interactions();
  // A diagnostic: an impact that neither parts nor comes to rest within its
  // step limit is NaN (null in the summary), not the end of the run.
  auto measured = [&](int b, double d_b, bool fixed, double v) {
    try {
      return head_on_impact<Dim>(table, flow_species, c.dp, b, d_b, fixed, v, c.dt).restitution;
    } catch (const SimulationError&) {
      return std::numeric_limits<double>::quiet_NaN();
    }
  };
  for (const double v : restitution_speeds) {
    result_.restitution_flow.push_back(measured(flow_species, c.dp, false, v));
    result_.restitution_base.push_back(measured(base_species, d_base, true, v));
  }
}

template <int Dim>
double ChuteExperiment<Dim>::flow_particle_count(const ChuteConfig& c, const Base<Dim>& base) {
  return c.packing * c.height_dp * c.dp * base.box.lateral_measure() / DimTraits<Dim>::particle_volume(c.dp);
}

template <int Dim>
ChuteExperiment<Dim> ChuteExperiment<Dim>::replay(const ChuteConfig& config, const Base<Dim>& base,
                                                  double tilt_time) {
  ChuteExperiment e(config, base, false);
  e.replay_ = true;
  e.phase_ = ChutePhase::flow;
  e.result_.settled = true;
  e.result_.tilt_time = tilt_time;
  e.result_.n_flow = 0;
  e.sim_.set_gravity(config.g, config.theta_for(Dim) * std::numbers::pi / 180.0);
  return e;
}

template <int Dim>
void ChuteExperiment<Dim>::observe(const Snapshot& s) {
  using Vec = typename DimTraits<Dim>::Vec;
  if (!replay_) throw std::logic_error("observe() is for replayed experiments");
  if (done()) return;
  Particles<Dim>& p = sim_.particles();
  const std::size_t n_base = result_.n_base;
  const std::size_t n = s.x.size();
  if (result_.n_flow == 0) {
    if (n == 0) throw InputError("analyze: the first snapshot holds no flow particle");
    for (std::size_t i = 0; i < n; ++i) {
      Vec x = s.x[i];
      x[1] -= result_.base_top;
      sim_.add_particle(x, s.v[i], s.d[i], flow_species, false);
    }
    result_.n_flow = n;
  } else {
    if (n != result_.n_flow)
      throw InputError("analyze: the snapshot at t = " + std::to_string(s.time) + " s holds " + std::to_string(n) +
                       " flow particles, the first held " + std::to_string(result_.n_flow) +
                       " (particles lost or added: the series is not one run)");
    if (!(s.time > sim_.time()))
      throw InputError("analyze: the snapshot times do not increase (t = " + std::to_string(s.time) + " s after " +
                       std::to_string(sim_.time()) + " s)");
    for (std::size_t i = 0; i < n; ++i) {
      p.x[n_base + i] = s.x[i];
      p.x[n_base + i][1] -= result_.base_top;
      p.v[n_base + i] = s.v[i];
    }
  }
  // Unwrapped coordinates (LAMMPS xu) back into the periodic box.
  for (std::size_t i = n_base; i < p.size(); ++i)
    for (int k = 0; k < DimTraits<Dim>::n_lateral; ++k) {
      double& c = p.x[i][DimTraits<Dim>::lateral_axes[k]];
      c = PeriodicBox<Dim>::wrap(c, base_.box.length[k]);
    }
  for (std::size_t i = 0; i < n; ++i)
    p.w[n_base + i] = s.w.empty() ? DimTraits<Dim>::zero_omega() : s.w[i];
  sim_.restore(s.time, 0, ContactHistory<Dim>{});
  if (s.contacts) {
    // As advance() samples them: in the measurement window and the final window.
    last_contacts_ = *s.contacts;
    for (auto& c : last_contacts_) {
      if (c.i >= n || c.j >= static_cast<int>(n)) throw InputError("analyze: a contact names a particle the snapshot lacks");
      c.i += n_base;
      if (c.j >= 0) c.j += static_cast<int>(n_base);
    }
    if (phase_ == ChutePhase::measure) measurement_.add_contacts(sim_, last_contacts_);
    if (in_final_window()) final_accumulator().add_contacts(sim_, last_contacts_);
  } else {
    last_contacts_.clear();
  }
  replay_contacts_ = s.contacts.has_value();
  ++n_samples_;
  after_sample();
}

template <int Dim>
void ChuteExperiment<Dim>::set_replay_window(double t0, double t1) {
  if (!replay_) throw std::logic_error("set_replay_window() is for replayed experiments");
  if (!(t1 > t0) || t0 < result_.tilt_time)
    throw InputError("--window: expected T0,T1 with tilt time <= T0 < T1, got " + std::to_string(t0) + "," +
                     std::to_string(t1));
  window_t0_ = t0;
  config_.measure_window = (t1 - t0) / config_.time_unit();
}

template <int Dim>
void ChuteExperiment<Dim>::finish_replay() {
  if (done()) return;
  if (window_t0_ >= 0.0 && phase_ == ChutePhase::measure && measurement_.samples() > 0) {
    // A given window that the snapshots end in (or at): averaged to its last one.
    result_.measure_end = sim_.time();
    enter({ChutePhase::done});
    return;
  }
  const bool in_window = phase_ == ChutePhase::measure;
  if (in_window) {
    std::ostringstream msg;
    msg << "the snapshots end " << sim_.time() - result_.measure_start << " s into the measurement window of "
        << config_.measure_window * config_.time_unit() << " s: not averaged";
    result_.warnings.push_back(msg.str());
  }
  result_.state = search_.verdict.energy_change > config_.steady_tolerance ? FlowState::accelerating : FlowState::unsteady;
  if (rows_.empty()) throw InputError("analyze: no snapshot after the tilt");
  enter({ChutePhase::done, in_window});
}

template <int Dim>
void ChuteExperiment<Dim>::set_basal_traction(const BasalTraction& t) {
  if (!replay_ || !done()) throw std::logic_error("set_basal_traction() is for finished replays");
  result_.basal = t;
}

template <int Dim>
void ChuteExperiment<Dim>::record() {
  const Particles<Dim>& p = sim_.particles();
  TimeseriesRow r;
  r.time = sim_.time();
  r.phase = static_cast<int>(phase_);
  double kinetic = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!p.fixed[i])
      kinetic += 0.5 / p.inv_mass[i] * p.v[i].squaredNorm() +
                 0.5 / p.inv_inertia[i] * DimTraits<Dim>::squared_norm(p.w[i]);
  r.kinetic = kinetic;
  r.energy_ratio = kinetic_energy_ratio(sim_, config_.g);
  r.flow_rate = mass_flow_rate(sim_);
  std::size_t trapped = 0;
  flow_counts(sim_, r.mean_vx, trapped);
  r.n_trapped = static_cast<double>(trapped);
  const std::vector<double> order = local_order(sim_, flow_species, order_cutoff * config_.dp);
  double sum = 0.0;
  std::size_t count = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!p.fixed[i]) sum += order[i], ++count;
  r.order = count ? sum / count : 0.0;
  r.max_overlap = sim_.contact_stats().max_overlap;
  if (phase_ != ChutePhase::settle && phase_ != ChutePhase::done && in_final_window(sim_.time()))
    final_accumulator().add(sim_, order);
  if (phase_ == ChutePhase::measure) {
    measurement_.add(sim_, order, config_.dp, r);
  } else if (phase_ == ChutePhase::flow) {  // the sample's own profile, as the window's samples
    ProfileAccumulator<Dim> one = profile_grid();
    one.add(sim_, order);
    const FlowMeasures m = measure_profile(one.profile(config_.dp), config_.dp);
    r.v_xb = m.v_xb, r.v_xs = m.v_xs;
  }
  if (phase_ == ChutePhase::flow || phase_ == ChutePhase::measure) r.ratio = r.v_xs != 0.0 ? r.v_xb / r.v_xs : 0.0;
  rows_.push_back(r);
}

template <int Dim>
bool ChuteExperiment<Dim>::in_final_window(double t) const {
  if (phase_ == ChutePhase::settle || phase_ == ChutePhase::done) return false;
  if (t < 0.0) t = sim_.time();
  return t - result_.tilt_time >= config_.max_time - config_.measure_window * config_.time_unit() - 1e-12;
}

template <int Dim>
ProfileAccumulator<Dim>& ChuteExperiment<Dim>::final_accumulator() {
  return final_.accumulator([this] { return profile_grid(); });
}

template <int Dim>
ProfileAccumulator<Dim> ChuteExperiment<Dim>::profile_grid() const {
  const Particles<Dim>& p = sim_.particles();
  double y_hi = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!p.fixed[i]) y_hi = std::max(y_hi, p.x[i][1]);
  const ChuteConfig& c = config_;
  return ProfileAccumulator<Dim>(result_.base_bottom, y_hi + 2.0 * c.dp, c.profile_spacing * c.dp,
                                 c.kernel_width * c.dp, base_.box.lateral_measure());
}

template <int Dim>
void ChuteExperiment<Dim>::advance() {
  if (done()) return;
  const bool tail = in_final_window();
  if (phase_ == ChutePhase::measure || tail) {
    // The contact stress every stress_interval steps of the window: a
    // collisional flow's stress lives in brief impacts (run() in pieces is
    // bitwise run() whole).
    for (long left = steps_per_sample_; left > 0;) {
      const long k = std::min<long>(left, config_.stress_interval);
      sim_.run(k);
      left -= k;
      sim_.contacts(contacts_);  // a buffer kept between samples
      if (phase_ == ChutePhase::measure) measurement_.add_contacts(sim_, contacts_);
      if (tail) final_accumulator().add_contacts(sim_, contacts_);
    }
  } else {
    sim_.run(steps_per_sample_);
  }
  ++n_samples_;
  after_sample();
}

template <int Dim>
void ChuteExperiment<Dim>::after_sample() {
  record();
  const double t = sim_.time();
  const PhaseSample sample{t, rows_.back(), window_t0_};
  switch (phase_) {
    case ChutePhase::settle: enter(settling_step(config_, sample, result_)); break;
    case ChutePhase::flow: enter(steady_search_step(config_, sample, search_, result_)); break;
    case ChutePhase::measure: enter(measuring_step(config_, sample, search_, result_)); break;
    case ChutePhase::done: break;
  }
  checkpoint_due_ = samples_per_checkpoint_ > 0 && n_samples_ % samples_per_checkpoint_ == 0;
  snapshot_due_ = samples_per_snapshot_ > 0 && n_samples_ % samples_per_snapshot_ == 0;
}

template <int Dim>
void ChuteExperiment<Dim>::enter(const PhaseStep& step) {
  if (step.discard_window) measurement_.discard();
  if (step.next == phase_) return;
  if (phase_ == ChutePhase::settle) sim_.set_gravity(config_.g, config_.theta_for(Dim) * std::numbers::pi / 180.0);
  if (step.next == ChutePhase::measure) measurement_.start(profile_grid());
  if (step.next == ChutePhase::done) finish_profile();
  phase_ = step.next;
}

template <int Dim>
void ChuteExperiment<Dim>::finish_profile() {
  const ChuteConfig& c = config_;
  ProfileAccumulator<Dim>& acc = measurement_.accumulator();
  if (acc.empty()) {  // not steady: the instantaneous profile of the last state
    acc = profile_grid();
    acc.add(sim_, local_order(sim_, flow_species, order_cutoff * c.dp));
    if (!replay_) acc.add_contacts(sim_, sim_.contacts());
    else if (replay_contacts_) acc.add_contacts(sim_, last_contacts_);  // the last snapshot's, when it has them
    result_.profile_averaged = false;
    result_.flow_rate = rows_.back().flow_rate;
    result_.order_mean = rows_.back().order;
    result_.n_trapped = rows_.back().n_trapped;
  } else {
    result_.profile_averaged = true;
    result_.flow_rate = measurement_.flow_rate();
    result_.order_mean = measurement_.order();
    result_.n_trapped = measurement_.n_trapped();
    result_.energy_drift = measurement_.energy_drift(rows_.back().energy_ratio);
  }
  result_.profile = acc.profile(c.dp);
  const double theta = c.theta_for(Dim) * std::numbers::pi / 180.0;
  result_.measures = measure_profile(result_.profile, c.dp, c.g * std::cos(theta));
  // The rheology: of the measurement window; for a flow that did not become
  // steady, of the run's final window (measure_window long), if it has one.
  const bool final_window = !result_.profile_averaged && !final_.empty();
  const ProfileAccumulator<Dim>& rheology = final_window ? final_.accumulator() : acc;
  result_.rheology_window = result_.profile_averaged ? "measurement window" : final_window ? "final window" : "last state";
  result_.rheology_measures =
      final_window ? measure_profile(rheology.profile(c.dp), c.dp, c.g * std::cos(theta)) : result_.measures;
  result_.basal = rheology.basal_traction();
  // The weight of the flow per base area (trapped particles included: the
  // base carries them too), and its stream-wise acceleration over the window.
  const Particles<Dim>& p = sim_.particles();
  double mass = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!p.fixed[i] && p.species[i] == flow_species) mass += 1.0 / p.inv_mass[i];
  const double area = base_.box.lateral_measure();
  result_.weight_normal = mass * c.g * std::cos(theta) / area;
  result_.weight_tangential = mass * c.g * std::sin(theta) / area;
  result_.mass_per_area = mass / area;
  result_.acceleration = std::numeric_limits<double>::quiet_NaN();
  if (result_.profile_averaged)
    result_.acceleration = streamwise_acceleration(rows_, result_.measure_start, result_.measure_end);
  else if (final_window)
    result_.acceleration =
        streamwise_acceleration(rows_, result_.tilt_time + c.max_time - c.measure_window * c.time_unit(), sim_.time());
  if (result_.profile_averaged) {
    const WindowErrors e = measurement_.errors(result_.measures);
    result_.v_xb_error = e.v_xb;
    result_.v_xs_error = e.v_xs;
    result_.v_xb_layer_error = e.v_xb_layer;
    result_.ratio_error = e.ratio;
    result_.ratio_layer_error = e.ratio_layer;
  }
}

template <int Dim>
ChuteResult ChuteExperiment<Dim>::result() const {
  ChuteResult r = result_;
  r.steps = sim_.n_steps();
  r.particle_steps_per_second =
      r.wall_seconds > 0.0 ? static_cast<double>(sim_.particles().size()) * r.steps / r.wall_seconds
                           : 0.0;
  return r;
}

template <int Dim>
double ChuteExperiment<Dim>::sampled_every() const {
  if (!replay_) return static_cast<double>(steps_per_sample_) * config_.dt;
  if (rows_.size() < 2) return 0.0;
  return (rows_.back().time - rows_.front().time) / static_cast<double>(rows_.size() - 1);
}

template <int Dim>
double ChuteExperiment<Dim>::time_left() const {
  const ChuteConfig& c = config_;
  const double window = c.measure_window * c.time_unit();
  const double t = sim_.time();
  switch (phase_) {
    case ChutePhase::settle:
      return std::max(0.0, c.settle_max_time - t) + c.max_time + window;
    case ChutePhase::flow: return std::max(0.0, result_.tilt_time + c.max_time - t) + window;
    case ChutePhase::measure: return std::max(0.0, result_.measure_start + window - t);
    case ChutePhase::done: return 0.0;
  }
  return 0.0;
}

template class ChuteExperiment<2>;
template class ChuteExperiment<3>;

}  // namespace dem
