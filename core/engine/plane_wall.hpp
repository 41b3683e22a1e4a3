#pragma once
/** @file
 * @brief A flat plane wall: the substrate under a base, or the whole base
 *  (the paper's Set 9). Infinite radius and mass, same contact law.
 */
namespace dem {

/** @brief The plane `x[axis] = position`; particles lie on the side of
 *  `+normal_sign` (1: above the wall). `species` selects the pair
 *  properties of its contacts. */
struct PlaneWall {
  int axis = 1;
  double position = 0.0;
  int normal_sign = 1;
  int species = 0;
};

}  // namespace dem
