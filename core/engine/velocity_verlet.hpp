#pragma once
/** @file
 * @brief Velocity-Verlet time integration with rotation.
 */
#include "core/engine/particles.hpp"

namespace dem {

/** @brief Velocity Verlet for translation and rotation (spheres and discs
 *  need no orientation). Fixed particles have zero inverse mass and inertia
 *  and are skipped. */
template <int Dim>
struct VelocityVerlet {
  /** @brief Half kick and drift: \f$v \mathrel{+}= \frac{\Delta t}{2} F/m\f$,
   *  \f$x \mathrel{+}= \Delta t\, v\f$ (and \f$\omega\f$).
   *  @return the largest squared speed after the kick; NaN or infinity when
   *  a velocity or position is not finite. */
  static double kick_drift(Particles<Dim>& p, double dt);
  /** @brief Second half kick with the new forces. */
  static void kick(Particles<Dim>& p, double dt);
};

extern template struct VelocityVerlet<2>;
extern template struct VelocityVerlet<3>;

}  // namespace dem
