#include "core/bases/base_checks.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <unordered_map>

#include "core/common/errors.hpp"

namespace dem {

template <int Dim>
double base_diameter(const Base<Dim>& base, bool allow_mean, std::vector<std::string>& warnings) {
  if (base.particles.empty())
    throw InputError(base.origin + ": the base has no particles (a flat plane has R_a = 0)");
  double lo = std::numeric_limits<double>::infinity(), hi = 0.0, sum = 0.0;
  for (const auto& p : base.particles) {
    lo = std::min(lo, p.diameter);
    hi = std::max(hi, p.diameter);
    sum += p.diameter;
  }
  const double mean = sum / static_cast<double>(base.n_particles());
  if (hi == lo) return lo;
  if (hi - lo <= 1e-6 * mean) return mean;
  std::ostringstream msg;
  msg << base.origin << ": polydisperse base (diameters from " << lo << " to " << hi
      << " m); R_a is defined for one diameter d";
  if (!allow_mean) throw InputError(msg.str() + " (use --mean-diameter to use the mean)");
  msg << ": using the mean d = " << mean << " m";
  warnings.push_back(msg.str());
  return mean;
}

template <int Dim>
std::size_t wrap_into_box(Base<Dim>& base) {
  const auto& L = base.box.length;
  for (int k = 0; k < DimTraits<Dim>::n_lateral; ++k)
    if (!(L[k] > 0.0) || !std::isfinite(L[k]))
      throw InputError("the periodic box lengths must be positive and finite");
  std::size_t n_out = 0;
  for (auto& p : base.particles) {
    bool out = false;
    for (int k = 0; k < DimTraits<Dim>::n_lateral; ++k) {
      double& x = p.centre[DimTraits<Dim>::lateral_axes[k]];
      if (x < 0.0 || x >= L[k]) {
        x = PeriodicBox<Dim>::wrap(x, L[k]);
        out = true;
      }
    }
    n_out += out ? 1 : 0;
  }
  return n_out;
}

template <int Dim>
OverlapReport find_overlaps(const Base<Dim>& base, double d) {
  using Vec = typename DimTraits<Dim>::Vec;
  OverlapReport report;
  const auto& parts = base.particles;
  const std::size_t n = parts.size();
  if (n < 2) return report;
  constexpr int y = DimTraits<Dim>::vertical_axis;
  double ymin = std::numeric_limits<double>::infinity();
  for (const auto& p : parts) ymin = std::min(ymin, p.centre[y]);
  // Cells at least d wide; lateral counts wrap periodically.
  std::array<long, Dim> n_cells{};
  Vec cell_size;
  for (int a = 0; a < Dim; ++a) {
    cell_size[a] = d;
    n_cells[a] = std::numeric_limits<long>::max() / 4;
  }
  for (int k = 0; k < DimTraits<Dim>::n_lateral; ++k) {
    const int a = DimTraits<Dim>::lateral_axes[k];
    n_cells[a] = std::max(1L, static_cast<long>(std::floor(base.box.length[k] / d)));
    cell_size[a] = base.box.length[k] / static_cast<double>(n_cells[a]);
  }
  auto cell_of = [&](const Vec& c) {
    std::array<long, Dim> idx{};
    for (int a = 0; a < Dim; ++a)
      idx[a] = static_cast<long>(std::floor((a == y ? c[a] - ymin : c[a]) / cell_size[a]));
    return idx;
  };
  auto key = [&](std::array<long, Dim> idx) {
    long long h = 0;
    for (int a = 0; a < Dim; ++a) h = h * 2000003LL + idx[a];
    return h;
  };
  std::unordered_map<long long, std::vector<int>> cells;
  cells.reserve(n);
  for (std::size_t i = 0; i < n; ++i) cells[key(cell_of(parts[i].centre))].push_back(int(i));
  const double limit = d * (1.0 - 1e-6);
  auto distance = [&](const Vec& a, const Vec& b) {
    Vec diff = b - a;
    for (int k = 0; k < DimTraits<Dim>::n_lateral; ++k) {
      const int ax = DimTraits<Dim>::lateral_axes[k];
      diff[ax] = base.box.minimum_image(diff[ax], k);
    }
    return diff.norm();
  };
  for (std::size_t i = 0; i < n; ++i) {
    const auto home = cell_of(parts[i].centre);
    std::vector<long long> visited;
    std::array<int, Dim> off{};
    for (int a = 0; a < Dim; ++a) off[a] = -1;
    while (true) {
      std::array<long, Dim> idx = home;
      for (int a = 0; a < Dim; ++a) {
        idx[a] += off[a];
        if (a != y) idx[a] = ((idx[a] % n_cells[a]) + n_cells[a]) % n_cells[a];
      }
      const long long k = key(idx);
      if (std::find(visited.begin(), visited.end(), k) == visited.end()) {
        visited.push_back(k);
        if (auto it = cells.find(k); it != cells.end())
          for (int j : it->second)
            if (j > int(i)) {
              const double r = distance(parts[i].centre, parts[j].centre);
              if (r < limit) {
                if (report.n_pairs == 0) {
                  report.first_i = int(i);
                  report.first_j = j;
                }
                ++report.n_pairs;
                report.max_overlap = std::max(report.max_overlap, (d - r) / d);
              }
            }
      }
      int a = 0;
      while (a < Dim && off[a] == 1) off[a++] = -1;
      if (a == Dim) break;
      ++off[a];
    }
  }
  return report;
}

template <int Dim>
double check_base(Base<Dim>& base, bool allow_mean, std::vector<std::string>& warnings) {
  const double d = base_diameter(base, allow_mean, warnings);
  if (const std::size_t n_out = wrap_into_box(base); n_out > 0)
    warnings.push_back(base.origin + ": " + std::to_string(n_out) +
                       " particle(s) outside the periodic box were wrapped into it");
  for (int k = 0; k < DimTraits<Dim>::n_lateral; ++k)
    if (base.box.length[k] < d)
      throw InputError(base.origin + ": the periodic box is smaller than one particle");
  // A poured base keeps the elastic overlaps of its contacts (~1e-5 d):
  // those are not worth a warning.
  if (const OverlapReport o = find_overlaps(base, d); o.max_overlap > contact_overlap) {
    std::ostringstream msg;
    msg << base.origin << ": " << o.n_pairs << " overlapping pair(s) of particles, largest overlap "
        << o.max_overlap << " d (first: particles " << o.first_i + 1 << " and " << o.first_j + 1
        << " in input order)";
    warnings.push_back(msg.str());
  }
  return d;
}

template double base_diameter<2>(const Base<2>&, bool, std::vector<std::string>&);
template double base_diameter<3>(const Base<3>&, bool, std::vector<std::string>&);
template std::size_t wrap_into_box<2>(Base<2>&);
template std::size_t wrap_into_box<3>(Base<3>&);
template OverlapReport find_overlaps<2>(const Base<2>&, double);
template OverlapReport find_overlaps<3>(const Base<3>&, double);
template double check_base<2>(Base<2>&, bool, std::vector<std::string>&);
template double check_base<3>(Base<3>&, bool, std::vector<std::string>&);

}  // namespace dem
