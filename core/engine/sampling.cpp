#include "core/engine/sampling.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <unordered_map>
#include <vector>

#include "core/common/errors.hpp"

namespace dem {

void InsertionSpec::validate() const {
  if (!(d > 0.0) || !std::isfinite(d)) throw InputError("insertion: diameter must be positive");
  if (!(y_max >= y_min) || !std::isfinite(y_min) || !std::isfinite(y_max))
    throw InputError("insertion: need y_min <= y_max (finite)");
  if (max_attempts < 1) throw InputError("insertion: max_attempts must be at least 1");
  if (!(gap >= 0.0)) throw InputError("insertion: gap must not be negative");
}

void SettleOptions::validate() const {
  if (!(g > 0.0)) throw InputError("settle: g must be positive");
  if (!(tolerance > 0.0)) throw InputError("settle: tolerance must be positive");
  if (!(max_time >= min_time) || min_time < 0.0)
    throw InputError("settle: need 0 <= min_time <= max_time");
  if (check_interval < 1) throw InputError("settle: check_interval must be at least 1");
}

namespace {

/// A uniform grid over the box (periodic axes wrap, the open axis is
/// clamped to the region searched) holding particle centres and radii.
template <int Dim>
class InsertionGrid {
 public:
  using Vec = typename DimTraits<Dim>::Vec;

  InsertionGrid(const SimulationBox<Dim>& box, double y_lo, double y_hi, double cell)
      : box_(box), y_lo_(y_lo) {
    for (int a = 0; a < Dim; ++a) {
      const double extent = box.periodic[a] ? box.length[a] : (a == 1 ? y_hi - y_lo : box.length[a]);
      n_[a] = std::max(1, static_cast<int>(std::floor(extent / cell)));
      cell_[a] = extent / n_[a];
      if (!box.periodic[a] && a != 1) lo_[a] = box.lower[a];
      else lo_[a] = box.periodic[a] ? box.lower[a] : y_lo_;
    }
  }

  void add(const Vec& x, double r) {
    cells_[key(coords(x))].push_back(static_cast<int>(x_.size()));
    x_.push_back(x);
    r_.push_back(r);
  }

  /// True when a particle of radius r at x overlaps one in the grid.
  bool overlaps(const Vec& x, double r, double gap) const {
    const std::array<int, Dim> c = coords(x);
    std::array<int, Dim> off{};
    off.fill(-1);
    while (true) {
      std::array<int, Dim> nb = c;
      bool inside = true;
      for (int a = 0; a < Dim; ++a) {
        nb[a] += off[a];
        if (box_.periodic[a]) nb[a] = (nb[a] + n_[a]) % n_[a];
        else if (nb[a] < 0 || nb[a] >= n_[a]) inside = false;
      }
      if (inside) {
        const auto it = cells_.find(key(nb));
        if (it != cells_.end())
          for (int k : it->second) {
            Vec dx = x - x_[k];
            for (int a = 0; a < Dim; ++a)
              if (box_.periodic[a]) dx[a] -= box_.length[a] * std::round(dx[a] / box_.length[a]);
            const double reach = r + r_[k] + gap;
            if (dx.squaredNorm() < reach * reach) return true;
          }
      }
      int a = 0;
      while (a < Dim && off[a] == 1) off[a++] = -1;
      if (a == Dim) break;
      ++off[a];
    }
    return false;
  }

 private:
  std::array<int, Dim> coords(const Vec& x) const {
    std::array<int, Dim> c{};
    for (int a = 0; a < Dim; ++a) {
      const int k = static_cast<int>(std::floor((x[a] - lo_[a]) / cell_[a]));
      c[a] = box_.periodic[a] ? ((k % n_[a]) + n_[a]) % n_[a] : std::clamp(k, 0, n_[a] - 1);
    }
    return c;
  }
  long long key(const std::array<int, Dim>& c) const {
    long long k = 0;
    for (int a = Dim - 1; a >= 0; --a) k = k * (n_[a] + 1) + c[a];
    return k;
  }

  SimulationBox<Dim> box_;
  double y_lo_;
  std::array<int, Dim> n_{};
  std::array<double, Dim> cell_{}, lo_{};
  std::unordered_map<long long, std::vector<int>> cells_;
  std::vector<Vec> x_;
  std::vector<double> r_;
};

}  // namespace

template <int Dim>
std::size_t insert_random(Simulation<Dim>& sim, const InsertionSpec& spec, std::mt19937_64& rng) {
  using Vec = typename DimTraits<Dim>::Vec;
  spec.validate();
  const SimulationBox<Dim>& box = sim.box();
  for (int a = 0; a < Dim; ++a)
    if (a != 1 && !box.periodic[a])
      throw InputError("insertion: every axis but y must be periodic");
  const Particles<Dim>& p = sim.particles();
  const double r_new = spec.d / 2.0;
  double r_max = r_new;
  for (double r : p.radius) r_max = std::max(r_max, r);
  const double reach = r_new + r_max + spec.gap * spec.d;
  // Existing particles that can touch the region.
  const double y_lo = spec.y_min - reach, y_hi = spec.y_max + reach;
  InsertionGrid<Dim> grid(box, y_lo, y_hi, reach);
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.x[i][1] >= y_lo && p.x[i][1] <= y_hi) grid.add(p.x[i], p.radius[i]);

  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::size_t inserted = 0;
  for (std::size_t k = 0; k < spec.n; ++k) {
    bool placed = false;
    for (int attempt = 0; attempt < spec.max_attempts && !placed; ++attempt) {
      Vec x;
      for (int a = 0; a < Dim; ++a)
        x[a] = a == 1 ? spec.y_min + (spec.y_max - spec.y_min) * unit(rng)
                      : box.lower[a] + box.length[a] * unit(rng);
      if (grid.overlaps(x, r_new, spec.gap * spec.d)) continue;
      grid.add(x, r_new);
      sim.add_particle(x, Vec::Zero(), spec.d, spec.species);
      placed = true;
    }
    if (!placed) break;
    ++inserted;
  }
  return inserted;
}

template <int Dim>
double kinetic_energy_ratio(const Simulation<Dim>& sim, double g) {
  const Particles<Dim>& p = sim.particles();
  double kinetic = 0.0, scale = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.fixed[i]) continue;
    const double m = 1.0 / p.inv_mass[i];
    kinetic += 0.5 * m * p.v[i].squaredNorm() +
               0.5 / p.inv_inertia[i] * DimTraits<Dim>::squared_norm(p.w[i]);
    scale += m * g * 2.0 * p.radius[i];
  }
  return scale > 0.0 ? kinetic / scale : 0.0;
}

template <int Dim>
SettleResult settle(Simulation<Dim>& sim, const SettleOptions& options) {
  options.validate();
  SettleResult result;
  const double t0 = sim.time();
  while (true) {
    sim.run(options.check_interval);
    result.time = sim.time() - t0;
    result.energy_ratio = kinetic_energy_ratio(sim, options.g);
    if (options.on_check) options.on_check(result.time, result.energy_ratio);
    if (result.time >= options.min_time && result.energy_ratio < options.tolerance) {
      result.at_rest = true;
      return result;
    }
    if (result.time >= options.max_time) return result;
  }
}

template std::size_t insert_random<2>(Simulation<2>&, const InsertionSpec&, std::mt19937_64&);
template std::size_t insert_random<3>(Simulation<3>&, const InsertionSpec&, std::mt19937_64&);
template double kinetic_energy_ratio<2>(const Simulation<2>&, double);
template double kinetic_energy_ratio<3>(const Simulation<3>&, double);
template SettleResult settle<2>(Simulation<2>&, const SettleOptions&);
template SettleResult settle<3>(Simulation<3>&, const SettleOptions&);

}  // namespace dem
