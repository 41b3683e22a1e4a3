#pragma once
/** @file
 * @brief Single impacts: the restitution and the duration that a contact
 *  table gives two particles, or a particle and a fixed one, at a normal
 *  speed. What a law's damping does measured, not assumed: the restitution
 *  of the paper's printed damping (`--damping paper-literal`) depends on
 *  the speed, and the chute reports it.
 */
#include "core/engine/material.hpp"
#include "core/engine/simulation.hpp"

namespace dem {

/** @brief What one head-on impact gave. */
struct ImpactResult {
  double restitution = 0.0;  ///< separation speed / approach speed (0: they stayed together)
  double duration = 0.0;     ///< time in contact, s
  /// False when the particles were still in contact `max_steps` after they
  /// met, their relative speed below 1e-6 v: an overdamped contact, which
  /// never parts (restitution 0).
  bool parted = true;
};

/** @brief A particle of species `a`, diameter `d_a`, meets a particle of
 *  species `b`, diameter `d_b`, head-on at relative normal speed `v`
 *  (without gravity, from a gap of 2 % of d_a), stepped at `dt`; `fixed_b`
 *  holds the second one (infinite mass, as the chute's base).
 *  @throws SimulationError when they neither part nor come to rest together
 *  within a million steps. */
template <int Dim>
ImpactResult head_on_impact(const InteractionTable& table, int a, double d_a, int b, double d_b, bool fixed_b,
                            double v, double dt);

extern template ImpactResult head_on_impact<2>(const InteractionTable&, int, double, int, double, bool, double, double);
extern template ImpactResult head_on_impact<3>(const InteractionTable&, int, double, int, double, bool, double, double);

}  // namespace dem
