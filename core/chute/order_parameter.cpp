#include "core/chute/order_parameter.hpp"

#include "core/geometry/bond_order.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <numbers>
#include <unordered_map>

namespace dem {

namespace {

/// Calls visit(i, j, r_ij) for every pair of moving particles of `species`
/// closer than `cutoff` (each pair twice, once from each side), r_ij = x_j - x_i
/// by minimum image along the periodic axes.
template <int Dim, class Visit>
void for_each_neighbour(const Simulation<Dim>& sim, int species, double cutoff, Visit visit) {
  using Vec = typename DimTraits<Dim>::Vec;
  const Particles<Dim>& p = sim.particles();
  const SimulationBox<Dim>& box = sim.box();
  std::array<int, Dim> n_cells{};
  std::array<double, Dim> cell{}, lo{};
  for (int a = 0; a < Dim; ++a) {
    if (box.periodic[a]) {
      n_cells[a] = std::max(1, static_cast<int>(std::floor(box.length[a] / cutoff)));
      cell[a] = box.length[a] / n_cells[a];
      lo[a] = box.lower[a];
    } else {
      n_cells[a] = 0;
      cell[a] = cutoff;
      lo[a] = 0.0;
    }
  }
  auto coords = [&](const Vec& x) {
    std::array<long long, Dim> c{};
    for (int a = 0; a < Dim; ++a) {
      // Clamped: a particle far away (a state read from a damaged file) must
      // not overflow the cell arithmetic; it has no neighbours either way.
      const double f = std::clamp(std::floor((x[a] - lo[a]) / cell[a]), -999999.0, 999999.0);
      long long k = static_cast<long long>(f);
      if (box.periodic[a]) k = ((k % n_cells[a]) + n_cells[a]) % n_cells[a];
      c[a] = k;
    }
    return c;
  };
  auto key = [](const std::array<long long, Dim>& c) {
    long long k = 0;
    for (int a = 0; a < Dim; ++a) k = k * 2000003LL + (c[a] + 1000001LL);  // c (and c +- 1) in [-1e6, 1e6]
    return k;
  };
  std::unordered_map<long long, std::vector<int>> cells;
  std::vector<int> members;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!p.fixed[i] && p.species[i] == species) {
      cells[key(coords(p.x[i]))].push_back(static_cast<int>(i));
      members.push_back(static_cast<int>(i));
    }
  const double c2 = cutoff * cutoff;
  for (int i : members) {
    const auto c = coords(p.x[i]);
    std::array<int, Dim> off{};
    off.fill(-1);
    // Periodic axes with fewer than three cells would visit a cell twice.
    while (true) {
      bool skip = false;
      std::array<long long, Dim> nb{};
      for (int a = 0; a < Dim; ++a) {
        nb[a] = c[a] + off[a];
        if (box.periodic[a]) {
          if (n_cells[a] < 3 && off[a] != 0 && (n_cells[a] == 1 || off[a] == 1)) skip = true;
          nb[a] = ((nb[a] % n_cells[a]) + n_cells[a]) % n_cells[a];
        }
      }
      if (!skip) {
        const auto it = cells.find(key(nb));
        if (it != cells.end())
          for (int j : it->second) {
            if (j == i) continue;
            Vec r = p.x[j] - p.x[i];
            for (int a = 0; a < Dim; ++a)
              if (box.periodic[a]) r[a] -= box.length[a] * std::round(r[a] / box.length[a]);
            if (r.squaredNorm() < c2) visit(i, j, r);
          }
      }
      int a = 0;
      while (a < Dim && off[a] == 1) off[a++] = -1;
      if (a == Dim) break;
      ++off[a];
    }
  }
}

/// Adds Y_6m(r / |r|), m = 0..6, to q, up to a sign fixed for each m (q6
/// needs |q_6m| only), polar axis y: N_m P_6^(m)(u) ((x + i z) / |r|)^m with
/// u = y / |r|, P_6^(m) the m-th derivative of the Legendre polynomial P_6
/// and N_m = sqrt(13 / (4 pi) (6 - m)! / (6 + m)!), since
/// sin(theta) e^(i phi) = (x + i z) / |r|: polynomials, no trigonometry.
void add_y6(const Eigen::Vector3d& r, std::array<std::complex<double>, 7>& q) {
  static const std::array<double, 7> norm = [] {
    std::array<double, 7> c{};
    for (int m = 0; m <= 6; ++m) {
      double ratio = 1.0;  // (6 - m)! / (6 + m)!
      for (int k = 6 - m + 1; k <= 6 + m; ++k) ratio /= k;
      c[m] = std::sqrt(13.0 / (4.0 * std::numbers::pi) * ratio) / 16.0;  // P_6 = (231 u^6 - ...) / 16
    }
    return c;
  }();
  const double inv = 1.0 / r.norm();
  const double u = r.y() * inv, u2 = u * u;
  const std::array<double, 7> d = {(((231.0 * u2 - 315.0) * u2 + 105.0) * u2 - 5.0),
                                   ((1386.0 * u2 - 1260.0) * u2 + 210.0) * u,
                                   (6930.0 * u2 - 3780.0) * u2 + 210.0,
                                   (27720.0 * u2 - 7560.0) * u,
                                   83160.0 * u2 - 7560.0,
                                   166320.0 * u,
                                   166320.0};
  const std::complex<double> s(r.x() * inv, r.z() * inv);
  std::complex<double> power = 1.0;
  for (int m = 0; m <= 6; ++m) {
    q[m] += (norm[m] * d[m]) * power;
    power *= s;
  }
}

}  // namespace

template <>
std::vector<double> local_order<2>(const Simulation<2>& sim, int species, double cutoff) {
  const std::size_t n = sim.particles().size();
  std::vector<std::complex<double>> sum(n, 0.0);
  std::vector<int> count(n, 0);
  for_each_neighbour<2>(sim, species, cutoff, [&](int i, int, const Eigen::Vector2d& r) {
    sum[i] += hexatic_phase(r);
    ++count[i];
  });
  std::vector<double> out(n, 0.0);
  for (std::size_t i = 0; i < n; ++i)
    if (count[i] >= 2) out[i] = std::abs(sum[i]) / count[i];
  return out;
}

template <>
std::vector<double> local_order<3>(const Simulation<3>& sim, int species, double cutoff) {
  const std::size_t n = sim.particles().size();
  std::vector<std::array<std::complex<double>, 7>> q(n);  // m = 0..6
  std::vector<int> count(n, 0);
  for_each_neighbour<3>(sim, species, cutoff, [&](int i, int, const Eigen::Vector3d& r) {
    add_y6(r, q[i]);
    ++count[i];
  });
  std::vector<double> out(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    if (count[i] < 2) continue;
    double s = std::norm(q[i][0]);
    for (int m = 1; m <= 6; ++m) s += 2.0 * std::norm(q[i][m]);  // |q_{6,-m}| = |q_{6m}|
    out[i] = std::sqrt(4.0 * std::numbers::pi / 13.0 * s) / count[i];
  }
  return out;
}

}  // namespace dem
