#pragma once
/** @file
 * @brief Base<Dim>: the fixed particles of a bumpy base and its periodic box.
 */
#include <algorithm>
#include <array>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry/dim_traits.hpp"
#include "core/geometry/periodic_box.hpp"
#include "core/geometry/critical_model.hpp"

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
 *  lateral axes, on a flat plane (the paper's layer 1), always present. */
template <int Dim>
struct Base {
  std::vector<BaseParticle<Dim>> particles;
  PeriodicBox<Dim> box;
  /// Where the base came from (file name or generator), for reports.
  std::string origin;
  /// Height y of the flat plane under the particles, when given (`# wall`
  /// in a base file). The flat base (Set 9) is this plane and no particle;
  /// the arcs of Fig. 17a are discs cut by it.
  std::optional<double> wall;
  /// The critical-void model the base is built for (`# critical` in a base
  /// file): the staggered layers and arcs of section IV.D (Eqs. 14-15) have
  /// their own L_cr; absent means the standard one (Eq. 6). Every R_a of
  /// this base (base report, chute summary, restart) is computed with it
  /// unless the user names another (`roughness --critical`).
  std::optional<CriticalModel> critical;
  /// Lateral axes (x, z) along which the file the base came from is not
  /// periodic: R_a leaves out the voids that span the box's edge there.
  std::array<bool, DimTraits<Dim>::n_lateral> bounded{};

  /** @brief The flat plane's height: the given one, else the bottom of the
   *  lowest particle (a poured base rests on it); 0 for an empty base. */
  double wall_height() const {
    if (wall) return *wall;
    double lo = particles.empty() ? 0.0 : std::numeric_limits<double>::infinity();
    for (const auto& p : particles)
      lo = std::min(lo, p.centre[DimTraits<Dim>::vertical_axis] - p.diameter / 2.0);
    return lo;
  }
  /** @brief The top of the base: the highest particle top, else the wall. */
  double top_height() const {
    if (particles.empty()) return wall_height();
    double hi = -std::numeric_limits<double>::infinity();
    for (const auto& p : particles)
      hi = std::max(hi, p.centre[DimTraits<Dim>::vertical_axis] + p.diameter / 2.0);
    return hi;
  }
  /** @brief H_b: the height of the bounding box of the particles (paper
   *  II.B) above the flat plane (arcs: the discs' part above it, delta*d);
   *  0 for the flat plane. */
  double thickness() const {
    if (particles.empty()) return 0.0;
    double lo = std::numeric_limits<double>::infinity();
    for (const auto& p : particles)
      lo = std::min(lo, p.centre[DimTraits<Dim>::vertical_axis] - p.diameter / 2.0);
    return top_height() - (wall ? std::max(lo, *wall) : lo);
  }

  std::size_t n_particles() const { return particles.size(); }
  bool has_labels() const {
    return !particles.empty() && particles.front().label != BaseParticle<Dim>::no_label;
  }
};

}  // namespace dem
