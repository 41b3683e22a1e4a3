#pragma once
/** @file
 * @brief A picture of a base (PNG, drawn offscreen by gnuplot's pngcairo):
 *  the particles and their voids coloured by the local roughness R_aij,
 *  as the paper's Fig. 8 and 10 show them.
 */
#include <string>

#include "core/geometry/base.hpp"
#include "core/roughness/roughness.hpp"

namespace dem {

/** @brief Draws the base into `path` (a `.png`).
 *
 * 3D: the top view (x across, z up the page, equal scales) of the top
 * particle layer's Delaunay voids, each filled by its capped R_aij
 * (colour bar 0 to 1), under the outlines of every base particle (the top
 * layer's black, the lower layers' grey). 2D: the side view (x, y) of the
 * discs on the flat plane, each gap of the top layer drawn as a bar between
 * its two particles coloured by its R_aij. The title gives the origin,
 * Phi, R_a, R_p and the class. The gnuplot script stays beside the
 * picture (`path` less `.png`, plus `.gp`): `gnuplot F.gp` redraws it.
 * @param[in] report computed with `keep_voids = true`
 * @return "" when written, else why not (gnuplot missing or failed).
 * @throws IoError when the script cannot be written. */
template <int Dim>
std::string write_base_png(const Base<Dim>& base, const RoughnessReport<Dim>& report, const std::string& path);

extern template std::string write_base_png<2>(const Base<2>&, const RoughnessReport<2>&, const std::string&);
extern template std::string write_base_png<3>(const Base<3>&, const RoughnessReport<3>&, const std::string&);

}  // namespace dem
