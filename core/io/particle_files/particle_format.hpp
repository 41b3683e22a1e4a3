#pragma once
/** @file
 * @brief The particle-file formats a base is read from and written to, their
 *  names (`--format`), and telling them apart by content.
 */
#include <string>
#include <string_view>

namespace dem {

/** @brief A format of particle files (docs/base-files.md). */
enum class ParticleFormat { automatic, csv, xyzr, lammps_data, lammps_dump, vtk, mercury };

/** @brief `auto`, `csv`, `xyzr`, `lammps-data`, `lammps-dump`, `vtk`, `mercury`. */
std::string to_string(ParticleFormat f);

/** @brief The format named `name`. @throws InputError naming `option` and the names. */
ParticleFormat parse_particle_format(std::string_view name, std::string_view option = "--format");

/** @brief The formats' names, for help texts: "csv|xyzr|...". */
std::string particle_format_names();

/** @brief The format of a file from its first lines: VTK (XML or legacy
 *  header), a LAMMPS dump (`ITEM: TIMESTEP`), a LAMMPS data file (an `N
 *  atoms` line and `xlo xhi`), MercuryDPM (a header of 6 or 8 numbers),
 *  this project's CSV (a header row of names with commas), plain text
 *  (rows of numbers).
 *  @param[in] head the first kilobytes of the (inflated) file
 *  @return automatic when none matches. */
ParticleFormat detect_particle_format(std::string_view head);

}  // namespace dem
