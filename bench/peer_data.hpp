#pragma once
/** @file
 * @brief Writes a developed benchmark state as a LAMMPS / LIGGGHTS data file
 *  (atom_style sphere / granular: id type diameter density x y z, then
 *  Velocities: id vx vy vz wx wy wz), so that the peers time the same state.
 *  Type 1: flow, type 2: fixed base.
 */
#include <algorithm>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <string>

#include "core/engine/simulation.hpp"

namespace dem::bench {

/** @param[in] areal in 2D, write the density per area (LIGGGHTS reads it so;
 *  LAMMPS 2022 reads a volume density in 2D as in 3D) */
template <int Dim>
void write_peer_data(const Simulation<Dim>& sim, const std::string& path, double rho, bool areal) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw std::runtime_error(path + ": cannot write");
  const auto& p = sim.particles();
  double y_lo = 0.0, y_hi = 0.0;
  for (const auto& x : p.x) {
    y_lo = std::min(y_lo, x[1]);
    y_hi = std::max(y_hi, x[1]);
  }
  const auto& L = sim.box().length;
  std::fprintf(f, "DEM chute benchmark state, %dD, t = %.6g s\n\n%zu atoms\n2 atom types\n\n", Dim,
               sim.time(), p.size());
  std::fprintf(f, "0 %.17g xlo xhi\n%.17g %.17g ylo yhi\n", L[0], y_lo - 0.01, y_hi + 0.05);
  if constexpr (Dim == 3) std::fprintf(f, "0 %.17g zlo zhi\n\nAtoms\n\n", L[2]);
  else std::fprintf(f, "-0.005 0.005 zlo zhi\n\nAtoms\n\n");
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double d = 2.0 * p.radius[i];
    // An areal density: our sphere's mass over the disc's area.
    const double density = Dim == 2 && areal ? rho * 2.0 * d / 3.0 : rho;
    std::fprintf(f, "%zu %d %.17g %.17g %.17g %.17g %.17g\n", i + 1, p.fixed[i] ? 2 : 1, d, density,
                 p.x[i][0], p.x[i][1], Dim == 3 ? p.x[i][Dim - 1] : 0.0);
  }
  std::fprintf(f, "\nVelocities\n\n");
  for (std::size_t i = 0; i < p.size(); ++i) {
    if constexpr (Dim == 3)
      std::fprintf(f, "%zu %.17g %.17g %.17g %.17g %.17g %.17g\n", i + 1, p.v[i][0], p.v[i][1],
                   p.v[i][2], p.w[i][0], p.w[i][1], p.w[i][2]);
    else
      std::fprintf(f, "%zu %.17g %.17g 0 0 0 %.17g\n", i + 1, p.v[i][0], p.v[i][1], p.w[i]);
  }
  std::fclose(f);
}

}  // namespace dem::bench
