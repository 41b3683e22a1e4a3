#pragma once
/** @file
 * @brief The standard error of the mean of a correlated time series by
 *  batch means: the series cut into (at most) eight contiguous batches, the
 *  scatter of their means over sqrt(batches). Used for the error bars of
 *  the measured v_xb, v_xs and their ratio over the measurement window.
 */
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace dem {

/** @brief Mean and its standard error (NaN with fewer than two samples). */
struct MeanAndError {
  double mean = 0.0;
  double error = std::numeric_limits<double>::quiet_NaN();
};

inline MeanAndError batch_mean_error(const std::vector<double>& x) {
  MeanAndError r;
  const std::size_t n = x.size();
  if (n == 0) return r;
  double sum = 0.0;
  for (double v : x) sum += v;
  r.mean = sum / static_cast<double>(n);
  const std::size_t batches = std::min<std::size_t>(8, n);
  if (batches < 2) return r;
  std::vector<double> means(batches, 0.0);
  for (std::size_t b = 0; b < batches; ++b) {
    const std::size_t lo = b * n / batches, hi = (b + 1) * n / batches;
    for (std::size_t k = lo; k < hi; ++k) means[b] += x[k];
    means[b] /= static_cast<double>(hi - lo);
  }
  double m = 0.0, s2 = 0.0;
  for (double v : means) m += v;
  m /= static_cast<double>(batches);
  for (double v : means) s2 += (v - m) * (v - m);
  r.error = std::sqrt(s2 / static_cast<double>(batches - 1) / static_cast<double>(batches));
  return r;
}

}  // namespace dem
