/** @file
 * @brief 2D voids: the gaps between neighbouring disc centres along the
 *  periodic x axis (paper Fig. 6c, Eq. 4).
 */
#include <algorithm>
#include <numeric>

#include "core/common/errors.hpp"
#include "core/roughness/void_model.hpp"

namespace dem {

template <>
VoidSet<2> find_voids<2>(const std::vector<DimTraits<2>::Lateral>& centres,
                         const PeriodicBox<2>& box, Triangulation) {
  const std::size_t n = centres.size();
  if (n == 0) throw InputError("a 2D layer needs at least one particle");
  const double L = box.length[0];
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::vector<double> x(n);
  for (std::size_t i = 0; i < n; ++i) x[i] = PeriodicBox<2>::wrap(centres[i][0], L);
  // Ties broken by index so that the result does not depend on the sort.
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return x[a] < x[b] || (x[a] == x[b] && a < b);
  });
  VoidSet<2> voids;
  voids.size.resize(n);
  voids.vertices.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const int a = order[k];
    const int b = order[(k + 1) % n];
    double gap = x[b] - x[a];
    if (k + 1 == n) gap += L;  // across the periodic boundary; L itself when n == 1
    voids.size[k] = gap;
    voids.vertices[k] = {a, b};
  }
  return voids;
}

}  // namespace dem
