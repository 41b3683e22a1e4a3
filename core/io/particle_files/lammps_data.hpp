#pragma once
/** @file
 * @brief LAMMPS data files (`read_data` / `write_data`) with spheres:
 *  `atom_style sphere` and LIGGGHTS's `granular` (Atoms columns `id type
 *  diameter density x y z [ix iy iz]`), and `hybrid sphere ...` (`id type x y
 *  z diameter density ...`). Box from the `xlo xhi` lines; other sections
 *  (Velocities, Masses, ...) skipped.
 */
#include "core/geometry/base.hpp"
#include "core/io/particle_files/particle_table.hpp"
#include "core/io/particle_files/text_file.hpp"

namespace dem {

/** @brief Reads the atoms of a data file. A data file does not say which
 *  axes are periodic (the input's `boundary` command does): the report says
 *  so. @throws InputError `path:line: what`. */
ParticleTable read_lammps_data(TextFile& file);

/** @brief Writes a base as a LAMMPS data file, `atom_style sphere`, every
 *  particle of type 1 and density 2500 kg/m^3 (the paper's), SI units, in
 *  this project's frame (x stream-wise, y up, z span-wise; 2D: z = 0 with
 *  a box of one diameter in z), ready for `read_data`: the box spans the
 *  periodic lengths in x (and z) and, in y, the flat plane to two diameters
 *  above the top. The title line records the flat plane and the
 *  critical-void model, which read_lammps_data takes back.
 *  @throws IoError; written atomically. */
template <int Dim>
void write_lammps_data(const Base<Dim>& base, const std::string& path);

extern template void write_lammps_data<2>(const Base<2>&, const std::string&);
extern template void write_lammps_data<3>(const Base<3>&, const std::string&);

}  // namespace dem
