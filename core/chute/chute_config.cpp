#include "core/chute/chute_config.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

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
      ChuteConfigField{"dp", positive, &C::dp, "flow-particle diameter d_p, m", "dp"},
      ChuteConfigField{"height", positive, &C::height_dp, "flow height H to fill, in d_p", "height_dp"},
      ChuteConfigField{"packing", open(0.0, 0.9), &C::packing, "packing fraction counting the particles of H", "packing"},
      ChuteConfigField{"theta", OptionRange{0.0, 90.0, false, true}, &C::theta_deg,
                       "inclination, degrees, in (0, 90) (unset, 0: 30 in 3D, 25 in 2D)", "theta_deg"},
      ChuteConfigField{"g", positive, &C::g, "gravity, m/s^2", "g"},
      ChuteConfigField{"dt", positive, &C::dt, "time step, s", "dt"},
      ChuteConfigField{"skin", closed(0.0, 2.0), &C::skin,
                       "neighbour-list skin, in d_p (LAMMPS's neighbor skin): the pairs closer than the sum of their "
                       "radii plus this are listed, the list rebuilt before two of them can have closed in by it; "
                       "numerics, not physics (0: a tenth of the largest diameter)",
                       "skin_dp"},
      ChuteConfigField{"retry-dt", closed(0.0, 10.0), &C::dt_retries, "on a blow-up, rerun from the start at dt/2, up to N times",
                       nullptr},
      ChuteConfigField{"mu-flow", non_negative, &C::mu_flow, "flow-flow friction", "mu_flow"},
      ChuteConfigField{"e-flow", open_closed(0.0, 1.0), &C::e_flow, "flow-flow restitution", "e_flow"},
      ChuteConfigField{"mu-base", non_negative, &C::mu_base, "flow-base friction", "mu_base"},
      ChuteConfigField{"e-base", open_closed(0.0, 1.0), &C::e_base, "flow-base restitution", "e_base"},
      ChuteConfigField{"seed", any_number, &C::seed, "random seed of the insertion", "seed"},
      ChuteConfigField{"law", any_number, &C::law,
                       "contact law: hertz (Hertz-Mindlin with Tsuji damping, the paper's) or linear "
                       "(spring-dashpot, Silbert et al. 2001)",
                       "law"},
      // The summary records the stiffness and collision time the run used
      // (stiffness_N_m, collision_time_s), whichever of the two was given.
      ChuteConfigField{"stiffness", non_negative, &C::stiffness,
                       "the linear law's normal stiffness k_n, N/m (0: from --collision-time, else 2e5 m g / d_p)",
                       nullptr, S::stiffness_law},
      ChuteConfigField{"collision-time", non_negative, &C::collision_time,
                       "the linear law's collision time of two flow particles, s (sets k_n; 0: unset)", nullptr,
                       S::stiffness_law},
      ChuteConfigField{"tangential-stiffness-ratio", open_closed(0.0, 10.0), &C::tangential_stiffness_ratio, "the linear law's k_t / k_n",
                       "tangential_stiffness_ratio", S::stiffness_law, "2/7"},
      ChuteConfigField{"damping", any_number, &C::damping,
                       "normal damping: restitution (the law's own, restitution e at every impact speed) or "
                       "paper-literal (gamma_n = ln e / dt as the paper prints it, dt the time step: a force "
                       "-m* |ln e| / dt v_n, LAMMPS's damping mass_velocity; its restitution depends on the speed)",
                       "damping"},
      ChuteConfigField{"base-spin", any_number, &C::base_spin,
                       "base particles: fixed (held whole, LAMMPS's fix freeze) or free (held in place, free to "
                       "turn under the contact torques with their own inertia; setforce 0 0 0 under nve/sphere)",
                       "base_spin"},
      ChuteConfigField{"rolling-friction", non_negative, &C::rolling_flow,
                       "rolling resistance mu_r of flow-flow pairs, and of flow-base pairs unless "
                       "--rolling-friction-base (constant directional torque mu_r R* |F_n|; 0: none)",
                       "rolling_friction_flow"},
      ChuteConfigField{"rolling-friction-base", non_negative, &C::rolling_base, "rolling resistance mu_r of flow-base pairs",
                       "rolling_friction_base", S::every_run, nullptr, true},
      ChuteConfigField{"settle-tolerance", positive, &C::settle_tolerance,
                       "at rest below this kinetic energy per particle, in m g d_p", "settle_tolerance"},
      ChuteConfigField{"settle-time", positive, &C::settle_max_time, "longest settling, s", "settle_max_time"},
      ChuteConfigField{"time", positive, &C::max_time, "longest run after the tilt to reach a steady state, s", "max_time"},
      ChuteConfigField{"steady-window", positive, &C::steady_window, "steady-state window, in sqrt(d_p/g)",
                       "steady_window_tu"},
      ChuteConfigField{"steady-tolerance", positive, &C::steady_tolerance,
                       "relative change of kinetic energy and flow rate allowed between the window's halves "
                       "(a change within two standard errors passes too)",
                       "steady_tolerance"},
      ChuteConfigField{"measure-window", positive, &C::measure_window, "averaging window once steady, in sqrt(d_p/g)",
                       "measure_window_tu"},
      ChuteConfigField{"sample-interval", positive, &C::sample_interval, "between samples, in sqrt(d_p/g)",
                       "sample_interval_tu"},
      ChuteConfigField{"stress-interval", closed(1.0, 1e6), &C::stress_interval,
                       "time steps between samples of the contacts (contact stress, basal traction) in the "
                       "measurement window and the final window",
                       "stress_interval_steps"},
      ChuteConfigField{"snapshot-interval", non_negative, &C::snapshot_interval, "VTK snapshots, s (0: none)", nullptr},
      ChuteConfigField{"checkpoint-interval", non_negative, &C::checkpoint_interval, "checkpoints, s (0: only at the end)",
                       nullptr},
      ChuteConfigField{"kernel-width", open_closed(0.0, 5.0), &C::kernel_width, "Gaussian coarse-graining width, in d_p",
                       "kernel_width_dp"},
      ChuteConfigField{"profile-spacing", open_closed(0.0, 1.0), &C::profile_spacing, "profile grid spacing, in d_p",
                       "profile_spacing_dp"},
  };
  return fields;
}

const ChuteConfigField& chute_config_field(const std::string& option) {
  for (const ChuteConfigField& f : chute_config_fields())
    if (option == f.option) return f;
  throw std::logic_error("chute_config_field: no option '" + option + "'");
}

namespace {

/// The box's two members, which are not options of the table (the box comes from the base).
constexpr std::array<std::pair<const char*, double ChuteConfig::*>, 2> box_members{
    {{"length", &ChuteConfig::length_dp}, {"width", &ChuteConfig::width_dp}}};

}  // namespace

std::string chute_config_text(const ChuteConfig& c) {
  std::ostringstream out;
  out.precision(std::numeric_limits<double>::max_digits10);
  for (const ChuteConfigField& f : chute_config_fields())
    std::visit([&](auto member) { out << f.option << " = " << c.*member << "\n"; }, f.member);
  for (const auto& [key, member] : box_members) out << key << " = " << c.*member << "\n";
  return out.str();
}

ChuteConfig parse_chute_config_text(const std::string& text, const std::string& what) {
  ChuteConfig c;
  std::istringstream in(text);
  std::vector<std::string> seen;
  int line_number = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_number;
    const std::string where = what + ", line " + std::to_string(line_number);
    const auto eq = line.find(" = ");
    if (eq == std::string::npos) throw InputError(where + ": expected 'key = value', got '" + line + "'");
    const std::string key = line.substr(0, eq), value = line.substr(eq + 3);
    if (std::find(seen.begin(), seen.end(), key) != seen.end()) throw InputError(where + ": '" + key + "' given twice");
    seen.push_back(key);
    auto read = [&](auto& target) {
      std::istringstream v(value);
      v >> target;
      if (v.fail() || !(v >> std::ws).eof())
        throw InputError(where + ": '" + value + "' is not a value of " + key);
    };
    bool known = false;
    for (const ChuteConfigField& f : chute_config_fields())
      if (key == f.option) {
        std::visit([&](auto member) { read(c.*member); }, f.member);
        known = true;
      }
    for (const auto& [box_key, member] : box_members)
      if (key == box_key) {
        read(c.*member);
        known = true;
      }
    if (!known) throw InputError(where + ": unknown parameter '" + key + "' (written by a newer program?)");
  }
  return c;
}

double ChuteConfig::time_unit() const { return std::sqrt(dp / g); }

double ChuteConfig::linear_stiffness() const {
  const double m = particle_mass(dp, Material{}.density);
  if (stiffness > 0.0) return stiffness;
  if (collision_time > 0.0) return LinearSpringDashpot::stiffness_for(collision_time, e_flow, m / 2.0);
  return 2e5 * m * g / dp;
}

void ChuteConfig::validate() const {
  // Each number option within its range (the table), then what ties options together.
  for (const ChuteConfigField& f : chute_config_fields())
    std::visit(
        [&](auto member) {
          using T = std::remove_cvref_t<decltype(this->*member)>;
          if constexpr (std::is_arithmetic_v<T>) {
            const double v = static_cast<double>(this->*member);
            if (!f.range.contains(v)) {
              std::ostringstream msg;
              msg << "--" << f.option << " " << f.range.rule() << ", got " << v;
              throw InputError(msg.str());
            }
          }
        },
        f.member);
  if (stiffness > 0.0 && collision_time > 0.0)
    throw InputError("--stiffness and --collision-time both set the linear law's stiffness: give one");
  if (!law_takes_stiffness(law) && (stiffness > 0.0 || collision_time > 0.0))
    throw InputError("--stiffness and --collision-time are the " + laws_taking_stiffness() + " law's: add --law " +
                     laws_taking_stiffness());
  require(sample_interval <= steady_window / 4.0, "sample-interval", sample_interval,
          "must be at most a quarter of --steady-window");
  if (dt * 10.0 > sample_interval * time_unit())
    throw InputError("--dt must be at most a tenth of the sample interval");
}

}  // namespace dem
