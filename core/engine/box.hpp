#pragma once
/** @file
 * @brief SimulationBox<Dim>: which axes are periodic and their lengths.
 */
#include <array>
#include <cmath>

#include "core/geometry/dim_traits.hpp"
#include "core/geometry/periodic_box.hpp"

namespace dem {

/** @brief The simulation box. A chute box is periodic along x (and z) and
 *  open along y; tests may make every axis periodic. Periodic axis `a`
 *  spans `[lower[a], lower[a] + length[a])`. */
template <int Dim>
struct SimulationBox {
  using Vec = typename DimTraits<Dim>::Vec;
  Vec lower = Vec::Zero();
  Vec length = Vec::Ones();
  std::array<bool, Dim> periodic{};

  /** Wraps periodic coordinates of `x` into the box. */
  void wrap(Vec& x) const {
    for (int a = 0; a < Dim; ++a)
      if (periodic[a]) x[a] = lower[a] + PeriodicBox<Dim>::wrap(x[a] - lower[a], length[a]);
  }

  /** The axes from the slowest to the fastest of the engine's spatial
   *  orders (the particles' sort, the list's cells): the open axes first,
   *  then the periodic ones, the first fastest. In a chute (x, z periodic,
   *  y up) that is y, z, x: horizontal layers, so that ranges of particles
   *  or cells in that order (the threads' shares) meet across one layer,
   *  the smallest section of the box, not across the periodic z in two
   *  places, as a z-slowest order would have them. */
  std::array<int, Dim> slowest_first() const {
    std::array<int, Dim> order{};
    int k = 0;
    for (int a = 0; a < Dim; ++a)
      if (!periodic[a]) order[k++] = a;
    for (int a = Dim - 1; a >= 0; --a)
      if (periodic[a]) order[k++] = a;
    return order;
  }

  /** A chute box: periodic along the lateral axes, open along y. */
  static SimulationBox chute(const Vec& lengths) {
    SimulationBox b;
    b.length = lengths;
    for (int k = 0; k < DimTraits<Dim>::n_lateral; ++k) b.periodic[DimTraits<Dim>::lateral_axes[k]] = true;
    return b;
  }
  /** The chute box over a base's periodic box (`PeriodicBox`: the lateral
   *  lengths); the open vertical axis gets length 1 (unused). */
  static SimulationBox chute(const PeriodicBox<Dim>& lateral) {
    Vec lengths = Vec::Ones();
    for (int k = 0; k < DimTraits<Dim>::n_lateral; ++k)
      lengths[DimTraits<Dim>::lateral_axes[k]] = lateral.length[k];
    return chute(lengths);
  }
};

}  // namespace dem
