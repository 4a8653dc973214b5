// SPDX-License-Identifier: MIT
#include "core/util/threads.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace demcheck {

namespace {
int g_threads = 1;
std::size_t g_parallel_minimum = kParallelMinimum;
}  // namespace

int threads() { return g_threads; }
std::size_t parallel_minimum() { return g_parallel_minimum; }
void set_parallel_minimum(std::size_t n) { g_parallel_minimum = n; }

bool threads_available() {
#ifdef _OPENMP
  return true;
#else
  return false;
#endif
}

int set_threads(int n) {
#ifdef _OPENMP
  g_threads = n >= 1 ? n : omp_get_num_procs();
  omp_set_num_threads(g_threads);
#else
  (void)n;
  g_threads = 1;
#endif
  return g_threads;
}

}  // namespace demcheck
