#pragma once
/** @file
 * @brief Random layers of spheres with coplanar centroids (Set 7, Fig. 2d-f)
 *  at a packing density eta, and random layers in the pockets of a dense
 *  layer (Set 7, two layers).
 */
#include <functional>
#include <string>
#include <vector>

#include "core/geometry/base.hpp"

namespace dem {

/** @brief Lateral centres of a random hard-disc layer and how it was made. */
struct RandomLayer {
  std::vector<DimTraits<3>::Lateral> centres;
  DimTraits<3>::Lateral box = DimTraits<3>::Lateral::Zero();
  bool box_adjusted = false;  ///< the box was made commensurate with a lattice
  double eta = 0.0;           ///< achieved packing density, N (pi d^3/6) / (L W d)
  double psi6 = 0.0;          ///< global hexatic order |psi_6| (six nearest neighbours)
  double psi6_local = 0.0;    ///< mean local |psi_6|
  std::string method;         ///< "random sequential addition" or "lattice with vacancies"
  long mc_sweeps = 0;         ///< hard-disc Monte Carlo sweeps applied
  double acceptance = 0.0;    ///< acceptance of the last sweeps
};

/** @brief A random layer of non-overlapping spheres of diameter `d` with
 *  coplanar centroids at packing density `eta` (\f$\eta = \frac23 c\f$).
 *
 *  N = round(6 eta L W / (pi d^2)) discs are placed by random sequential
 *  addition when the compactness c = 1.5 eta is at most 0.45 (below RSA's
 *  jamming at 0.547), else on a triangular lattice fitted to the box (or, if
 *  none holds N sites with spacing >= d, a close-packed lattice in a box made
 *  commensurate with it) with random vacancies. Either start is then
 *  randomised by `sweeps` sweeps of hard-disc Monte Carlo (moves never
 *  create an overlap; the step adapts to ~40 % acceptance), so the layer is
 *  as disordered as hard discs at that density are: liquid below c ~ 0.70,
 *  ordered above. The result reports the achieved eta and psi_6.
 *  `progress`, if set, gets a line after each sweep (the sweep, the
 *  acceptance and the time left at the pace so far).
 *  @throws InputError for eta <= 0 or above close packing (0.6046), a box
 *  smaller than a particle, or fewer than one particle. */
RandomLayer random_layer(double d, double eta, DimTraits<3>::Lateral box, unsigned seed,
                         long sweeps = 2000, const std::function<void(const std::string&)>& progress = {});

/** @brief Lateral positions of `n` particles chosen at random among the
 *  pockets (both kinds) of a dense hexagonal layer `lower` of diameter `d`,
 *  no two closer than `d` (random sequential addition over the pockets).
 *  @throws InputError when the pockets cannot take `n` such particles. */
std::vector<DimTraits<3>::Lateral> random_pockets(const Base<3>& lower, double d, std::size_t n,
                                                  unsigned seed);

}  // namespace dem
