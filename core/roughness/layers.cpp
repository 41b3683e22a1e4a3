#include "core/roughness/layers.hpp"

#include <algorithm>
#include <map>
#include <numeric>

#include "core/common/errors.hpp"

namespace dem {

template <int Dim>
std::vector<int> assign_layers(const Base<Dim>& base, double d, double tolerance, int& n_layers) {
  const std::size_t n = base.n_particles();
  std::vector<int> layer(n, -1);
  n_layers = 0;
  if (n == 0) return layer;
  if (base.has_labels()) {
    std::map<int, int> rank;
    for (const auto& p : base.particles) rank.emplace(p.label, 0);
    for (auto& [label, r] : rank) r = n_layers++;
    for (std::size_t i = 0; i < n; ++i) layer[i] = rank.at(base.particles[i].label);
    return layer;
  }
  if (!(tolerance > 0.0)) throw InputError("--layer-tolerance must be positive");
  constexpr int y = DimTraits<Dim>::vertical_axis;
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const double ya = base.particles[a].centre[y];
    const double yb = base.particles[b].centre[y];
    return ya < yb || (ya == yb && a < b);
  });
  double floor = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const double h = base.particles[order[k]].centre[y];
    if (k == 0 || h - floor >= tolerance * d) {
      floor = h;
      ++n_layers;
    }
    layer[order[k]] = n_layers - 1;
  }
  return layer;
}

template std::vector<int> assign_layers<2>(const Base<2>&, double, double, int&);
template std::vector<int> assign_layers<3>(const Base<3>&, double, double, int&);

}  // namespace dem
