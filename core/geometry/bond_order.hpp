#pragma once
/** @file
 * @brief Hexatic bond-orientational order psi_6 of points in a plane (a base
 *  layer's projected centres, or discs of a 2D flow).
 */
#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <vector>

namespace dem {

/** @brief The hexatic phase of one bond \f$\mathbf r\f$ in the plane,
 *  \f$e^{6i\theta}\f$: the term of every psi_6 of this code (base layers
 *  here, 2D flows in core/chute/order_parameter.cpp). */
inline std::complex<double> hexatic_phase(const Eigen::Vector2d& r) {
  return std::polar(1.0, 6.0 * std::atan2(r[1], r[0]));
}

/** @brief psi_6 of a point set: global \f$|\frac1N\sum_j\psi_{6,j}|\f$ (1 for a
 *  perfect triangular lattice, about \f$1/\sqrt N\f$ for a liquid) and the mean
 *  local \f$|\psi_{6,j}|\f$. */
struct BondOrder {
  double global = 0.0;
  double local = 0.0;
};

/** @brief The six nearest neighbours of every point in the plane, found on a
 *  grid of cells searched ring by ring around each point, O(N).
 *
 *  "Nearest" orders by squared minimum-image distance, then by index, so the
 *  six are one set whatever the search order: the brute-force search over all
 *  pairs gives the same (tests/core/geometry/bond_order_test.cpp). */
class SixNearest {
 public:
  using Bond = std::pair<double, std::size_t>;  ///< squared distance, index

  SixNearest(const std::vector<Eigen::Vector2d>& points, const Eigen::Vector2d& lengths,
             std::array<bool, 2> periodic)
      : points_(points), lengths_(lengths), periodic_(periodic) {
    const std::size_t n = points.size();
    for (int a = 0; a < 2; ++a) {
      lo_[a] = 0.0, extent_[a] = lengths[a];
      if (!periodic[a]) {
        double lo = points[0][a], hi = lo;
        for (const auto& p : points) lo = std::min(lo, p[a]), hi = std::max(hi, p[a]);
        lo_[a] = lo, extent_[a] = std::max(hi - lo, 1e-300);
      }
    }
    // About two points a cell; no more cells than points.
    const double side = std::sqrt(2.0 * extent_[0] * extent_[1] / static_cast<double>(n));
    for (int a = 0; a < 2; ++a) {
      const double cells = side > 0.0 ? std::floor(extent_[a] / side) : 1.0;
      m_[a] = static_cast<int>(std::clamp(cells, 1.0, static_cast<double>(n)));
      side_[a] = extent_[a] / m_[a];
    }
    start_.assign(static_cast<std::size_t>(m_[0]) * m_[1] + 1, 0);
    cell_of_.resize(n);
    for (std::size_t k = 0; k < n; ++k) ++start_[(cell_of_[k] = cell(points[k])) + 1];
    for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
    members_.resize(n);
    std::vector<std::size_t> fill(start_.begin(), start_.end() - 1);
    for (std::size_t k = 0; k < n; ++k) members_[fill[cell_of_[k]]++] = k;
    for (int a = 0; a < 2; ++a) offsets_[a] = axis_offsets(a);
  }

  /** The bond from point `j` to point `k`, minimum image along periodic axes. */
  Eigen::Vector2d bond(std::size_t j, std::size_t k) const {
    Eigen::Vector2d dx = points_[k] - points_[j];
    for (int a = 0; a < 2; ++a)
      if (periodic_[a]) dx[a] -= lengths_[a] * std::round(dx[a] / lengths_[a]);
    return dx;
  }

  /** The six nearest of point `j` (fewer when the set has fewer others),
   *  nearest first, written into `out` (a buffer reused between calls). */
  void of(std::size_t j, std::vector<Bond>& out) const {
    out.clear();
    const int cj[2] = {static_cast<int>(cell_of_[j] / m_[1]), static_cast<int>(cell_of_[j] % m_[1])};
    const double side = std::min(side_[0], side_[1]);
    for (int r = 0;; ++r) {
      bool any = false;
      for (int da : offsets_[0]) {
        if (std::abs(da) > r) break;
        const int a = cj[0] + da;
        if (!periodic_[0] && (a < 0 || a >= m_[0])) continue;
        for (int db : offsets_[1]) {
          if (std::abs(db) > r) break;
          if (std::abs(da) < r && std::abs(db) < r) continue;
          const int b = cj[1] + db;
          if (!periodic_[1] && (b < 0 || b >= m_[1])) continue;
          any = true;
          const std::size_t c = static_cast<std::size_t>((a + m_[0]) % m_[0]) * m_[1] + (b + m_[1]) % m_[1];
          for (std::size_t q = start_[c]; q < start_[c + 1]; ++q)
            if (members_[q] != j) out.emplace_back(bond(j, members_[q]).squaredNorm(), members_[q]);
        }
      }
      const std::size_t six = std::min<std::size_t>(6, out.size());
      std::partial_sort(out.begin(), out.begin() + static_cast<long>(six), out.end());
      // A point not yet seen lies at least r cells away along an axis.
      const double reach = r * side;
      if (!any || (six == 6 && out[5].first < reach * reach)) {
        out.resize(six);
        return;
      }
    }
  }

 private:
  int cell_along(int a, double x) const {
    double u = x - lo_[a];
    if (periodic_[a]) u -= extent_[a] * std::floor(u / extent_[a]);
    return std::clamp(static_cast<int>(u / side_[a]), 0, m_[a] - 1);
  }
  std::size_t cell(const Eigen::Vector2d& p) const {
    return static_cast<std::size_t>(cell_along(0, p[0])) * m_[1] + cell_along(1, p[1]);
  }
  /** Offsets 0, 1, -1, 2, -2, ... along axis `a`, each cell once (a periodic
   *  axis of m cells has m of them; a bounded one every offset within the grid). */
  std::vector<int> axis_offsets(int a) const {
    std::vector<int> d{0};
    const int m = m_[a];
    for (int r = 1; static_cast<int>(d.size()) < (periodic_[a] ? m : 2 * m - 1); ++r) {
      d.push_back(r);
      if (static_cast<int>(d.size()) < (periodic_[a] ? m : 2 * m - 1)) d.push_back(-r);
    }
    return d;
  }

  const std::vector<Eigen::Vector2d>& points_;
  Eigen::Vector2d lengths_;
  std::array<bool, 2> periodic_;
  double lo_[2], extent_[2], side_[2];
  int m_[2];
  std::vector<std::size_t> start_, cell_of_, members_;
  std::array<std::vector<int>, 2> offsets_;
};

/** @brief psi_6 with the six nearest neighbours of each point (a definition
 *  that needs no cut-off; ties ordered by index),
 *  \f$\psi_{6,j} = \frac16\sum_k e^{6i\theta_{jk}}\f$.
 *  @param[in] points positions in the plane
 *  @param[in] lengths box lengths along each axis
 *  @param[in] periodic whether each axis is periodic (minimum image)
 *  Cost O(N) (SixNearest); zero for fewer than seven points. */
inline BondOrder hexatic_order(const std::vector<Eigen::Vector2d>& points,
                               const Eigen::Vector2d& lengths, std::array<bool, 2> periodic) {
  BondOrder out;
  const std::size_t n = points.size();
  if (n < 7) return out;
  const SixNearest nearest(points, lengths, periodic);
  std::complex<double> sum_global = 0.0;
  double sum_local = 0.0;
  std::vector<SixNearest::Bond> near;
  for (std::size_t j = 0; j < n; ++j) {
    nearest.of(j, near);
    std::complex<double> psi = 0.0;
    for (const auto& [r2, k] : near) psi += hexatic_phase(nearest.bond(j, k));
    psi /= 6.0;
    sum_global += psi;
    sum_local += std::abs(psi);
  }
  out.global = std::abs(sum_global) / static_cast<double>(n);
  out.local = sum_local / static_cast<double>(n);
  return out;
}

}  // namespace dem
