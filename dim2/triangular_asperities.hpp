#pragma once
/** @file
 * @brief R_a of a 2D base of triangular asperities (the paper's Fig. 17b,
 *  section IV.D, which names it and leaves it): void length, most stable
 *  and critical lengths from the teeth's height and spacing. Derivation in
 *  docs/definitions.md; all lengths in units of the tooth width `b` (the
 *  `d` of a base of discs).
 */
#include <string>

namespace dem::dim2 {

/** @brief A periodic row of identical isosceles teeth on the flat plane. */
struct TriangularAsperities {
  double phi = 1.0;    ///< Phi = d_p / b, flow-disc diameter over tooth width
  double delta = 0.5;  ///< tooth height h = delta b (flank angle atan(2 delta))
  double eps = 0.0;    ///< apex spacing L_ij = (1 + eps) b: eps b of flat floor between teeth
};

/** @brief Its roughness by the paper's procedure (Eq. 4, 7, 9) with the
 *  void length `L_ij` (apex to apex), the most stable length `L_m = d_p`
 *  (the disc's centre level with two point apexes, the `d -> 0` limit of
 *  `(1 + Phi) d`) and the local roughness `sin gamma_max` (Eq. 4's reading
 *  by Dippel et al.): `min(L, L_flank) / L_m`, where beyond
 *  `L_flank = d_p sin(alpha)` the disc rests on the flanks, its contact
 *  normal at the flank angle alpha. */
struct AsperityRoughness {
  double flank_angle_deg = 0.0;  ///< alpha, from the horizontal
  double l_m = 0.0;              ///< most stable length, d_p (in b)
  double l_flank = 0.0;          ///< apex spacing from which the disc rests on the flanks
  double l_cr = 0.0;             ///< critical length: the resting disc touches the floor
  double l_ij = 0.0;             ///< the base's apex spacing
  bool apex_contact = true;      ///< at l_ij the disc rests on the apexes (else on the flanks)
  bool critical_on_apexes = false;  ///< l_cr is reached while the disc rests on the apexes
  double r_ai = 0.0;             ///< local roughness at l_ij, before the cap
  double cap = 0.0;              ///< local roughness at l_cr (Eq. 7b's cap)
  double w = 1.0;                ///< weight min(l_cr / l_ij, 1) (Eq. 7a)
  double ra = 0.0;               ///< w min(r_ai, cap), folded on the smooth floor (Eq. 9)
};

/** @throws InputError for Phi <= 0, delta <= 0 or eps < 0. */
AsperityRoughness triangular_asperity_roughness(const TriangularAsperities& t);

}  // namespace dem::dim2
