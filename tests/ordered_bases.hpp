#pragma once
/** @file
 * @brief Test helpers: an ordered layer of a given spacing and a random layer,
 *  the same call in both dimensions.
 */
#include <cmath>
#include <random>

#include "core/bases/lattice.hpp"

namespace dem::testing {

/** A regular layer (hexagonal in 3D, a line in 2D) of centre distance
 *  `spacing`, centroids at `height`, about `n` particles along each axis. */
template <int Dim>
Base<Dim> regular_layer(double d, double spacing, int n, double height = 0.0) {
  if constexpr (Dim == 2) {
    return disc_line(d, spacing, n, 0.0, height);
  } else {
    return hexagonal_layer(d, spacing, 2 * ((n + 1) / 2), n, HexOrientation::streamwise,
                           {0.0, 0.0}, height);
  }
}

/** `n` particles at uniform random lateral positions in a box of lateral
 *  size `length` (each side), heights uniform in [0, thickness). */
template <int Dim>
Base<Dim> random_layer(double d, int n, double length, double thickness, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Base<Dim> base;
  base.origin = "random test layer";
  base.box.length.setConstant(length);
  for (int i = 0; i < n; ++i) {
    BaseParticle<Dim> p;
    for (int a = 0; a < Dim; ++a) p.centre[a] = u(rng) * length;
    p.centre[DimTraits<Dim>::vertical_axis] = u(rng) * thickness;
    p.diameter = d;
    base.particles.push_back(p);
  }
  return base;
}

}  // namespace dem::testing
