#pragma once
/** @file
 * @brief R_a of beads fixed on the wall of a rotating drum (the paper's
 *  Fig. 17d, section IV.D, which names it and leaves it): voids measured as
 *  arc lengths along the circle of the bead centres, most stable and
 *  critical arc lengths `l_m`, `l_cr` from the drum radius. Derivation in
 *  docs/definitions.md. The flat line of discs (Eq. 4, 6) is the limit of
 *  an infinite drum.
 */
#include <vector>

namespace dem::dim2 {

/** @brief Beads of diameter `d` touching the inside of a drum wall of
 *  radius `drum_radius`: their centres on the circle of radius
 *  `drum_radius - d/2` at the angles `angles` (rad). SI units. */
struct DrumBeads {
  double d = 0.0;
  double drum_radius = 0.0;
  std::vector<double> angles;
  double centre_radius() const { return drum_radius - d / 2.0; }
};

/** @brief Equally spaced beads whose neighbours' centres are `(1 + eps) d`
 *  apart (chord) as nearly as a whole number of beads allows (at least 3);
 *  the spacing reached is `DrumRoughness::eps_reached`.
 *  @throws InputError for a drum that cannot hold three beads. */
DrumBeads drum_ring(double d, double drum_radius, double eps);

/** @brief Most stable arc: the flow disc touching two beads with its centre
 *  on the circle of their centres, `l_m = rho 4 asin((1 + Phi) d / (4 rho))`,
 *  `rho` the centres' radius (`(1 + Phi) d` in a flat base).
 *  @throws InputError when the disc cannot fit so. */
double drum_most_stable_arc(double phi, double d, double drum_radius);

/** @brief Critical arc (Phi >= 1): the flow disc touching two beads and
 *  the drum wall, its centre at `R - d_p/2`:
 *  `cos(theta/2) = (rho^2 + rho_p^2 - ((1 + Phi) d/2)^2) / (2 rho rho_p)`,
 *  `l_cr = rho theta` (`2 sqrt(Phi) d` in a flat base); `l_m` for Phi < 1. */
double drum_critical_arc(double phi, double d, double drum_radius);

/** @brief The paper's procedure on the drum's one layer of beads over its
 *  smooth wall: `R_aij = min(l_i, l_cr) / l_m`, `w_i = min(l_cr / l_i, 1)`,
 *  means over the voids (Eq. 8), folded on the wall (`R = 0`, Eq. 9). */
struct DrumRoughness {
  double l_m = 0.0, l_cr = 0.0;  ///< m
  double arc_mean = 0.0;         ///< mean void arc, m
  double eps_reached = 0.0;      ///< mean chord between neighbours over d, minus 1
  std::size_t voids = 0;
  double ra_layer = 0.0;         ///< R_aj, mean of the capped local roughness
  double ra_std = 0.0;           ///< its standard deviation over the voids
  double w = 1.0;                ///< w_j, mean weight
  double ra = 0.0;               ///< w_j R_aj
};

/** @throws InputError for fewer than three beads, overlapping beads, or a
 *  flow disc that does not fit the drum. */
DrumRoughness drum_roughness(const DrumBeads& beads, double phi);

}  // namespace dem::dim2
