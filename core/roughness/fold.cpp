#include "core/roughness/fold.hpp"

namespace dem {

std::vector<double> fold_layers(const std::vector<LayerMean>& bottom_first, Substrate substrate) {
  std::vector<double> after;
  after.reserve(bottom_first.size());
  double r = 0.0;  // the flat plane, layer 1: R = 0, w = 1
  if (substrate == Substrate::repeat && !bottom_first.empty()) r = bottom_first.front().roughness;
  for (const LayerMean& layer : bottom_first) {
    r = layer.weight * layer.roughness + (1.0 - layer.weight) * r;
    after.push_back(r);
  }
  return after;
}

}  // namespace dem
