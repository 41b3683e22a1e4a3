#include "core/io/lammps_case.hpp"
#include "core/io/particle_files/lammps_contacts.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <numbers>
#include <sstream>

#include "core/common/errors.hpp"
#include "core/engine/laws/laws.hpp"
#include "core/engine/simulation.hpp"
#include "core/io/atomic_file.hpp"

namespace dem {

namespace {

/// LAMMPS's fit of Tsuji's damping coefficient (src/GRANULAR, damping tsuji).
double tsuji_alpha(double e) {
  return 1.2728 + e * (-4.2783 + e * (11.087 + e * (-22.348 + e * (27.467 + e * (-18.022 + e * 4.8218)))));
}

/// The contact model of a pair: Hertz with this engine's damping, Mindlin
/// with k_t from E and nu (or the linear spring-dashpot: hooke with k_n and
/// its damping, linear_history with k_t), no tangential damping, Coulomb mu.
std::string granular_model(const Material& m, const PairProperties& p, LammpsDamping damping, ContactLaw law,
                           double dt) {
  std::ostringstream s;
  s << std::setprecision(17);
  visit_law(law, [&]<class Law>() { Law::lammps_normal(s, m, p); });
  std::string kind;
  if (p.restitution >= 1.0) {
    s << 0.0;
    kind = "velocity";
  } else if (damping == LammpsDamping::mass_velocity) {
    s << -std::log(p.restitution) / dt;
    kind = "mass_velocity";
  } else if (damping == LammpsDamping::tsuji) {
    s << lammps_tsuji_restitution(p.restitution, law);
    kind = "tsuji";
  } else {
    s << p.restitution;
    kind = "coeff_restitution";
  }
  visit_law(law, [&]<class Law>() { Law::lammps_tangential(s, m, p); });
  s << " damping " << kind;
  return s.str();
}

}  // namespace

double lammps_tsuji_restitution(double e, ContactLaw law) {
  const double factor = visit_law(law, []<class Law>() { return Law::lammps_tsuji_factor; });
  const double target = -factor * damping_ratio_of(e);
  if (!(target <= tsuji_alpha(0.0))) {
    // The least e reached: |ln e| / sqrt(pi^2 + ln^2 e) = alpha(0) / factor, rounded up to 1e-3.
    const double q = tsuji_alpha(0.0) / factor;
    const double e_min = std::ceil(1000.0 * std::exp(-q * std::numbers::pi / std::sqrt(1.0 - q * q))) / 1000.0;
    std::ostringstream least;
    least << e_min;
    throw InputError("e = " + std::to_string(e) + " is not reachable with LAMMPS's damping tsuji (e >= " + least.str() +
                     "); a LAMMPS from 2024 on gives it with --lammps-damping coeff_restitution");
  }
  // alpha decreases from 1.2728 at 0 to 0.0003 at 1: bisection.
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (tsuji_alpha(mid) > target ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

namespace {

/** The contact forces with each dump (lammps_contacts.hpp's columns): pair
 *  granular's normal force (fx fy fz), tangential force (p1-p3) and the
 *  separation (p10-p12) of every pair in contact, and the wall's force. */
void write_contact_dumps(std::ostream& out, const LammpsDeck& k) {
  out << "compute         pairf all pair/local fx fy fz p1 p2 p3 p10 p11 p12 cutoff radius\n"
      << "compute         pairid all property/local patom1 patom2 cutoff radius\n"
      << "dump            contacts all local " << k.dump_every << ' ' << k.contacts_pattern;
  for (const char* c : lammps_pair_columns) out << ' ' << c;
  out << "\ndump_modify     contacts first yes format float %.10g\n";
  if (k.wall_y) {
    out << "dump            walls flow custom " << k.dump_every << ' ' << k.wall_contacts_pattern;
    for (const char* c : lammps_wall_columns) out << ' ' << c;
    out << "\ndump_modify     walls first yes format float %.10g\n";
  }
  // The force on the base at every step (the vector of the fix that holds
  // it, and the wall's force on the flow summed), averaged over each dump
  // interval: the basal traction without the dumps' sampling.
  const char* hold = k.base_turns ? "hold" : "frozen";
  if (k.wall_y) out << "compute         wallf flow reduce sum f_wall[2] f_wall[3] f_wall[4]\n";
  out << "fix             basal all ave/time 1 " << k.dump_every << ' ' << k.dump_every;
  for (int a = 1; a <= 3; ++a) out << " f_" << hold << '[' << a << ']';
  if (k.wall_y)
    for (int a = 1; a <= 3; ++a) out << " c_wallf[" << a << ']';
  out << " file " << k.basal_file << " format \" %.10g\"\n";
}

}  // namespace

void write_lammps_deck(const LammpsDeck& k, const std::string& path) {
  write_atomically(path, [&](std::ostream& out) {
    out << std::setprecision(17);
    const double theta = k.theta_deg * std::numbers::pi / 180.0;
    const double skin = k.skin > 0.0 ? k.skin : 0.1 * k.d_flow;
    out << "# A chute case written by this project's chute --engine lammps / bench_engine --write-data\n"
           "# (core/io/lammps_case.cpp): type 1 flow, type 2 the fixed base.\n"
        << "units           si\ndimension       " << k.dim << "\nboundary        p m p\n"
        << "atom_style      sphere\natom_modify     map array\ncomm_modify     vel yes\nnewton          off\n"
        << "read_data       " << k.data_file << "\n"
        << "variable        rep index " << k.replicate << "\n"
        << "if \"${rep} > 1\" then \"replicate ${rep} 1 ${rep}\"\n";
    if (k.first_step > 0) out << "reset_timestep  " << k.first_step << "\n";
    out << "pair_style      granular\n"
        << "# The restitution of this engine's damping (core/io/lammps_case.hpp): e = " << k.flow_flow.restitution
        << " flow-flow, " << k.flow_base.restitution << " flow-base\n"
        << "pair_coeff      1 1 " << granular_model(k.material, k.flow_flow, k.damping, k.law, k.dt) << "\n"
        << "pair_coeff      1 2 " << granular_model(k.material, k.flow_base, k.damping, k.law, k.dt) << "\n"
        << "pair_coeff      2 2 " << granular_model(k.material, k.flow_base, k.damping, k.law, k.dt) << "\n"
        << "neighbor        " << skin << " bin\n"
        << "neigh_modify    delay 0 every 1 check yes exclude type 2 2\n"
        << "group           flow type 1\n"
        << "group           base type 2\n";
    if (k.base_turns)  // held in place, turned by the contacts' torques (m* then m m_b / (m + m_b))
      out << "fix             hold base setforce 0.0 0.0 0.0\n"
          << "fix             spin base nve/sphere\n";
    else  // frozen: pair granular then takes the moving particle's mass as the
          // effective mass of a contact with the base, as this engine does
          // (without it, m* = m/2 and the base is more elastic than e)
      out << "fix             frozen base freeze\n";
    out << "fix             integrate flow nve/sphere\n"
        << "fix             grav flow gravity " << k.g << " vector " << std::sin(theta) << ' ' << -std::cos(theta)
        << " 0\n";
    if (k.wall_y)
      out << "fix             wall flow wall/gran granular " << granular_model(k.material, k.flow_base, k.damping, k.law, k.dt) << " yplane "
          << *k.wall_y << " NULL contacts\n";
    if (k.dim == 2) out << "fix             twod all enforce2d\n";
    // A blow-up stops the run as it stops this engine's (blow_up_step: a
    // particle moving more than half the overlap limit of the smallest
    // diameter in a step; LAMMPS would go on: with the open y boundary
    // shrink-wrapped, no atom is lost).
    const double jump = blow_up_step(SimulationConfig{}.overlap_limit, k.d_min > 0.0 ? k.d_min : k.d_flow);
    out << "variable        speed2 atom vx*vx+vy*vy+vz*vz\n"
        << "compute         vmax2 flow reduce max v_speed2\n"
        << "variable        vmax equal sqrt(c_vmax2)\n"
        << "fix             blowup flow halt 100 v_vmax > " << jump / k.dt
        << " error hard message yes\n";
    out << "timestep        " << k.dt << "\n"
        << "compute         flowke flow ke\n"
        << "thermo_style    custom step time atoms c_flowke\n"
        << "thermo          " << k.thermo_every << "\n"
        << "thermo_modify   lost error norm no flush yes\n";
    if (k.dump_every > 0)
      out << "dump            snap flow custom " << k.dump_every << ' ' << k.dump_pattern
          << " id type x y z vx vy vz omegax omegay omegaz radius\n"
          << "dump_modify     snap first yes format float %.10g\n";
    if (k.dump_every > 0) write_contact_dumps(out, k);
    if (k.steps < 0) out << "run             ${steps}\n";  // -var steps N
    else out << "run             " << k.steps << "\n";
    // The last step too, when it is not a multiple of the dump interval: a
    // run of no step writes every dump (`first yes`), the contacts' computes current.
    if (k.dump_every > 0) out << "run             0 post no\n";
  });
}

template <int Dim>
void write_lammps_state(const Simulation<Dim>& sim, const std::string& path, double rho, bool areal,
                        double margin_below, double margin_above) {
  write_atomically(path, [&](std::ostream& out) {
    const auto& p = sim.particles();
    double y_lo = 0.0, y_hi = 0.0, d_max = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      y_lo = std::min(y_lo, p.x[i][1]);
      y_hi = std::max(y_hi, p.x[i][1]);
      d_max = std::max(d_max, 2.0 * p.radius[i]);
    }
    const auto& L = sim.box().length;
    out << std::setprecision(17);
    out << "DEM chute state, " << Dim << "D, t = " << sim.time() << " s, units = si\n\n"
        << p.size() << " atoms\n2 atom types\n\n"
        << "0 " << L[0] << " xlo xhi\n" << y_lo - margin_below << ' ' << y_hi + margin_above << " ylo yhi\n";
    if constexpr (Dim == 3) out << "0 " << L[2] << " zlo zhi\n";
    else out << -d_max << ' ' << d_max << " zlo zhi\n";
    out << "\nAtoms # sphere\n\n";
    for (std::size_t i = 0; i < p.size(); ++i) {
      const double d = 2.0 * p.radius[i];
      // An areal density: our sphere's mass over the disc's area.
      const double density = Dim == 2 && areal ? rho * 2.0 * d / 3.0 : rho;
      out << p.id[i] + 1 << ' ' << (p.fixed[i] ? 2 : 1) << ' ' << d << ' ' << density << ' ' << p.x[i][0] << ' '
          << p.x[i][1] << ' ' << (Dim == 3 ? p.x[i][Dim - 1] : 0.0) << '\n';
    }
    out << "\nVelocities\n\n";
    for (std::size_t i = 0; i < p.size(); ++i) {
      out << p.id[i] + 1 << ' ' << p.v[i][0] << ' ' << p.v[i][1] << ' ';
      if constexpr (Dim == 3)
        out << p.v[i][2] << ' ' << p.w[i][0] << ' ' << p.w[i][1] << ' ' << p.w[i][2] << '\n';
      else
        out << "0 0 0 " << p.w[i] << '\n';
    }
  });
}

template void write_lammps_state<2>(const Simulation<2>&, const std::string&, double, bool, double, double);
template void write_lammps_state<3>(const Simulation<3>&, const std::string&, double, bool, double, double);

}  // namespace dem
