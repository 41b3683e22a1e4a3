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

/** @brief Runs `body()` as an OpenMP parallel region of `n_threads`
 *  threads (each thread calls it once), or straight on the calling thread
 *  when `n_threads` is 1: libgomp allocates and frees a team for each
 *  one-thread region (a few per cent of a step of a small chute:
 *  docs/engine-speed.md, "one-thread regions"). The worksharing loops inside (`#pragma omp for`,
 *  with their reductions) then run on that one thread, in the same order. */
template <class Body>
void parallel_region(int n_threads, Body&& body) {
  if (n_threads <= 1) {
    body();
    return;
  }
#pragma omp parallel num_threads(n_threads)
  body();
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

/** @brief Holds OpenMP's thread count (what threads_for reads) at `n` for
 *  its lifetime on the calling thread, then gives back the count it found:
 *  for a computation whose result must not depend on the caller's thread
 *  setting (a poured base). */
class ThreadCountScope {
 public:
  explicit ThreadCountScope(int n) : before_(omp_get_max_threads()) { omp_set_num_threads(n); }
  ~ThreadCountScope() { omp_set_num_threads(before_); }
  ThreadCountScope(const ThreadCountScope&) = delete;
  ThreadCountScope& operator=(const ThreadCountScope&) = delete;

 private:
  int before_;
};

}  // namespace dem
