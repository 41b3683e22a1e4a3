#pragma once
/** @file
 * @brief ParaView output of a base (VTK XML PolyData, `.vtp`): the
 *  particles, and in 3D the Delaunay voids with their roughness.
 */
#include <string>

#include "core/geometry/base.hpp"
#include "core/roughness/roughness.hpp"

namespace dem {

/** @brief Writes the base particles as points with the point-data arrays
 *  `diameter`, `layer` (paper numbering: lowest particle layer 2), `fixed`
 *  (1: base particles are fixed) and `Ra_mean` (mean capped local roughness
 *  R_aij of the voids the particle spans). Show them in ParaView with the
 *  Glyph filter, sphere glyphs scaled by `diameter` (docs/base-files.md).
 *  @param[in] report computed with `keep_voids = true`
 *  @throws IoError; the file is written atomically. */
template <int Dim>
void write_base_vtp(const Base<Dim>& base, const RoughnessReport<Dim>& report,
                    const std::string& path);

/** @brief Writes the voids of every layer of a 3D base as triangles
 *  (vertices at the particle centres, unwrapped across the periodic
 *  boundary) with the cell-data arrays `Ra` (R_aij), `w` (w_ij), `area`
 *  (A_ij, m^2) and `layer`.
 *  @param[in] report computed with `keep_voids = true`
 *  @throws IoError; the file is written atomically. */
void write_voids_vtp(const Base<3>& base, const RoughnessReport<3>& report, const std::string& path);

/** @brief The ParaView files of a base, as `--vtk FILE.vtp` writes them:
 *  `path` (write_base_vtp) and, for a 3D base with particles, the voids
 *  beside it in `path` less `.vtp` plus `_voids.vtp` (write_voids_vtp).
 *  @param[in] report computed with `keep_voids = true`
 *  @throws IoError. */
template <int Dim>
void write_base_vtk_files(const Base<Dim>& base, const RoughnessReport<Dim>& report, const std::string& path);

extern template void write_base_vtk_files<2>(const Base<2>&, const RoughnessReport<2>&, const std::string&);
extern template void write_base_vtk_files<3>(const Base<3>&, const RoughnessReport<3>&, const std::string&);
extern template void write_base_vtp<2>(const Base<2>&, const RoughnessReport<2>&, const std::string&);
extern template void write_base_vtp<3>(const Base<3>&, const RoughnessReport<3>&, const std::string&);

}  // namespace dem
