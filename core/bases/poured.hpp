#pragma once
/** @file
 * @brief Poured and trimmed random bases (Sets 1-6 and 10): particles poured
 *  with the DEM engine onto a wall at y = -H_b, the ones reaching above
 *  y = 0 removed, the rest fixed.
 */
#include <functional>
#include <string>
#include <vector>

#include "core/geometry/base.hpp"

namespace dem {

/** @brief Progress of a long generation (the pour: up to a minute), a line
 *  of text each time; empty: none. */
using BaseProgress = std::function<void(const std::string&)>;

/** @brief The trimming rule of a poured base (`--trim`): a particle is
 *  removed when its `top` lies above y = 0 (the measured H_b never exceeds
 *  the requested one), or when its `centre` does (the top layer keeps the
 *  particles half above y = 0; H_b as measured up to d/2 more). */
enum class Trim { top, centre };

/** @brief The pour's contact parameters and its trimming rule (`--pour-mu`,
 *  `--pour-e`, `--trim`; defaults the paper's contact parameters, section
 *  II.A, and the top rule). A frictionless or elastic pour packs denser
 *  and more ordered. */
struct PourOptions {
  double mu = 0.5;  ///< friction of the pour's contacts (particle-particle and with the wall)
  double e = 0.5;   ///< restitution of the pour's contacts, (0, 1]
  Trim trim = Trim::top;
};

/** @brief "top" or "centre" (the `--trim` names). */
const char* trim_name(Trim t);

/** @brief A poured base and how the pour went. */
template <int Dim>
struct PouredBase {
  Base<Dim> base;
  std::string method;
  std::vector<std::string> notes;
  std::size_t n_poured = 0;   ///< particles poured before trimming
  double settle_time = 0.0;   ///< simulated time to rest, s
  bool at_rest = false;
};

/** @brief Pours spheres (3D) or discs (2D) of diameter `d` onto a flat wall at
 *  `y = -hb` in the periodic box `box`, and trims them.
 *
 *  Enough particles for a packing of 0.6 up to `hb + 1.5 d` are inserted at
 *  random (no overlap) above the wall and settled under gravity normal to
 *  the wall with the paper's contact law (E = 5 GPa, nu = 0.35, rho = 2500
 *  kg/m^3; e and mu of `pour`, the paper's 0.5 and 0.5 by default), time step 1e-5 s scaled by d / 5 mm (the
 *  paper's fraction of the Rayleigh time at every size), until the kinetic
 *  energy per particle is below 1e-5 m g d (a mean speed of ~1 mm/s) or 2 s have passed. Trimming rule
 *  (Trim): by default a particle is removed when its *top* is above y = 0 (so the measured H_b,
 *  the height of the bounding box of the kept particles, never exceeds the
 *  requested one; with the centre rule it would, by up to d/2).
 *  @throws InputError for hb < d or a box smaller than a particle;
 *  SimulationError if the pour blows up. */
template <int Dim>
PouredBase<Dim> poured_base(double d, double hb, typename DimTraits<Dim>::Lateral box,
                            unsigned seed, const PourOptions& pour = {}, const BaseProgress& progress = {});

extern template PouredBase<2> poured_base<2>(double, double, DimTraits<2>::Lateral, unsigned, const PourOptions&,
                                             const BaseProgress&);
extern template PouredBase<3> poured_base<3>(double, double, DimTraits<3>::Lateral, unsigned, const PourOptions&,
                                             const BaseProgress&);

}  // namespace dem
