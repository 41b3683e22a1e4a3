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

/** @brief psi_6 with the six nearest neighbours of each point (a definition
 *  that needs no cut-off), \f$\psi_{6,j} = \frac16\sum_k e^{6i\theta_{jk}}\f$.
 *  @param[in] points positions in the plane
 *  @param[in] lengths box lengths along each axis
 *  @param[in] periodic whether each axis is periodic (minimum image)
 *  Cost O(N^2); meant for layers and 2D flows of up to ~10^4 points. */
inline BondOrder hexatic_order(const std::vector<Eigen::Vector2d>& points,
                               const Eigen::Vector2d& lengths, std::array<bool, 2> periodic) {
  BondOrder out;
  const std::size_t n = points.size();
  if (n < 7) return out;
  std::complex<double> sum_global = 0.0;
  double sum_local = 0.0;
  std::vector<std::pair<double, Eigen::Vector2d>> near(n - 1);
  for (std::size_t j = 0; j < n; ++j) {
    std::size_t m = 0;
    for (std::size_t k = 0; k < n; ++k) {
      if (k == j) continue;
      Eigen::Vector2d dx = points[k] - points[j];
      for (int a = 0; a < 2; ++a)
        if (periodic[a]) dx[a] -= lengths[a] * std::round(dx[a] / lengths[a]);
      near[m++] = {dx.squaredNorm(), dx};
    }
    std::partial_sort(near.begin(), near.begin() + 6, near.end(),
                      [](const auto& a, const auto& b) { return a.first < b.first; });
    std::complex<double> psi = 0.0;
    for (int q = 0; q < 6; ++q)
      psi += hexatic_phase(near[q].second);
    psi /= 6.0;
    sum_global += psi;
    sum_local += std::abs(psi);
  }
  out.global = std::abs(sum_global) / static_cast<double>(n);
  out.local = sum_local / static_cast<double>(n);
  return out;
}

}  // namespace dem
