#include "core/chute/chute_config.hpp"

#include <array>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/common/errors.hpp"
#include "core/engine/laws/laws.hpp"
#include "core/engine/particles.hpp"

namespace dem {

namespace {

void require(bool ok, const char* option, double value, const char* what) {
  if (ok && std::isfinite(value)) return;
  std::ostringstream msg;
  msg << "--" << option << " " << what << ", got " << value;
  throw InputError(msg.str());
}

/// A choice's name on a stream, and back (another name fails the stream).
template <class E, std::size_t N>
std::ostream& put_choice(std::ostream& out, E v, const std::array<const char*, N>& names) {
  return out << names.at(static_cast<std::size_t>(v));
}
template <class E, std::size_t N>
std::istream& get_choice(std::istream& in, E& v, const std::array<const char*, N>& names) {
  std::string s;
  in >> s;
  for (std::size_t k = 0; k < N; ++k)
    if (s == names[k]) {
      v = static_cast<E>(k);
      return in;
    }
  in.setstate(std::ios::failbit);
  return in;
}
constexpr std::array<const char*, 2> base_spin_names{"fixed", "free"};
constexpr std::array<const char*, 2> damping_names{"restitution", "paper-literal"};

}  // namespace

std::ostream& operator<<(std::ostream& out, BaseSpin s) { return put_choice(out, s, base_spin_names); }
std::istream& operator>>(std::istream& in, BaseSpin& s) { return get_choice(in, s, base_spin_names); }
std::ostream& operator<<(std::ostream& out, Damping d) { return put_choice(out, d, damping_names); }
std::istream& operator>>(std::istream& in, Damping& d) { return get_choice(in, d, damping_names); }

bool ChuteConfigField::applies_to(const ChuteConfig& c) const {
  return scope == Scope::every_run || law_takes_stiffness(c.law);
}

std::span<const ChuteConfigField> chute_config_fields() {
  using C = ChuteConfig;
  using S = ChuteConfigField::Scope;
  static const std::array fields{
      ChuteConfigField{"dp", &C::dp, "flow-particle diameter d_p, m", "dp"},
      ChuteConfigField{"height", &C::height_dp, "flow height H to fill, in d_p", "height_dp"},
      ChuteConfigField{"packing", &C::packing, "packing fraction counting the particles of H", "packing"},
      ChuteConfigField{"theta", &C::theta_deg, "inclination, degrees, in (0, 90)", "theta_deg"},
      ChuteConfigField{"g", &C::g, "gravity, m/s^2", "g"},
      ChuteConfigField{"dt", &C::dt, "time step, s", "dt"},
      ChuteConfigField{"skin", &C::skin,
                       "neighbour-list skin, in d_p (LAMMPS's neighbor skin): the pairs closer than the sum of their "
                       "radii plus this are listed, the list rebuilt before two of them can have closed in by it; "
                       "numerics, not physics (0: a tenth of the largest diameter)",
                       "skin_dp"},
      ChuteConfigField{"retry-dt", &C::dt_retries, "on a blow-up, rerun from the start at dt/2, up to N times",
                       nullptr},
      ChuteConfigField{"mu-flow", &C::mu_flow, "flow-flow friction", "mu_flow"},
      ChuteConfigField{"e-flow", &C::e_flow, "flow-flow restitution", "e_flow"},
      ChuteConfigField{"mu-base", &C::mu_base, "flow-base friction", "mu_base"},
      ChuteConfigField{"e-base", &C::e_base, "flow-base restitution", "e_base"},
      ChuteConfigField{"seed", &C::seed, "random seed of the insertion", "seed"},
      ChuteConfigField{"law", &C::law,
                       "contact law: hertz (Hertz-Mindlin with Tsuji damping, the paper's) or linear "
                       "(spring-dashpot, Silbert et al. 2001)",
                       "law"},
      // The summary records the stiffness and collision time the run used
      // (stiffness_N_m, collision_time_s), whichever of the two was given.
      ChuteConfigField{"stiffness", &C::stiffness,
                       "the linear law's normal stiffness k_n, N/m (0: from --collision-time, else 2e5 m g / d_p)",
                       nullptr, S::stiffness_law},
      ChuteConfigField{"collision-time", &C::collision_time,
                       "the linear law's collision time of two flow particles, s (sets k_n; 0: unset)", nullptr,
                       S::stiffness_law},
      ChuteConfigField{"tangential-stiffness-ratio", &C::tangential_stiffness_ratio, "the linear law's k_t / k_n",
                       "tangential_stiffness_ratio", S::stiffness_law, "2/7"},
      ChuteConfigField{"damping", &C::damping,
                       "normal damping: restitution (the law's own, restitution e at every impact speed) or "
                       "paper-literal (gamma_n = ln e / dt as the paper prints it, dt the time step: a force "
                       "-m* |ln e| / dt v_n, LAMMPS's damping mass_velocity; its restitution depends on the speed)",
                       "damping"},
      ChuteConfigField{"base-spin", &C::base_spin,
                       "base particles: fixed (held whole, LAMMPS's fix freeze) or free (held in place, free to "
                       "turn under the contact torques with their own inertia; setforce 0 0 0 under nve/sphere)",
                       "base_spin"},
      ChuteConfigField{"rolling-friction", &C::rolling_flow,
                       "rolling resistance mu_r of flow-flow pairs, and of flow-base pairs unless "
                       "--rolling-friction-base (constant directional torque mu_r R* |F_n|; 0: none)",
                       "rolling_friction_flow"},
      ChuteConfigField{"rolling-friction-base", &C::rolling_base, "rolling resistance mu_r of flow-base pairs",
                       "rolling_friction_base", S::every_run, nullptr, true},
      ChuteConfigField{"settle-tolerance", &C::settle_tolerance,
                       "at rest below this kinetic energy per particle, in m g d_p", "settle_tolerance"},
      ChuteConfigField{"settle-time", &C::settle_max_time, "longest settling, s", "settle_max_time"},
      ChuteConfigField{"time", &C::max_time, "longest run after the tilt to reach a steady state, s", "max_time"},
      ChuteConfigField{"steady-window", &C::steady_window, "steady-state window, in sqrt(d_p/g)",
                       "steady_window_tu"},
      ChuteConfigField{"steady-tolerance", &C::steady_tolerance,
                       "relative change of kinetic energy and flow rate allowed between the window's halves "
                       "(a change within two standard errors passes too)",
                       "steady_tolerance"},
      ChuteConfigField{"measure-window", &C::measure_window, "averaging window once steady, in sqrt(d_p/g)",
                       "measure_window_tu"},
      ChuteConfigField{"sample-interval", &C::sample_interval, "between samples, in sqrt(d_p/g)",
                       "sample_interval_tu"},
      ChuteConfigField{"stress-interval", &C::stress_interval,
                       "time steps between samples of the contacts (contact stress, basal traction) in the "
                       "measurement window and the final window",
                       "stress_interval_steps"},
      ChuteConfigField{"snapshot-interval", &C::snapshot_interval, "VTK snapshots, s (0: none)", nullptr},
      ChuteConfigField{"checkpoint-interval", &C::checkpoint_interval, "checkpoints, s (0: only at the end)",
                       nullptr},
      ChuteConfigField{"kernel-width", &C::kernel_width, "Gaussian coarse-graining width, in d_p",
                       "kernel_width_dp"},
      ChuteConfigField{"profile-spacing", &C::profile_spacing, "profile grid spacing, in d_p",
                       "profile_spacing_dp"},
  };
  return fields;
}

const ChuteConfigField& chute_config_field(const std::string& option) {
  for (const ChuteConfigField& f : chute_config_fields())
    if (option == f.option) return f;
  throw std::logic_error("chute_config_field: no option '" + option + "'");
}

double ChuteConfig::time_unit() const { return std::sqrt(dp / g); }

double ChuteConfig::linear_stiffness() const {
  const double m = particle_mass(dp, Material{}.density);
  if (stiffness > 0.0) return stiffness;
  if (collision_time > 0.0) return LinearSpringDashpot::stiffness_for(collision_time, e_flow, m / 2.0);
  return 2e5 * m * g / dp;
}

void ChuteConfig::validate() const {
  require(dp > 0.0, "dp", dp, "must be positive");
  require(height_dp > 0.0, "height", height_dp, "(flow height in d_p) must be positive");
  require(packing > 0.0 && packing < 0.9, "packing", packing, "must lie in (0, 0.9)");
  require(theta_deg == 0.0 || (theta_deg > 0.0 && theta_deg < 90.0), "theta", theta_deg,
          "(degrees) must lie in (0, 90)");
  require(g > 0.0, "g", g, "must be positive");
  require(dt > 0.0, "dt", dt, "must be positive");
  require(dt_retries >= 0 && dt_retries <= 10, "retry-dt", dt_retries, "must lie in 0..10");
  require(mu_flow >= 0.0, "mu-flow", mu_flow, "must not be negative");
  require(mu_base >= 0.0, "mu-base", mu_base, "must not be negative");
  require(e_flow > 0.0 && e_flow <= 1.0, "e-flow", e_flow, "must lie in (0, 1]");
  require(e_base > 0.0 && e_base <= 1.0, "e-base", e_base, "must lie in (0, 1]");
  require(stiffness >= 0.0, "stiffness", stiffness, "(N/m) must not be negative");
  require(collision_time >= 0.0, "collision-time", collision_time, "(s) must not be negative");
  if (stiffness > 0.0 && collision_time > 0.0)
    throw InputError("--stiffness and --collision-time both set the linear law's stiffness: give one");
  if (!law_takes_stiffness(law) && (stiffness > 0.0 || collision_time > 0.0))
    throw InputError("--stiffness and --collision-time are the " + laws_taking_stiffness() + " law's: add --law " +
                     laws_taking_stiffness());
  require(tangential_stiffness_ratio > 0.0 && tangential_stiffness_ratio <= 10.0, "tangential-stiffness-ratio",
          tangential_stiffness_ratio, "must lie in (0, 10]");
  require(rolling_flow >= 0.0, "rolling-friction", rolling_flow, "must not be negative");
  require(rolling_base >= 0.0, "rolling-friction-base", rolling_base, "must not be negative");
  require(skin >= 0.0 && skin <= 2.0, "skin", skin, "must lie in [0, 2]");
  require(settle_tolerance > 0.0, "settle-tolerance", settle_tolerance, "must be positive");
  require(settle_max_time > 0.0, "settle-time", settle_max_time, "must be positive");
  require(max_time > 0.0, "time", max_time, "must be positive");
  require(steady_window > 0.0, "steady-window", steady_window, "must be positive");
  require(steady_tolerance > 0.0, "steady-tolerance", steady_tolerance, "must be positive");
  require(measure_window > 0.0, "measure-window", measure_window, "must be positive");
  require(stress_interval >= 1 && stress_interval <= 1000000, "stress-interval", stress_interval,
          "must be a number of time steps from 1 to 10^6");
  require(sample_interval > 0.0 && sample_interval <= steady_window / 4.0, "sample-interval",
          sample_interval, "must be positive and at most a quarter of --steady-window");
  require(snapshot_interval >= 0.0, "snapshot-interval", snapshot_interval, "must not be negative");
  require(checkpoint_interval >= 0.0, "checkpoint-interval", checkpoint_interval,
          "must not be negative");
  require(profile_spacing > 0.0 && profile_spacing <= 1.0, "profile-spacing", profile_spacing,
          "must lie in (0, 1]");
  require(kernel_width > 0.0 && kernel_width <= 5.0, "kernel-width", kernel_width,
          "must lie in (0, 5]");
  if (dt * 10.0 > sample_interval * time_unit())
    throw InputError("--dt must be at most a tenth of the sample interval");
}

}  // namespace dem
