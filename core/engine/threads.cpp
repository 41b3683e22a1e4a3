#include "core/engine/threads.hpp"

#include <pthread.h>
#include <sched.h>

#include <cstdlib>
#include <utility>
#include <vector>

namespace dem {

namespace {

/// The cores the calling thread could run on at the first call (the
/// process's, before set_threads bound it to one): a later call must not
/// take the one core it was bound to for all it may use.
const cpu_set_t* process_cores() {
  static const std::pair<cpu_set_t, bool> mask = [] {
    cpu_set_t s;
    CPU_ZERO(&s);
    const bool known = sched_getaffinity(0, sizeof(s), &s) == 0;
    return std::pair{s, known};
  }();
  return mask.second ? &mask.first : nullptr;
}

}  // namespace

std::string set_threads(int n) {
  const cpu_set_t* allowed = process_cores();
  omp_set_num_threads(n);
  for (const char* var : {"OMP_PROC_BIND", "OMP_PLACES"})
    if (const char* v = std::getenv(var); v != nullptr && *v != '\0') return std::string(var) + "=" + v;
  if (n <= 1) {
    // Unbound: free of the core an earlier call bound this thread to.
    if (allowed != nullptr) pthread_setaffinity_np(pthread_self(), sizeof(*allowed), allowed);
    return "unbound (one thread)";
  }
  if (allowed == nullptr) return "unbound (the process's cores unknown)";
  std::vector<int> cores;
  for (int c = 0; c < CPU_SETSIZE; ++c)
    if (CPU_ISSET(c, allowed)) cores.push_back(c);
  if (static_cast<int>(cores.size()) < n)
    return "unbound (" + std::to_string(n) + " threads on " + std::to_string(cores.size()) + " cores)";
  int failed = 0;
  // libgomp keeps a team's threads for the later parallel regions: binding
  // them once binds every region of n threads or fewer.
#pragma omp parallel num_threads(n) reduction(+ : failed)
  {
    cpu_set_t one;
    CPU_ZERO(&one);
    CPU_SET(cores[omp_get_thread_num()], &one);
    failed += pthread_setaffinity_np(pthread_self(), sizeof(one), &one) != 0 ? 1 : 0;
  }
  if (failed > 0) return "unbound (binding refused)";
  std::string out = "cores ";
  for (int k = 0; k < n; ++k) {
    if (k > 0) out += ',';
    out += std::to_string(cores[k]);
  }
  return out;
}

}  // namespace dem
