#pragma once
/** @file
 * @brief Particles from VTK files, read with VTK's own readers: XML
 *  PolyData (`.vtp`) and UnstructuredGrid (`.vtu`), and legacy `.vtk`
 *  polydata or unstructured grids (LIGGGHTS `dump custom/vtk`, Yade
 *  `VTKRecorder`, this project's `.vtp`). One point a particle; the size
 *  from a point array `radius`, `radii` (Yade) or `diameter`; `id`, `type`,
 *  `fixed`, velocity (`velocity`, `v`, `vel`) when present.
 */
#include <string>

#include "core/io/particle_files/particle_table.hpp"

namespace dem {

/** @brief Whether the first bytes are those of a VTK file (XML `<VTKFile`,
 *  or the legacy `# vtk DataFile` line). */
bool looks_like_vtk(std::string_view head);

/** @brief Reads the points and point arrays of a VTK file. This project's
 *  own `.vtp` carries its periodic box, flat plane and critical model as
 *  field data (`periodic_box`, `wall`, `critical_model`, `critical_delta`)
 *  and its layer labels as `layer`; a foreign file has no box (give
 *  `--box-x`/`--box-z`).
 *  @throws InputError naming the file for a file VTK cannot read or one
 *  without a radius or diameter array. */
ParticleTable read_vtk_particles(const std::string& path);

}  // namespace dem
