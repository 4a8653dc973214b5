// SPDX-License-Identifier: MIT
// The thread count of the force and integration loops (OpenMP), and the rule that decides when a
// loop is worth splitting. Results do not depend on it: every parallel loop either writes only its
// own element or fills a buffer that is then summed in the serial order (core/forces/contacts.cpp),
// so 1, 2 or N threads give bit-identical trajectories (design.md, determinism). Without OpenMP the
// count is always 1 and the pragmas compile to nothing.
#pragma once
#include <cstddef>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace demcheck {

// The number of threads the loops use: 1 by default (sweeps run members as processes and would
// oversubscribe otherwise); OMP_NUM_THREADS is not consulted.
int threads();
// Set it: n >= 1, or 0 for every processor OpenMP sees. Returns the count now in effect (without
// OpenMP: 1, whatever was asked).
int set_threads(int n);
// Whether this build has OpenMP.
bool threads_available();

// Loops over fewer elements than this stay on one thread: a step of a few thousand particles
// lasts some 100 us, and its half a dozen fork/joins cost tens of microseconds on two threads
// (docs/benchmarks.md: 2 threads were 0.56x at N = 1000, 1.02x at 4000, 1.5x at 32000).
constexpr std::size_t kParallelMinimum = 8192;
// The threshold in effect (kParallelMinimum unless set: tests lower it to split small systems).
std::size_t parallel_minimum();
void set_parallel_minimum(std::size_t n);
inline bool split_loop(std::size_t n) { return threads() > 1 && n >= parallel_minimum(); }

}  // namespace demcheck

namespace demcheck {

// The calling thread's place in its team: index in [0, size). In a parallel region the team may
// be smaller than asked (OMP_THREAD_LIMIT, OMP_DYNAMIC, a region inside an active one), so code
// that splits work by hand divides it by `size`, not by threads(). Outside OpenMP: {0, 1}.
struct TeamPlace {
  std::size_t index, size;
};
inline TeamPlace team_place() {
#ifdef _OPENMP
  return {static_cast<std::size_t>(omp_get_thread_num()), static_cast<std::size_t>(omp_get_num_threads())};
#else
  return {0, 1};
#endif
}

// body(i) for i in [0, n): split over the threads when split_loop(n), else a plain loop the
// compiler sees whole (an OpenMP region whose `if` is false still calls the outlined body through
// the runtime, which costs the inlining and vectorisation of a short per-particle loop). The body
// must touch only element i's data.
template <class Body>
inline void parallel_for(std::size_t n, const Body& body) {
  // A local copy the compiler can keep in registers: Eigen's packet stores may alias anything,
  // so the fields of a body seen through a reference would be reloaded after every store. Each
  // thread of a split loop takes its own copy too, as the plain loop does.
#ifdef _OPENMP
  if (split_loop(n)) {
#pragma omp parallel
    {
      Body local = body;
#pragma omp for schedule(static)
      for (std::size_t i = 0; i < n; ++i) local(i);
    }
    return;
  }
#endif
  Body local = body;
  for (std::size_t i = 0; i < n; ++i) local(i);
}

}  // namespace demcheck
