#pragma once
/** @file
 * @brief Base<Dim>: the fixed particles of a bumpy base and its periodic box.
 */
#include <string>
#include <vector>

#include "core/geometry/dim_traits.hpp"
#include "core/geometry/periodic_box.hpp"

namespace dem {

/** @brief A base particle: centre (SI units, y vertical), diameter and an
 *  optional layer label (ordinal, lowest label = lowest particle layer). */
template <int Dim>
struct BaseParticle {
  using Vec = typename DimTraits<Dim>::Vec;
  Vec centre = Vec::Zero();
  double diameter = 0.0;
  /// Explicit layer label from the input, or `no_label`.
  int label = no_label;
  static constexpr int no_label = -1;
};

/** @brief A base: particles of one diameter `d` in a box periodic along the
 *  lateral axes. The flat plane under the base (the paper's layer 1) is
 *  implicit and always present. */
template <int Dim>
struct Base {
  std::vector<BaseParticle<Dim>> particles;
  PeriodicBox<Dim> box;
  /// Where the base came from (file name or generator), for reports.
  std::string origin;

  std::size_t n_particles() const { return particles.size(); }
  bool has_labels() const {
    return !particles.empty() && particles.front().label != BaseParticle<Dim>::no_label;
  }
};

}  // namespace dem
