#pragma once
/** @file
 * @brief A chute case for LAMMPS: the state as a data file and the input
 *  deck with this engine's contact law. The one place that maps the law to
 *  LAMMPS (`pair_style granular`; for the linear law `hooke k_n e'` and
 *  `tangential linear_history k_t 0 mu`; for Hertz `hertz/material E e' nu` with a damping
 *  that makes LAMMPS's normal force this engine's (see LammpsDamping),
 *  `tangential mindlin NULL 0.0 mu`: k_t from E and nu, no tangential
 *  damping, Coulomb friction mu; the same model for the flat wall, `fix
 *  wall/gran granular ... yplane`), used by `chute --engine lammps` and by
 *  the benchmark against LAMMPS (bench/run_peers.sh).
 *  Type 1: flow particles, type 2: the fixed base (`fix freeze`: not moved,
 *  and a contact with it takes the moving particle's mass as its effective
 *  mass, as this engine's fixed particles of infinite mass; its own pairs
 *  excluded from the neighbour list).
 */
#include <optional>
#include <string>

#include "core/engine/material.hpp"
#include "core/engine/simulation.hpp"

namespace dem {

/** @brief How the deck writes the normal damping.
 *
 * This engine's damping is \f$\gamma_n = 2\sqrt{5/6}\,|\beta(e)|\sqrt{2E^*a\,m^*}\f$
 * (a = sqrt(R* delta); LIGGGHTS's hertz model), which gives the restitution e
 * at every impact speed.
 * - `tsuji` (every LAMMPS since 2019, Debian 12's 2022 one among them):
 *   LAMMPS's \f$\eta_n = \alpha(e')\sqrt{\tfrac43E^*a\,m^*}\f$, alpha the
 *   polynomial fit of Tsuji et al. (1992). Given e' = e it gives a more elastic
 *   contact (e = 0.616 for e' = 0.5: measured, tests/python/test_cli_lammps.py);
 *   the deck passes the e' of lammps_tsuji_restitution(), for which the two
 *   damping forces are equal: \f$\alpha(e') = \sqrt5\,|\beta(e)|\f$.
 *   Reachable for e >= 0.114 (alpha(0) = 1.2728). The linear law
 *   (`hooke`, \f$\eta_n = \alpha\sqrt{k_n m^*}\f$ against this engine's
 *   \f$2|\beta|\sqrt{k_n m^*}\f$): \f$\alpha(e') = 2|\beta(e)|\f$, e >= 0.075.
 * - `coeff_restitution` (LAMMPS from 2024 on): LAMMPS's own form of this
 *   engine's damping, given e itself.
 * - `mass_velocity`: the damping the paper prints (`chute --damping
 *   paper-literal`), \f$\gamma_n = \eta\,m^*\f$ with \f$\eta = -\ln e/\Delta t\f$
 *   (LammpsDeck::dt): this engine's feature mass_velocity_damping.
 * e = 1 is written as `damping velocity` with a zero coefficient (no damping). */
enum class LammpsDamping { tsuji, coeff_restitution, mass_velocity };

/** @brief The argument e' of LAMMPS's `damping tsuji` that gives restitution e
 *  (see LammpsDamping). @throws InputError for e < 0.114 (not reachable). */
double lammps_tsuji_restitution(double e, ContactLaw law = ContactLaw::hertz_mindlin);

/** @brief What the deck runs. */
struct LammpsDeck {
  int dim = 3;
  std::string data_file;           ///< read_data (relative to the deck's folder)
  Material material;               ///< every species (E, nu, rho)
  PairProperties flow_flow, flow_base;  ///< e, mu (k_n, k_t/k_n) of type 1-1 and 1-2 pairs (and the wall)
  ContactLaw law = ContactLaw::hertz_mindlin;  ///< hertz/material + mindlin, or hooke + linear_history
  LammpsDamping damping = LammpsDamping::tsuji;
  double g = 9.81, theta_deg = 30.0;    ///< gravity along (sin theta, -cos theta, 0)
  double dt = 1e-5;
  double skin = 0.0;               ///< neighbor skin, m (0: a tenth of d_p)
  double d_flow = 0.005;           ///< for the default skin
  double d_min = 0.0;              ///< smallest diameter, m, for the blow-up test (0: d_flow)
  std::optional<double> wall_y;    ///< the flat plane, y (none: the base particles only)
  long first_step = 0;             ///< reset_timestep: the deck's clock starts here (the tilt)
  long steps = 0;                  ///< run (negative: `-var steps N` on the command line)
  long thermo_every = 1000;        ///< thermo lines (step, time, atoms, kinetic energy)
  long dump_every = 0;             ///< dumps of the flow particles (0: none)
  std::string dump_pattern = "dumps/dump.*.gz";  ///< with '*' the timestep; .gz compressed
  /// With each dump, the contact forces (lammps_contacts.hpp): the pairs and, with a wall, the wall's.
  std::string contacts_pattern = "dumps/contacts.*.gz", wall_contacts_pattern = "dumps/wall.*.gz";
  /// The force on the base at every step, averaged over each dump interval
  /// (`fix ave/time`; lammps_contacts.hpp, read_lammps_basal_force).
  std::string basal_file = "dumps/basal.txt";
  int replicate = 1;               ///< tile the 3D state K x K in x and z (-var rep, benchmark)
  /// The base held in place but free to turn (`chute --base-spin free`):
  /// `setforce 0 0 0` and `nve/sphere` on type 2 instead of `fix freeze`.
  /// LAMMPS then takes m* = m m_b / (m + m_b) for a contact with the base,
  /// where this engine keeps the flow particle's m (docs/chute.md).
  bool base_turns = false;
};

/** @brief Writes the deck. @throws IoError; written atomically. */
void write_lammps_deck(const LammpsDeck& deck, const std::string& path);

/** @brief Writes the particles of `sim` as a LAMMPS data file: `Atoms #
 *  sphere` (`id type diameter density x y z`, type 1 moving, 2 fixed) and
 *  `Velocities` (`id vx vy vz wx wy wz`), the box of the simulation (y from
 *  the lowest centre less `margin_below` to the highest plus `margin_above`;
 *  2D: z of +-d). Ids are the particles' own plus one.
 *  @param[in] areal in 2D, write the density per area (LIGGGHTS reads it so;
 *  LAMMPS reads a volume density in 2D as in 3D)
 *  @throws IoError; written atomically. */
template <int Dim>
void write_lammps_state(const Simulation<Dim>& sim, const std::string& path, double rho, bool areal,
                        double margin_below, double margin_above);

extern template void write_lammps_state<2>(const Simulation<2>&, const std::string&, double, bool, double, double);
extern template void write_lammps_state<3>(const Simulation<3>&, const std::string&, double, bool, double, double);

}  // namespace dem
