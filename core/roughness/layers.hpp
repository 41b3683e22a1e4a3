#pragma once
/** @file
 * @brief Assignment of base particles to layers (roughness notes §4).
 */
#include <vector>

#include "core/geometry/base.hpp"

namespace dem {

/** @brief Layer of every particle, 0 = lowest particle layer (the paper's
 *  layer 2; the flat plane, layer 1, is implicit).
 *
 * Rule: explicit labels, when the base has them, win; they are ordinal, the
 * lowest label being the lowest layer. Otherwise, particles are taken by
 * increasing centroid height y: the lowest unassigned particle opens a layer
 * and every particle whose centroid lies less than `tolerance * d` above it
 * joins; repeat upward. Exact on ordered bases whose layers are more than
 * `tolerance * d` apart (a particle in the pocket of a close-packed layer is
 * 0.816 d (3D) or 0.866 d (2D) above it). Ties in height are broken by the
 * particle index, so the result does not depend on their order.
 *
 * @param[in] base the base
 * @param[in] d the base particle diameter
 * @param[in] tolerance layer thickness criterion, in units of d (> 0)
 * @param[out] n_layers number of particle layers */
template <int Dim>
std::vector<int> assign_layers(const Base<Dim>& base, double d, double tolerance, int& n_layers);

extern template std::vector<int> assign_layers<2>(const Base<2>&, double, double, int&);
extern template std::vector<int> assign_layers<3>(const Base<3>&, double, double, int&);

}  // namespace dem
