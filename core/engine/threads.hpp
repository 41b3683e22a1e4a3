#pragma once
/** @file
 * @brief How many OpenMP threads a particle loop uses, and where they run.
 */
#include <omp.h>

#include <algorithm>
#include <cstddef>
#include <string>

namespace dem {

/** @brief Threads for a loop over `n` particles: at most OpenMP's maximum
 *  (OMP_NUM_THREADS), and one per 1024 particles, so that small systems do
 *  not pay for thread synchronisation every step. A function of `n` and the
 *  thread setting only, so runs stay reproducible. */
inline int threads_for(std::size_t n) {
  const int by_size = static_cast<int>(std::max<std::size_t>(1, n / 1024));
  return std::min(omp_get_max_threads(), by_size);
}

/** @brief Sets the OpenMP thread count to `n` and, for n > 1, binds thread
 *  k to the k-th core the process may run on (what OMP_PROC_BIND=true does,
 *  placed by the program itself): unbound two-thread runs of the engine
 *  measured 1.28-1.73x one thread where bound ones gave 1.71-1.89x. Leaves
 *  the threads where they are when the user set OMP_PROC_BIND or
 *  OMP_PLACES, for one thread (concurrent one-thread runs, a sweep's, must
 *  not all be bound to the first core), or when there are fewer cores than
 *  threads.
 *  @return the placement, for the summary: "cores 0,1", "OMP_PROC_BIND=...",
 *  "unbound (one thread)", "unbound (3 threads on 2 cores)". */
std::string set_threads(int n);

}  // namespace dem
