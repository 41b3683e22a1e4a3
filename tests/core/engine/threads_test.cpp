/** @file
 * @brief set_threads: two threads bound to two distinct cores of the
 *  process (each to one), one thread left unbound, the user's
 *  OMP_PROC_BIND respected.
 */
#include <gtest/gtest.h>
#include <omp.h>
#include <sched.h>

#include <cstdlib>
#include <set>

#include "core/engine/threads.hpp"

namespace dem {
namespace {

int allowed_cores() {
  cpu_set_t s;
  CPU_ZERO(&s);
  sched_getaffinity(0, sizeof(s), &s);
  return CPU_COUNT(&s);
}

TEST(Threads, TwoThreadsAreBoundToTwoCoresOneThreadIsNot) {
  if (std::getenv("OMP_PROC_BIND") || std::getenv("OMP_PLACES")) GTEST_SKIP() << "the environment binds the threads";
  EXPECT_EQ(set_threads(1), "unbound (one thread)");
  EXPECT_EQ(omp_get_max_threads(), 1);
  const int process = allowed_cores();
  if (process < 2) GTEST_SKIP() << "one core";
  const std::string placement = set_threads(2);
  EXPECT_EQ(placement.rfind("cores ", 0), 0u) << placement;
  std::set<int> cores;
  int single = 0;
#pragma omp parallel num_threads(2) reduction(+ : single)
  {
    cpu_set_t s;
    CPU_ZERO(&s);
    sched_getaffinity(0, sizeof(s), &s);  // this thread's
    single += CPU_COUNT(&s) == 1 ? 1 : 0;
    for (int c = 0; c < CPU_SETSIZE; ++c)
      if (CPU_ISSET(c, &s)) {
#pragma omp critical
        cores.insert(c);
      }
  }
  EXPECT_EQ(single, 2);
  EXPECT_EQ(cores.size(), 2u);
  // One thread again: the calling thread free of its core, and two threads
  // after it bound again (not "2 threads on 1 core").
  EXPECT_EQ(set_threads(1), "unbound (one thread)");
  EXPECT_EQ(allowed_cores(), process);
  const std::string again = set_threads(2);
  EXPECT_EQ(again.rfind("cores ", 0), 0u) << again;
  const std::string more = set_threads(process + 1);
  EXPECT_EQ(more.rfind("unbound (", 0), 0u) << more;
  set_threads(1);
}

TEST(Threads, TheUsersBindingIsLeftAlone) {
  ::setenv("OMP_PROC_BIND", "spread", 1);
  EXPECT_EQ(set_threads(2), "OMP_PROC_BIND=spread");
  ::unsetenv("OMP_PROC_BIND");
}

}  // namespace
}  // namespace dem
