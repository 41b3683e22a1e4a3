#pragma once
/** @file
 * @brief The dimension-specific geometry of voids: what a void is (a
 *  Delaunay triangle in 3D, a gap between neighbouring discs in 2D) and the
 *  closed forms of its reference sizes.
 *
 * Primary templates declared here; the explicit specialisations are defined
 * in dim2/ (Eq. 4, 6, 14-16) and dim3/ (Eq. 2-3, 5). "Void size" means an
 * area `A` in 3D and a centre-to-centre length `L` in 2D.
 */
#include <array>
#include <vector>

#include "core/geometry/dim_traits.hpp"
#include "core/geometry/periodic_box.hpp"
#include "core/roughness/convention.hpp"

namespace dem {

/** @brief The voids of one layer. A void has `Dim` vertices: 3 particles
 *  (a triangle) in 3D, 2 (a gap) in 2D, given as indices into the layer's
 *  centre list; each periodic void appears exactly once. */
template <int Dim>
struct VoidSet {
  std::vector<double> size;                    ///< A_i (3D) or L_i (2D), SI units
  std::vector<std::array<int, Dim>> vertices;  ///< particles spanning each void
  std::size_t n_voids() const { return size.size(); }
};

/** @brief How the 3D periodic Delaunay triangulation is computed (both are
 *  CGAL's and give the same voids; 2D ignores it).
 *  - `images`: plain Delaunay triangulation of the centres plus a strip of
 *    periodic images, each triangle kept once (fast, the default);
 *  - `periodic`: CGAL's Periodic_2_Delaunay_triangulation_2 (square domains
 *    only: the box is tiled to a square when L/W is a ratio of small
 *    integers, else refused). */
enum class Triangulation { images, periodic };

/** @brief Parses `images|periodic`. @throws InputError naming `option`. */
inline Triangulation parse_triangulation(std::string_view text, std::string_view option = "--triangulation") {
  if (text == "images") return Triangulation::images;
  if (text == "periodic") return Triangulation::periodic;
  throw InputError(std::string(option) + ": unknown method '" + std::string(text) +
                   "' (expected 'images' or 'periodic')");
}

/** @brief Voids of a layer from its centres projected on the base plane.
 *  @param[in] centres lateral coordinates, inside the box
 *  @param[in] box periodic lengths
 *  @param[in] method 3D triangulation method
 *  @throws InputError when the layer cannot be triangulated (3D, < 3 particles). */
template <int Dim>
VoidSet<Dim> find_voids(const std::vector<typename DimTraits<Dim>::Lateral>& centres,
                        const PeriodicBox<Dim>& box, Triangulation method = Triangulation::images);

/** @brief Size of the most stable void: `A_m` (Eq. 2b, or its geometric
 *  form, roughness notes §1) or `L_m = (1+Phi) d` (Eq. 4). */
template <int Dim>
double most_stable_void(double phi, double d, Convention c);

/** @brief Critical void size `A_cr` (Eq. 5) or `L_cr` (Eq. 6, 14, 15), each
 *  within its range of validity (roughness notes §3); below it the critical
 *  void is the most stable one.
 *  @throws InputError for a model or `delta` that does not apply. */
template <int Dim>
double critical_void(double phi, double d, Convention c, const CriticalModel& model);

/** @brief Local roughness from the void-size ratio `size / most_stable_void`:
 *  `sqrt` of the area ratio in the 3D geometric convention, the ratio itself
 *  otherwise (Eq. 1, 3, 4). */
template <int Dim>
double roughness_of_ratio(double size_ratio, Convention c);

/** @brief Size of the regular void of side `s`: equilateral triangle
 *  \f$\frac{\sqrt3}{4}s^2\f$ (3D), the length `s` itself (2D). A
 *  close-packed layer has `regular_void(d)`, an optimal one (section III.D)
 *  `critical_void`. */
template <int Dim>
double regular_void(double side);

/** @brief Inverse of regular_void: the side of a regular void of a size. */
template <int Dim>
double regular_void_side(double size);

/** @brief Height of a particle's centre above the centres of a close-packed
 *  layer it rests on, in one of its pockets: sqrt(2/3) d (3D), sqrt(3)/2 d (2D). */
template <int Dim>
double pocket_height(double d);

template <> VoidSet<2> find_voids<2>(const std::vector<DimTraits<2>::Lateral>&, const PeriodicBox<2>&, Triangulation);
template <> VoidSet<3> find_voids<3>(const std::vector<DimTraits<3>::Lateral>&, const PeriodicBox<3>&, Triangulation);
template <> double most_stable_void<2>(double, double, Convention);
template <> double most_stable_void<3>(double, double, Convention);
template <> double critical_void<2>(double, double, Convention, const CriticalModel&);
template <> double critical_void<3>(double, double, Convention, const CriticalModel&);
template <> double roughness_of_ratio<2>(double, Convention);
template <> double roughness_of_ratio<3>(double, Convention);
template <> double regular_void<2>(double);
template <> double regular_void<3>(double);
template <> double regular_void_side<2>(double);
template <> double regular_void_side<3>(double);
template <> double pocket_height<2>(double);
template <> double pocket_height<3>(double);

}  // namespace dem
