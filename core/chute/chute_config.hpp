#pragma once
/** @file
 * @brief ChuteConfig: every parameter of a chute-flow experiment, with the
 *  paper's defaults (section II.A), and its validation.
 */
#include <cmath>
#include <cstdint>
#include <limits>
#include <istream>
#include <ostream>
#include <span>
#include <string>
#include <variant>

#include "core/common/option_range.hpp"
#include "core/engine/material.hpp"

namespace dem {

/** @brief How the base particles move (`--base-spin`): `fixed`, held whole
 *  (never move nor turn: LAMMPS's `fix freeze`); `free`, held in place but
 *  free to turn about their centres under the contact torques, with their
 *  own moment of inertia (LAMMPS's `setforce 0 0 0` under `nve/sphere`).
 *  The flat plane under the base is a wall either way. */
enum class BaseSpin : std::int32_t { fixed = 0, free = 1 };
/** @brief The normal damping (`--damping`): `restitution`, the law's own,
 *  which gives the restitution e at every impact speed (Tsuji's for Hertz);
 *  `paper-literal`, the form the paper prints (section II.A,
 *  \f$\gamma_n = \ln e/\Delta t\f$) with \f$\Delta t\f$ the time step, read as
 *  a damping rate per unit effective mass: \f$F_d = -m^*|\ln e|/\Delta t\,v_n\f$
 *  (LAMMPS's `damping mass_velocity`), whose restitution depends on the
 *  impact speed and on dt (docs/engine.md measures it). */
enum class Damping : std::int32_t { restitution = 0, paper_literal = 1 };

std::ostream& operator<<(std::ostream& out, BaseSpin s);
std::istream& operator>>(std::istream& in, BaseSpin& s);
std::ostream& operator<<(std::ostream& out, Damping d);
std::istream& operator>>(std::istream& in, Damping& d);

/** @brief A chute-flow experiment (SI units; lengths of the box and the fill
 *  height in flow-particle diameters). Plain struct; `validate()` checks it.
 *  Species: 0 flow particles, 1 base particles and the flat plane under the
 *  base. */
struct ChuteConfig {
  double dp = 0.005;            ///< flow-particle diameter d_p, m
  /// Unused: the chute box is the base's (`--length`/`--width` fit the base
  /// to it, fit_base_to_box). Kept so that the checkpoints of format 5,
  /// which store this struct's bytes, keep their layout.
  double length_dp = 30.0, width_dp = 10.0;
  double height_dp = 40.0;      ///< flow height H to fill, in d_p
  double packing = 0.6;         ///< packing fraction used to count the particles of H
  /// Inclination, degrees; 0: the default of the dimension (30 3D, 25 2D),
  /// resolved by ChuteExperiment (its config() holds the angle run).
  double theta_deg = 0.0;
  double g = 9.81;              ///< gravity, m/s^2
  double dt = 1e-5;             ///< time step, s
  /// On a blow-up, rerun from the start with dt halved, at most this many
  /// times (0: a blow-up ends the run with an error).
  int dt_retries = 0;
  double mu_flow = 0.5, e_flow = 0.5;  ///< flow-flow friction and restitution
  double mu_base = 0.5, e_base = 0.5;  ///< flow-base (and flow-plane) friction and restitution
  std::uint64_t seed = 1;       ///< random insertion

  // Sampling (settling under gravity normal to the base).
  double settle_tolerance = 1e-4;  ///< at rest: kinetic energy per particle below this m g d_p
  double settle_max_time = 3.0;    ///< s

  // Flow.
  double max_time = 10.0;  ///< longest search for a steady state after the tilt, s
  /// Steady-state window, in sqrt(d_p/g) (20: 0.45 s for d_p = 5 mm).
  double steady_window = 20.0;
  double steady_tolerance = 0.02;   ///< relative change allowed over the window
  double measure_window = 40.0;     ///< averaging window once steady, in sqrt(d_p/g)
  double sample_interval = 0.25;    ///< between samples (time series, profiles), in sqrt(d_p/g)
  /// Time steps between two samples of the contacts (contact stress, basal
  /// traction) in the measurement window and the final window. A collision
  /// lasts about 4.5 steps at the paper's dt: every 3 steps sees each one
  /// (the basal traction against the weight at 1, 3 and 10:
  /// docs/rheology.md).
  int stress_interval = 3;
  double snapshot_interval = 0.25;  ///< VTK snapshots, s of simulated time (0: none)
  double checkpoint_interval = 0.5; ///< s of simulated time (0: only at the end)
  double profile_spacing = 0.1;     ///< profile grid spacing, in d_p
  double kernel_width = 0.5;        ///< Gaussian coarse-graining width, in d_p

  // Contact law, then the skin. Last: checkpoints store this struct's bytes (version 5 on),
  // and the payloads of version 4 kept as fuzz seeds and regression inputs
  // were converted by inserting these fields at the end.
  /// Contact law of every pair (`--law`): Hertz–Mindlin, the paper's, or the
  /// linear spring–dashpot (laws/).
  ContactLaw law = ContactLaw::hertz_mindlin;
  /// The linear law's normal stiffness k_n, N/m (0: from collision_time, else
  /// Silbert et al.'s 2e5 m g / d_p; linear_stiffness()).
  double stiffness = 0.0;
  /// The linear law's collision time of two flow particles at e-flow, s (0: unset).
  double collision_time = 0.0;
  double tangential_stiffness_ratio = 2.0 / 7.0;  ///< the linear law's k_t / k_n
  /// Rolling resistance mu_r of flow-flow and flow-base pairs (0: none, the paper's).
  double rolling_flow = 0.0, rolling_base = 0.0;
  /// Neighbour-list skin, in d_p (`--skin`; 0: a tenth of the largest
  /// diameter, which a run
  /// resumed from a format-5 checkpoint keeps). Last, after the fields of
  /// format 5: a format-5 checkpoint holds this struct's bytes up to it.
  double skin = 0.3;
  // Checkpoint format 8 on (a format-6 or 7 checkpoint holds the bytes up to base_spin).
  BaseSpin base_spin = BaseSpin::fixed;  ///< `--base-spin`
  Damping damping = Damping::restitution;  ///< `--damping`

  /** @brief The inclination in degrees for dimension `dim` (default resolved). */
  double theta_for(int dim) const { return theta_deg > 0.0 ? theta_deg : (dim == 3 ? 30.0 : 25.0); }
  /** @brief The linear law's k_n, N/m: `stiffness`, else the one giving
   *  `collision_time` to two flow particles at `e_flow`
   *  (LinearSpringDashpot::stiffness_for), else Silbert et al. (2001)'s
   *  \f$2\cdot10^5\,m g/d_p\f$ (m the flow particle's mass). */
  double linear_stiffness() const;
  /** @brief sqrt(d_p/g), the time unit of the windows. */
  double time_unit() const;
  /** @throws InputError naming the option and the bad value. */
  void validate() const;
};

/** @brief One parameter of ChuteConfig, described once: its option (command
 *  line, `--config` file, `--print-config`), the values it takes (checked
 *  by ChuteConfig::validate()), its help, its key in the
 *  summary's `inputs` (the sweep's columns are read by those keys). The
 *  table chute_config_fields() drives all of them. */
struct ChuteConfigField {
  using Member = std::variant<double ChuteConfig::*, int ChuteConfig::*, std::uint64_t ChuteConfig::*,
                              ContactLaw ChuteConfig::*, BaseSpin ChuteConfig::*, Damping ChuteConfig::*>;
  /// Which runs the parameter belongs to (the others neither print nor record it).
  /// (stiffness_law: the runs of a law that takes its stiffness from the pair, the linear law).
  enum class Scope { every_run, stiffness_law };
  const char* option;    ///< without the leading `--`
  OptionRange range;     ///< the values it takes (a number option; others: any_number)
  Member member;
  const char* help;      ///< --help text, the unit included
  const char* json_key;  ///< in summary.json `inputs`; nullptr: not recorded there
  Scope scope = Scope::every_run;
  /// --help shows this instead of the default's digits (nullptr: the digits).
  const char* default_text = nullptr;
  /// No default of its own: unset unless given (rolling-friction-base
  /// then takes rolling-friction's value).
  bool no_default = false;
  /** @brief Whether the parameter belongs to run `c` (the linear law's only
   *  to runs of that law). */
  bool applies_to(const ChuteConfig& c) const;
};

/** @brief Every parameter of ChuteConfig that a user sets, in the order of
 *  `--help` and `--print-config` (length_dp and width_dp are not among
 *  them: the box comes from the base, `--length`/`--width`). */
std::span<const ChuteConfigField> chute_config_fields();
/** @brief The field of an option. @throws std::logic_error for an unknown name. */
const ChuteConfigField& chute_config_field(const std::string& option);

/** @brief The configuration as text, one `key = value` a line: every field
 *  of chute_config_fields() under its option's name, then the box (`length`,
 *  `width`, in d_p); numbers to round-trip precision. What a checkpoint
 *  stores (so that the file does not depend on the struct's layout). */
std::string chute_config_text(const ChuteConfig& c);
/** @brief The configuration chute_config_text() wrote. A key the text does
 *  not hold keeps its default (a field added later reads from older text).
 *  @throws InputError naming `what` and the line: an unknown key, a value
 *  that does not read, a key given twice. */
ChuteConfig parse_chute_config_text(const std::string& text, const std::string& what);

}  // namespace dem
