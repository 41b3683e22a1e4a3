#pragma once
/** @file
 * @brief Packing density and compactness of a layer, and the equivalent
 *  void of a packing density (paper section II.B and Eq. 11).
 */
#include <cstddef>

#include "core/geometry/dim_traits.hpp"
#include "core/geometry/periodic_box.hpp"

namespace dem {

/** @brief Packing density \f$\eta\f$ of a layer of `n` particles of diameter `d`:
 *  particle volume over the volume of a slab of thickness `d` over the base
 *  (3D: \f$N\pi d^2/(6LW)\f$; 2D, area fraction: \f$N\pi d/(4L)\f$). */
template <int Dim>
double packing_density(std::size_t n, double d, const PeriodicBox<Dim>& box) {
  return static_cast<double>(n) * DimTraits<Dim>::particle_volume(d) /
         (d * box.lateral_measure());
}

/** @brief Compactness `c`: projected area (3D) or length (2D) of the particles
 *  over that of the base; \f$\eta = \frac{2}{3}c\f$ in 3D, \f$\frac{\pi}{4}c\f$ in 2D. */
template <int Dim>
double compactness(std::size_t n, double d, const PeriodicBox<Dim>& box) {
  return static_cast<double>(n) * DimTraits<Dim>::particle_shadow(d) / box.lateral_measure();
}

/** @brief Equivalent void of a layer of packing density `eta` assuming a
 *  regular triangulation, Eq. (11): \f$A_j = \pi d^2/(12\eta_j)\f$ in 3D (two
 *  triangles per particle), \f$L_j = \pi d/(4\eta_j)\f$ in 2D (one gap each). */
template <int Dim>
double equivalent_void(double eta, double d) {
  constexpr double voids_per_particle = Dim - 1;
  return DimTraits<Dim>::particle_volume(d) / (d * voids_per_particle * eta);
}

}  // namespace dem
