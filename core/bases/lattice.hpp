#pragma once
/** @file
 * @brief Ordered bases: hexagonal layers (3D, Fig. 2g-i), lines and staggered
 *  rows of discs (2D, Fig. 2j-l, Fig. 18c), and the built-in example bases.
 */
#include <vector>

#include "core/geometry/base.hpp"

namespace dem {

/** @brief Orientation of a hexagonal layer with respect to the flow (x):
 *  `streamwise` (Fig. 2g, POB1): triangle edges at 30 and 90 deg to x, rows
 *  along z; `spanwise` (Fig. 2h, POB2): edges at 0 and 60 deg, rows along x. */
enum class HexOrientation { streamwise, spanwise };

/** @brief A hexagonal (equilateral-triangle) layer of spheres with coplanar
 *  centroids.
 *  @param[in] d particle diameter
 *  @param[in] side lattice spacing (centre distance), >= d
 *  @param[in] n_rows number of rows (even, so that the layer is periodic)
 *  @param[in] n_per_row particles per row
 *  @param[in] o orientation
 *  @param[in] origin lateral position (x, z) of the first particle
 *  @param[in] height centroid height y
 *  The box is set to the lattice period: streamwise `L = n_rows side sqrt(3)/2`,
 *  `W = n_per_row side`; spanwise the other way round.
 *  @throws InputError on an odd row count, a side below d, or empty counts. */
Base<3> hexagonal_layer(double d, double side, int n_rows, int n_per_row, HexOrientation o,
                        DimTraits<3>::Lateral origin, double height);

/** @brief A line of `n` discs of diameter `d` at centre distance `spacing`
 *  (spacing `eps = spacing/d - 1`), first centre at `x0`, centres at height
 *  `height`; box length `n * spacing`. */
Base<2> disc_line(double d, double spacing, int n, double x0, double height);

/** @brief Two staggered rows of `n` discs each, thickness `delta*d` (Fig. 18c):
 *  the upper row rests on the lower one, spacing from Eq. (16). Labels 0
 *  (lower row) and 1 (upper row). */
Base<2> staggered_rows(double d, double delta, int n);

/** @brief A staggered double layer of thickness `delta*d` (the 3D form of
 *  Fig. 18c): two hexagonal planes of `n_rows` rows of `n_per_row` spheres
 *  at the spacing of dim3::staggered_spacing, the upper plane's spheres in
 *  the lower plane's holes, each touching three. Labels 0 (lower) and 1
 *  (upper); lower centroids at `d/2`. Box as hexagonal_layer. */
Base<3> staggered_planes(double d, double delta, int n_rows, int n_per_row, HexOrientation o);

/** @brief How well a triangular lattice fits a box (see fitted_triangular_layer). */
struct LatticeFit {
  int n_rows = 0, n_per_row = 0;
  /// |area per particle / wanted - 1| + 0.01 * distortion; infinity: none fits.
  double score = 0.0;
};

/** @brief The best triangular lattice of `area_per_particle` in `box`. */
LatticeFit fit_triangular_lattice(double d, double area_per_particle, DimTraits<3>::Lateral box,
                                  HexOrientation o);

/** @brief A triangular layer fitted to a given box: `n_rows` (even) rows of
 *  `n_per_row` particles whose spacings (L / n_rows across the rows, W /
 *  n_per_row along them) give an area per particle as close as possible to
 *  `area_per_particle` while the lattice stays within 15 % of equilateral and
 *  no two centres are closer than `d`. Used where a second lattice must share
 *  the box of a first one (an optimal layer on a dense layer).
 *  @throws InputError when no such lattice fits. */
Base<3> fitted_triangular_layer(double d, double area_per_particle, DimTraits<3>::Lateral box,
                                HexOrientation o, DimTraits<3>::Lateral origin, double height);

/** @brief Appends particles of diameter `d` at the given lateral positions,
 *  each resting on the particles already in `base` (the highest contact
 *  height over the particles within `d` laterally, periodic images
 *  included), or on the wall when none is below it; `label` is their layer
 *  label. */
template <int Dim>
void add_resting(Base<Dim>& base, const std::vector<typename DimTraits<Dim>::Lateral>& positions,
                 double d, double wall, int label);

/** @brief Shifts the base (particles and wall) vertically so that its top is
 *  at `y = top` (the convention of the generators: top at y = 0). */
template <int Dim>
void set_top(Base<Dim>& base, double top);

/** @brief The built-in example base of each dimension, for a first run:
 *  3D, the two-layer optimal base of Fig. 10b (an optimal layer in the
 *  pockets of a close-packed stream-wise layer, optimal for Phi = 1,
 *  thickness 1.82d); 2D, its side view Fig. 10d (discs at spacing 2d in
 *  the pockets of a touching line, 1.87d). `d` = 5 mm. */
template <int Dim>
Base<Dim> example_base();

template <> Base<2> example_base<2>();
template <> Base<3> example_base<3>();

extern template void add_resting<2>(Base<2>&, const std::vector<DimTraits<2>::Lateral>&, double,
                                    double, int);
extern template void add_resting<3>(Base<3>&, const std::vector<DimTraits<3>::Lateral>&, double,
                                    double, int);
extern template void set_top<2>(Base<2>&, double);
extern template void set_top<3>(Base<3>&, double);

}  // namespace dem
