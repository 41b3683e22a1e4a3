#include "core/engine/threads.hpp"

#include <pthread.h>
#include <sched.h>

#include <cstdlib>
#include <vector>

namespace dem {

std::string set_threads(int n) {
  omp_set_num_threads(n);
  for (const char* var : {"OMP_PROC_BIND", "OMP_PLACES"})
    if (const char* v = std::getenv(var); v != nullptr && *v != '\0') return std::string(var) + "=" + v;
  if (n <= 1) return "unbound (one thread)";
  cpu_set_t allowed;
  CPU_ZERO(&allowed);
  if (sched_getaffinity(0, sizeof(allowed), &allowed) != 0) return "unbound (the process's cores unknown)";
  std::vector<int> cores;
  for (int c = 0; c < CPU_SETSIZE; ++c)
    if (CPU_ISSET(c, &allowed)) cores.push_back(c);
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
