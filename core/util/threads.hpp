// SPDX-License-Identifier: MIT
// The thread count of the force and integration loops (OpenMP), and the rule that decides when a
// loop is worth splitting. Results do not depend on it: every parallel loop either writes only its
// own element or fills a buffer that is then summed in the serial order (core/forces/contacts.cpp),
// so 1, 2 or N threads give bit-identical trajectories (design.md, determinism). Without OpenMP the
// count is always 1 and the pragmas compile to nothing.
#pragma once
#include <cstddef>

namespace demcheck {

// The number of threads the loops use: 1 by default (sweeps run members as processes and would
// oversubscribe otherwise); OMP_NUM_THREADS is not consulted.
int threads();
// Set it: n >= 1, or 0 for every processor OpenMP sees. Returns the count now in effect (without
// OpenMP: 1, whatever was asked).
int set_threads(int n);
// Whether this build has OpenMP.
bool threads_available();

// Loops over fewer elements than this stay on one thread: a fork/join costs a few microseconds,
// more than the work of a few hundred particles.
constexpr std::size_t kParallelMinimum = 512;
inline bool split_loop(std::size_t n) { return n >= kParallelMinimum && threads() > 1; }

}  // namespace demcheck

// `DEMCHECK_PARALLEL_FOR(n)` before a for loop over n independent elements.
#ifdef _OPENMP
#define DEMCHECK_PRAGMA(x) _Pragma(#x)
#define DEMCHECK_PARALLEL_FOR(n) DEMCHECK_PRAGMA(omp parallel for schedule(static) if (::demcheck::split_loop(n)))
#else
#define DEMCHECK_PARALLEL_FOR(n)
#endif
