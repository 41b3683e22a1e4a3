#pragma once
/** @file
 * @brief MercuryDPM `.data` files: frames of a header line `N time xmin ymin
 *  zmin xmax ymax zmax` (2D: `N time xmin ymin xmax ymax`) and N particle
 *  lines `x y z vx vy vz radius ...` (2D: `x y vx vy radius ...`; the
 *  orientation, angular velocity and species columns after the radius are
 *  not read).
 */
#include "core/io/particle_files/lammps_dump.hpp"
#include "core/io/particle_files/particle_table.hpp"
#include "core/io/particle_files/text_file.hpp"

namespace dem {

/** @brief Whether the first two non-blank lines of `text` have the shape of
 *  a MercuryDPM `.data` file (a header of 6 or 8 numbers starting with an
 *  integer count, then a longer particle line). */
bool looks_like_mercury(std::string_view text);

/** @brief Reads frame `choice` of a `.data` file (`first`, `last`, or a
 *  number: the frame's position in the file counting from 0).
 *  @throws InputError `path:line: what`. */
ParticleTable read_mercury_data(TextFile& file, const FrameChoice& choice);

}  // namespace dem
