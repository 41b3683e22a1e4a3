#pragma once
/** @file
 * @brief How many OpenMP threads a particle loop uses.
 */
#include <omp.h>

#include <algorithm>
#include <cstddef>

namespace dem {

/** @brief Threads for a loop over `n` particles: at most OpenMP's maximum
 *  (OMP_NUM_THREADS), and one per 1024 particles, so that small systems do
 *  not pay for thread synchronisation every step. A function of `n` and the
 *  thread setting only, so runs stay reproducible. */
inline int threads_for(std::size_t n) {
  const int by_size = static_cast<int>(std::max<std::size_t>(1, n / 1024));
  return std::min(omp_get_max_threads(), by_size);
}

}  // namespace dem
