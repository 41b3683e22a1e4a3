#pragma once
/** @file
 * @brief Multi-layer composition of the roughness (paper Eq. 8-9).
 */
#include <vector>

#include "core/roughness/convention.hpp"

namespace dem {

/** @brief A layer's mean roughness R_aj (Eq. 8a) and mean weight w_j (Eq. 8b). */
struct LayerMean {
  double roughness = 0.0;
  double weight = 1.0;
};

/** @brief Eq. (9): fold the layers from the bottom up,
 *  \f$R \leftarrow w_j R_{aj} + (1-w_j) R\f$, starting from the substrate
 *  (`flat`: the flat plane, R = 0; `repeat`: the lowest layer's own R_aj,
 *  the fixed point of folding it onto copies of itself).
 *  @param[in] bottom_first particle layers, lowest first (not the flat plane)
 *  @return the base roughness after each layer (same size as the input). */
std::vector<double> fold_layers(const std::vector<LayerMean>& bottom_first, Substrate substrate);

}  // namespace dem
