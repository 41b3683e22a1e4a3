#include "core/roughness/layers.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>

#include "core/common/errors.hpp"

namespace dem {

namespace {

/// assign_layers() by its definition: the heights sorted, each particle
/// opening a layer when it lies `step` or more above the layer's floor (for
/// heights that do not bin: not finite, or spanning more bins than particles).
template <int Dim>
std::vector<int> assign_layers_sorted(const Base<Dim>& base, double step, int& n_layers) {
  constexpr int y = DimTraits<Dim>::vertical_axis;
  const std::size_t n = base.n_particles();
  std::vector<int> layer(n, -1);
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const double ya = base.particles[a].centre[y];
    const double yb = base.particles[b].centre[y];
    return ya < yb || (ya == yb && a < b);
  });
  double floor = 0.0;
  n_layers = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double h = base.particles[order[k]].centre[y];
    if (k == 0 || h - floor >= step) {
      floor = h;
      ++n_layers;
    }
    layer[order[k]] = n_layers - 1;
  }
  return layer;
}

}  // namespace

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
  const double step = tolerance * d;
  const auto [lo, hi] = std::minmax_element(base.particles.begin(), base.particles.end(),
                                            [](const auto& a, const auto& b) { return a.centre[y] < b.centre[y]; });
  const double h_min = lo->centre[y], span = hi->centre[y] - h_min;
  if (!std::isfinite(span) || span / step > static_cast<double>(n)) return assign_layers_sorted(base, step, n_layers);
  // The layers' floors without sorting: the particles binned by height (bins
  // `step` high), each floor the lowest height at least `step` above the one
  // before, found among the bins from the one below that level up.
  const std::size_t n_bins = static_cast<std::size_t>(span / step) + 1;
  auto bin_of = [&](double h) { return std::min(n_bins - 1, static_cast<std::size_t>((h - h_min) / step)); };
  std::vector<std::size_t> start(n_bins + 1, 0);
  for (const auto& p : base.particles) ++start[bin_of(p.centre[y]) + 1];
  std::partial_sum(start.begin(), start.end(), start.begin());
  std::vector<double> height(n);
  {
    std::vector<std::size_t> fill(start.begin(), start.end() - 1);
    for (const auto& p : base.particles) height[fill[bin_of(p.centre[y])]++] = p.centre[y];
  }
  std::vector<double> floors{h_min};
  for (;;) {
    const double f = floors.back();
    double next = std::numeric_limits<double>::infinity();
    const std::size_t first = bin_of(f + step);
    for (std::size_t b = first > 0 ? first - 1 : 0; b < n_bins && next == std::numeric_limits<double>::infinity(); ++b)
      for (std::size_t k = start[b]; k < start[b + 1]; ++k)
        if (height[k] - f >= step) next = std::min(next, height[k]);
    if (next == std::numeric_limits<double>::infinity()) break;
    floors.push_back(next);
  }
  n_layers = static_cast<int>(floors.size());
  const long n_l = static_cast<long>(n);
#pragma omp parallel for schedule(static) if (n > 50000)
  for (long i = 0; i < n_l; ++i)
    layer[i] = static_cast<int>(std::upper_bound(floors.begin(), floors.end(), base.particles[i].centre[y]) -
                                floors.begin()) - 1;
  return layer;
}

template std::vector<int> assign_layers<2>(const Base<2>&, double, double, int&);
template std::vector<int> assign_layers<3>(const Base<3>&, double, double, int&);

}  // namespace dem
