#pragma once
/** @file
 * @brief Design for a target: the regular base that reaches a wanted R_a at a
 *  given Phi, or the roughest one ("optimal").
 */
#include <optional>
#include <string>

#include "core/bases/generate.hpp"

namespace dem {

/** @brief The outcome of a design. */
template <int Dim>
struct Design {
  GeneratedBase<Dim> base;
  RoughnessReport<Dim> report;
  std::optional<double> target;  ///< wanted R_a; empty: the largest ("optimal")
  bool reached = false;          ///< |R_a - target| <= tolerance (always, for optimal)
  double tolerance = 0.02;
  double largest = 0.0;          ///< the largest R_a of the families at this Phi
  double smallest = 0.0;         ///< the smallest (widest spacing tried)
  int evaluations = 0;           ///< bases generated and measured
  std::string message;           ///< what was chosen, or why the target is out of reach
};

/** @brief Chooses the generator and its parameter for a target R_a.
 *
 *  Two families of regular bases, whose R_a is a smooth function of one
 *  spacing (random bases reach the same means with scattered voids):
 *  - one regular layer (hexagonal in 3D, a line in 2D) on the flat plane,
 *    spacing eps from 0 (dense) through the optimal one (Eq. 10, the
 *    family's maximum) to wide spacings (R_a -> 0 as the plane shows);
 *  - a regular layer resting on a dense layer (`--layers 2`), spacing from the
 *    optimal one (the largest R_a of all, Fig. 10) to wide (R_a -> the dense
 *    layer's).
 *  The family and branch that contain the target are searched by bisection
 *  on eps, each candidate generated and measured; the closest is returned.
 *  `request` gives Phi, d, the box and the orientation; its type is ignored.
 *  @throws InputError for a target <= 0. */
template <int Dim>
Design<Dim> design_base(const BaseRequest& request, std::optional<double> target,
                        const SlipThresholds& thresholds);

extern template Design<2> design_base<2>(const BaseRequest&, std::optional<double>, const SlipThresholds&);
extern template Design<3> design_base<3>(const BaseRequest&, std::optional<double>, const SlipThresholds&);

}  // namespace dem
