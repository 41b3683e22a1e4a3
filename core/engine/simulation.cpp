#include "core/engine/simulation.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <iomanip>
#include <limits>
#include <numbers>
#include <sstream>
#include <utility>

#include "core/common/errors.hpp"
#include "core/engine/laws/laws.hpp"
#include "core/engine/threads.hpp"

namespace dem {

namespace {
template <class T>
std::string got(const T& value) {
  std::ostringstream s;
  s << ", got " << value;
  return s.str();
}
}  // namespace

void SimulationConfig::validate() const {
  // The time step is the user's (--dt of chute); the others are set by the
  // programs, so their messages name the field, not an option no program has.
  if (!(dt > 0.0) || !std::isfinite(dt)) throw InputError("--dt must be positive and finite" + got(dt));
  if (!(skin >= 0.0) || !std::isfinite(skin))
    throw InputError("SimulationConfig::skin must not be negative" + got(skin));
  if (reorder_interval < 0)
    throw InputError("SimulationConfig::reorder_interval must not be negative" + got(reorder_interval));
  if (!(overlap_limit > 0.0 && overlap_limit < 1.0))
    throw InputError("SimulationConfig::overlap_limit must lie in (0, 1)" + got(overlap_limit));
}

template <int Dim>
Simulation<Dim>::Simulation(const SimulationBox<Dim>& box, const InteractionTable& table,
                            const SimulationConfig& config)
    : box_(box), table_(table), config_(config), list_(config.skin), forces_(table, config.prefetch_from_bytes, config.isa) {
  config_.validate();
  table_.validate();
  if constexpr (Dim == 3)
    if (config_.inertia == Inertia::disc)
      throw InputError("the disc moment of inertia is a 2D option");
}

template <int Dim>
std::size_t Simulation<Dim>::add_particle(const Vec& x, const Vec& v, double d, int species,
                                          bool fixed, bool turns) {
  if (!(d > 0.0) || !std::isfinite(d)) throw InputError("particle diameter must be positive" + got(d));
  if (species < 0 || species >= table_.n_species())
    throw InputError("unknown species " + std::to_string(species) + " (the table has " +
                     std::to_string(table_.n_species()) + ")");
  forces_valid_ = false;
  if (config_.skin == 0.0 && d > d_max_) {  // a tenth of the largest d; the contact history stays
    list_.set_skin(0.1 * d);
    rebuild_requested_ = true;
  }
  d_max_ = std::max(d_max_, d);
  d_min_ = d_min_ > 0.0 ? std::min(d_min_, d) : d;
  return p_.add(x, v, d, table_.material(species).density, species, fixed, config_.inertia, turns);
}

template <int Dim>
void Simulation<Dim>::add_wall(const PlaneWall& wall) {
  if (wall.axis < 0 || wall.axis >= Dim || box_.periodic[wall.axis])
    throw InputError("a wall must be normal to an open (non-periodic) axis" + got(wall.axis));
  if (wall.normal_sign != 1 && wall.normal_sign != -1)
    throw InputError("a wall's normal_sign must be +1 or -1" + got(wall.normal_sign));
  if (!std::isfinite(wall.position)) throw InputError("a wall's position must be finite" + got(wall.position));
  if (wall.species < 0 || wall.species >= table_.n_species())
    throw InputError("unknown wall species " + std::to_string(wall.species) + " (the table has " +
                     std::to_string(table_.n_species()) + ")");
  walls_.push_back(wall);
  forces_valid_ = false;
}

template <int Dim>
void Simulation<Dim>::set_gravity(double g, double theta_rad) {
  gravity_ = Vec::Zero();
  gravity_[0] = g * std::sin(theta_rad);
  gravity_[1] = -g * std::cos(theta_rad);
}

template <int Dim>
void Simulation<Dim>::blow_up(const std::string& what, int i) const {
  std::ostringstream msg;
  msg << "blow-up at step " << steps_ << " (t = " << time_ << " s): " << what;
  if (i >= 0)  // named by its id (insertion order, the VTK output's "id"): the index changes when sorting
    msg << "; particle " << p_.id[i] << " (index " << i << ") at (" << p_.x[i].transpose()
        << "), velocity (" << p_.v[i].transpose() << ")";
  msg << ". Reduce --dt (now " << config_.dt << " s).";
  throw BlowUpError(msg.str());
}

template <int Dim>
void Simulation<Dim>::compute_forces(const DriftStats<Dim>* drift) {
  const std::size_t n = p_.size();
  if (drift == nullptr) {
    parallel_region(threads_for(n), [&] {
#pragma omp for schedule(static)
      for (std::size_t i = 0; i < n; ++i) {
        p_.f[i] = p_.fixed[i] ? Vec::Zero() : Vec(gravity_ / p_.inv_mass[i]);
        p_.torque[i] = DimTraits<Dim>::zero_omega();
      }
    });
  }
  const bool rebuild = rebuild_requested_ || (drift ? list_.needs_rebuild(n, drift->d2_max, drift->d2_centred_max)
                                                     : list_.needs_rebuild(p_));
  bool motion_written = drift != nullptr;  // by the drift pass, unless reordered since
  if (config_.reorder_interval > 0 && steps_ % config_.reorder_interval == 0 &&
      steps_ != last_reorder_step_) {
    last_reorder_step_ = steps_;
    sort_particles();  // the list, its history and reference positions follow: no rebuild
    motion_written = false;
  }
  if (rebuild) {
    rebuild_requested_ = false;
    list_.build(p_, box_);
  } else if (drift) {
    list_.follow_drift(drift->d_lo, drift->d_hi);
  }
  // A recomputation at the same positions (the first step, or after adding
  // particles or walls) does not advance the tangential springs: they hold
  // the displacement of the steps so far.
  stats_ = forces_.compute(p_, list_, walls_, drift ? config_.dt : 0.0, motion_written);
  if (stats_.max_overlap > config_.overlap_limit) {
    std::ostringstream what;
    what << "overlap " << stats_.max_overlap << " d exceeds the limit " << config_.overlap_limit
         << " d between particle " << p_.id[stats_.i] << " and "
         << (stats_.j >= 0 ? "particle " + std::to_string(p_.id[stats_.j])
                           : "wall " + std::to_string(-1 - stats_.j));
    blow_up(what.str(), stats_.i);
  }
  forces_valid_ = true;
}

template <int Dim>
void Simulation<Dim>::sort_particles() {
  // Order of the cells of side 2 d_max along SimulationBox::slowest_first()
  // (horizontal layers in a chute); ties by current index.
  const std::array<int, Dim> slowest_first = box_.slowest_first();
  const std::size_t n = p_.size();
  Vec lo = p_.x.empty() ? Vec::Zero() : p_.x[0];
  for (const auto& x : p_.x) lo = lo.cwiseMin(x);
  const double cell = 2.0 * d_max_;
  std::vector<std::pair<std::uint64_t, std::size_t>> key(n);
  for (std::size_t i = 0; i < n; ++i) {
    std::uint64_t k = 0;
    for (const int a : slowest_first)
      k = k * 1048576u + static_cast<std::uint64_t>(std::max(0.0, (p_.x[i][a] - lo[a]) / cell));
    key[i] = {k, i};
  }
  std::sort(key.begin(), key.end());
  std::vector<std::size_t> order(n);
  for (std::size_t k = 0; k < n; ++k) order[k] = key[k].second;
  p_.permute(order);
  list_.permute(order);
  forces_.permute(order);
}

template <int Dim>
void Simulation<Dim>::advance(int kicks) {
  const DriftStats<Dim> drift =
      VelocityVerlet<Dim>::kick_drift_reset(p_, config_.dt, kicks, gravity_, list_.reference_positions(),
                                            list_.drift_centre(), forces_.motion_records(p_.size()), config_.isa);
  const double v2_max = drift.v2_max;
  ++steps_;
  time_ += config_.dt;
  if (!(v2_max <= std::numeric_limits<double>::max())) {  // NaN or infinite
    int bad = -1;
    for (std::size_t i = 0; i < p_.size() && bad < 0; ++i)
      if (!p_.x[i].allFinite() || !p_.v[i].allFinite()) bad = static_cast<int>(i);
    blow_up("non-finite position or velocity", bad);
  }
  if (const double jump = blow_up_step(config_.overlap_limit, d_min_); std::sqrt(v2_max) * config_.dt > jump) {
    int fast = -1;
    for (std::size_t i = 0; i < p_.size() && fast < 0; ++i)
      if (p_.v[i].squaredNorm() == v2_max) fast = static_cast<int>(i);
    std::ostringstream what;
    what << "a particle moved more than " << jump / d_min_ << " d (half the overlap limit, of the smallest diameter "
         << d_min_ << " m) in one step";
    blow_up(what.str(), fast);
  }
  compute_forces(&drift);
}

template <int Dim>
void Simulation<Dim>::step() {
  if (!forces_valid_) compute_forces();
  advance(1);
  VelocityVerlet<Dim>::kick(p_, config_.dt);
}

template <int Dim>
void Simulation<Dim>::run(long n_steps) {
  if (n_steps <= 0) return;
  if (!forces_valid_) compute_forces();
  advance(1);
  for (long s = 1; s < n_steps; ++s) advance(2);
  VelocityVerlet<Dim>::kick(p_, config_.dt);
}

template <int Dim>
ContactHistory<Dim> Simulation<Dim>::contact_history() const {
  ContactHistory<Dim> h;
  h.pairs = list_.springs(p_);
  const std::size_t n = p_.size();
  h.list = list_.build_state();
  if (h.list.x_build.size() != n) h.list = {};  // particles added since the last build: rebuilt at the next step
  for (const auto& springs : forces_.wall_springs()) {
    std::vector<Vec> by_id(n, Vec::Zero());
    for (std::size_t i = 0; i < n && i < springs.size(); ++i) by_id[p_.id[i]] = springs[i];
    h.walls.push_back(std::move(by_id));
  }
  return h;
}

template <int Dim>
void Simulation<Dim>::restore(double time, long n_steps, const ContactHistory<Dim>& history) {
  const std::size_t n = p_.size();
  time_ = time;
  steps_ = n_steps;
  list_.set_history(p_, history.pairs);
  std::vector<std::vector<Vec>> walls;
  for (const auto& by_id : history.walls) {
    if (by_id.size() != n) throw InputError("restore: wall springs do not match the particles");
    std::vector<Vec> springs(n);
    for (std::size_t i = 0; i < n; ++i) springs[i] = by_id[p_.id[i]];
    walls.push_back(std::move(springs));
  }
  forces_.set_wall_springs(std::move(walls));
  forces_valid_ = true;
  rebuild_requested_ = history.list.x_build.empty();
  if (!rebuild_requested_) list_.resume(p_, box_, history.list);
}

template <int Dim>
Energy Simulation<Dim>::energy() {
  if (!forces_valid_) compute_forces();
  Energy e;
  const std::size_t n = p_.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (p_.fixed[i]) continue;
    const double m = 1.0 / p_.inv_mass[i];
    e.translational += 0.5 * m * p_.v[i].squaredNorm();
    e.rotational += 0.5 / p_.inv_inertia[i] * DimTraits<Dim>::squared_norm(p_.w[i]);
    e.potential -= m * gravity_.dot(p_.x[i]);
  }
  e.elastic = forces_.elastic_energy(p_, list_, walls_);
  return e;
}

template <int Dim>
std::vector<std::string> Simulation<Dim>::time_step_warnings() const {
  std::vector<std::string> out;
  // The step resolves the contacts of the particles it moves: those of the
  // smallest moving particle k with its like (m* = m/2, R* = r/2) and with
  // the bodies that do not move (m* = m: the largest fixed particle, R* =
  // r r_f / (r + r_f), the shortest of the fixed ones for one material, and
  // each wall, R* = r). A fixed particle is not integrated: its own Rayleigh time bounds
  // nothing (a base of spheres of d_p/2 under a flow of d_p asks no more
  // than the flow does).
  std::size_t k = p_.size(), f = p_.size();
  for (std::size_t i = 0; i < p_.size(); ++i) {
    if (p_.fixed[i]) {
      if (f == p_.size() || p_.radius[i] > p_.radius[f]) f = i;
    } else if (k == p_.size() || p_.radius[i] < p_.radius[k]) {
      k = i;
    }
  }
  if (k == p_.size()) return out;  // nothing moves
  const int s = p_.species[k];
  const Material& m = table_.material(s);
  const double r = p_.radius[k];
  const double nu = m.poisson_ratio;
  const double rayleigh = std::numbers::pi * r * std::sqrt(m.density / m.shear_modulus()) /
                          (0.1631 * nu + 0.8766);
  const std::string law = contact_law_name(table_.law());
  const double mass = particle_mass(2.0 * r, m.density);
  const auto pair_step = [&](int other, double m_eff, double r_eff) {
    const LawCoefficients<double> c =
        make_coefficients(table_.law(), m, table_.material(other), table_.pair(s, other));
    return stable_step(table_.law(), c, m_eff, r_eff);
  };
  double step = pair_step(s, mass / 2.0, r / 2.0);
  if (f != p_.size()) {
    const double rf = p_.radius[f];
    step = std::min(step, pair_step(p_.species[f], mass, r * rf / (r + rf)));
  }
  for (const PlaneWall& w : walls_) step = std::min(step, pair_step(w.species, mass, r));
  // The Rayleigh time is the elastic solid's: it bounds the Hertz law only.
  const bool hertz = law_is_elastic_solid(table_.law());
  const bool over_rayleigh = hertz && config_.dt > 0.2 * rayleigh;
  const bool over_collision = config_.dt > step;
  if (!over_rayleigh && !over_collision) return out;
  // One message: both measures, and the step that satisfies them.
  const double safe = hertz ? std::min(0.2 * rayleigh, step) : step;
  std::ostringstream msg;
  msg << std::setprecision(3) << "time step " << config_.dt << " s is ";
  if (hertz) msg << 100.0 * config_.dt / rayleigh << " % of the Rayleigh time and ";
  msg << 10.0 * config_.dt / step << " % of the " << (hertz ? "Hertz" : law) << " collision time"
      << (hertz ? " at 1 m/s" : "") << " of the smallest moving particle (d = " << 2.0 * r << " m), where "
      << (hertz ? "20 % and 10 % are" : "10 % is") << " safe: --dt " << safe << " or less";
  out.push_back(msg.str());
  return out;
}

template class Simulation<2>;
template class Simulation<3>;

}  // namespace dem
