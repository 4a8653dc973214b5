// SPDX-License-Identifier: MIT
// Neighbour search: cell-list build, Verlet-list rebuild (cells + pair test + sort + history
// carry-over, what a run pays at every rebuild) and the brute-force O(N^2) oracle, on random
// polydisperse systems (verification/support/random_config.hpp, nominal phi 0.5, overlaps allowed,
// about 4 contacts per particle). items/s = particles/s; every family over N reports its fitted
// complexity (Google Benchmark's least-squares fit, BigO/RMS rows after the family).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <vector>

#include "core/neighbor/cell_list.hpp"
#include "core/neighbor/verlet_list.hpp"
#include "verification/support/random_config.hpp"

namespace {

using namespace demcheck;

constexpr double kSkin = 0.2;  // the core's default: 0.2 mean diameters

System prepared(int dimension, std::size_t n, bool lees_edwards = false) {
  test::ConfigOptions o;
  o.dimension = dimension;
  o.n = n;
  o.phi = 0.5;
  o.lees_edwards = lees_edwards;
  o.le_offset = lees_edwards ? 0.37 : 0.0;  // an offset that is not a multiple of the cell width
  o.seed = 11;
  System s = test::random_system(o);
  for (std::size_t i = 0; i < s.particles.size(); ++i) s.box.wrap(s.particles.x[i], s.particles.v[i]);
  return s;
}

void rates(benchmark::State& state, std::size_t n) {
  const double items = static_cast<double>(n) * static_cast<double>(state.iterations());
  state.SetItemsProcessed(static_cast<std::int64_t>(items));  // items_per_second = particles/s
  state.counters["N"] = static_cast<double>(n);
  state.SetComplexityN(static_cast<std::int64_t>(n));
}

void BM_CellListBuild(benchmark::State& state, int dimension) {
  const std::size_t n = static_cast<std::size_t>(state.range(0));
  System s = prepared(dimension, n);
  const double cutoff = 2.0 * s.particles.max_radius() + kSkin;
  CellList cells;
  for (auto _ : state) {
    cells.build(s.box, s.particles.x, cutoff, dimension);
    benchmark::DoNotOptimize(cells.begin(0));
    benchmark::ClobberMemory();
  }
  state.counters["cells"] = cells.cells();
  rates(state, n);
}

// The rebuild as a run does it: histories of the current pairs carried over to the new list.
void BM_VerletRebuild(benchmark::State& state, int dimension, bool lees_edwards) {
  const std::size_t n = static_cast<std::size_t>(state.range(0));
  System s = prepared(dimension, n, lees_edwards);
  VerletList list(kSkin);
  std::vector<Vec3> history;
  list.build(s.box, s.particles.x, s.particles.radius, dimension, &history);
  // Give every pair in contact a tangential history, as a sheared packing has.
  const auto& pairs = list.pairs();
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const double rs = s.particles.radius[pairs[k].first] + s.particles.radius[pairs[k].second];
    if (s.box.separation(s.particles.x[pairs[k].first], s.particles.x[pairs[k].second]).norm() < rs)
      history[k] = Vec3(1e-3, 2e-3, 0.0);
  }
  for (auto _ : state) {
    list.build(s.box, s.particles.x, s.particles.radius, dimension, &history);
    benchmark::DoNotOptimize(list.pairs().data());
    benchmark::ClobberMemory();
  }
  state.counters["pairs/particle"] = static_cast<double>(list.pairs().size()) / static_cast<double>(n);
  rates(state, n);
}

void BM_BruteForce(benchmark::State& state, int dimension) {
  const std::size_t n = static_cast<std::size_t>(state.range(0));
  System s = prepared(dimension, n);
  std::size_t found = 0;
  for (auto _ : state) {
    const auto pairs = brute_force_contacts(s.box, s.particles.x, s.particles.radius);
    found = pairs.size();
    benchmark::DoNotOptimize(pairs.data());
  }
  state.counters["contacts/particle"] = static_cast<double>(found) / static_cast<double>(n);
  rates(state, n);
}

// N from 1e3 to ~1e5, a factor of about 3 apart, so the fit has five points over two decades.
void sizes(benchmark::internal::Benchmark* b) {
  for (int n : {1000, 3000, 10000, 30000, 100000}) b->Arg(n);
  b->Unit(benchmark::kMicrosecond)->Complexity();
}
void small_sizes(benchmark::internal::Benchmark* b) {
  for (int n : {1000, 2000, 4000, 8000}) b->Arg(n);
  b->Unit(benchmark::kMillisecond)->Complexity(benchmark::oNSquared);
}

}  // namespace

BENCHMARK_CAPTURE(BM_CellListBuild, 3d, 3)->Apply(sizes);
BENCHMARK_CAPTURE(BM_CellListBuild, 2d, 2)->Apply(sizes);
BENCHMARK_CAPTURE(BM_VerletRebuild, 3d, 3, false)->Apply(sizes);
BENCHMARK_CAPTURE(BM_VerletRebuild, 3d_lees_edwards, 3, true)->Apply(sizes);
BENCHMARK_CAPTURE(BM_VerletRebuild, 2d, 2, false)->Apply(sizes);
BENCHMARK_CAPTURE(BM_BruteForce, 3d, 3)->Apply(small_sizes);
BENCHMARK_CAPTURE(BM_BruteForce, 2d, 2)->Apply(small_sizes);
