#pragma once
/** @file
 * @brief Hero's formula (paper Eq. 2a) in Kahan's numerically stable form.
 */
#include <algorithm>
#include <cmath>

namespace dem::dim3 {

/** @brief Area of a triangle from its side lengths (Eq. 2a), stable for
 *  needle-like triangles; 0 for degenerate or impossible sides. */
inline double hero_area(double a, double b, double c) {
  if (a < b) std::swap(a, b);
  if (b < c) std::swap(b, c);
  if (a < b) std::swap(a, b);  // now a >= b >= c
  const double p = (a + (b + c)) * (c - (a - b)) * (c + (a - b)) * (a + (b - c));
  return p > 0.0 ? 0.25 * std::sqrt(p) : 0.0;
}

}  // namespace dem::dim3
