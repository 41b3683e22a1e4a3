#pragma once
/** @file
 * @brief Local bond-orientational order of the flow particles: \f$|\psi_6|\f$
 *  in 2D, Steinhardt's \f$q_6\f$ in 3D (a primary template, one explicit
 *  specialisation per dimension: the two differ in kind).
 */
#include <vector>

#include "core/engine/simulation.hpp"

namespace dem {

/** @brief Order parameter of every particle of species `species` that is
 *  not fixed (others get 0), over its neighbours of that species closer
 *  than `cutoff` (centre distance, periodic images included).
 *  2D: \f$|\psi_6| = |\frac{1}{n}\sum_j e^{6i\theta_{ij}}|\f$ (1 in a
 *  hexagonal crystal, small in a liquid). 3D: \f$q_6 = \sqrt{\frac{4\pi}{13}
 *  \sum_m |\bar q_{6m}|^2}\f$, \f$\bar q_{6m} = \frac{1}{n}\sum_j Y_{6m}(\hat r_{ij})\f$
 *  (0.575 fcc, 0.485 hcp, about 0.3-0.4 in a dense liquid). Particles with
 *  fewer than two neighbours get 0. */
template <int Dim>
std::vector<double> local_order(const Simulation<Dim>& sim, int species, double cutoff);

template <>
std::vector<double> local_order<2>(const Simulation<2>& sim, int species, double cutoff);
template <>
std::vector<double> local_order<3>(const Simulation<3>& sim, int species, double cutoff);

/** @brief Name of the order parameter of a dimension ("psi6", "q6"). */
constexpr const char* order_parameter_name(int dim) { return dim == 2 ? "psi6" : "q6"; }

}  // namespace dem
