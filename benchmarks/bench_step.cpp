// SPDX-License-Identifier: MIT
// One full velocity-Verlet step (kick, drift, Lees-Edwards advance, skin check and the rebuilds it
// triggers, force pass, kick) of realistic systems built by build_system from the embedded scenes:
// shear3d_le (4000 spheres, 3D Lees-Edwards shear), default (1000 disks, 2D Lees-Edwards) and
// shear2d_walls (2D, glued rough walls). Counter particle_steps/s = N * steps / CPU second.
// The scaling families grow the scenes at constant solid fraction (box edge L ~ N^(1/D)) and at
// constant Lees-Edwards image speed gdot L (gdot ~ 1/L), and report the fitted complexity. At
// constant gdot the streaming speed at the box edge, and with it the rebuild rate of a skin list,
// grows like L: the step then costs O(N^(1 + 1/D)) in any code that rebuilds on displacement
// (docs/benchmarks.md). BM_StepThreads3d: the same on 1 and 2 threads. Not included: run_scene's stability checks and output.
#include <benchmark/benchmark.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

#include "core/integrate/verlet.hpp"
#include "core/scene/build.hpp"
#include "core/scene/embedded.hpp"
#include "core/util/threads.hpp"

namespace {

using namespace demcheck;

std::string embedded(const std::string& name) {
  for (const auto& e : embedded_scenes())
    if (e.name == name) return e.text;
  throw std::runtime_error("no embedded scene " + name);
}

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  if (at == std::string::npos) throw std::runtime_error("scene text lacks '" + from + "'");
  return text.replace(at, from.size(), to);
}

// shear3d_le with N spheres: the 18^3 box scaled by (N/4000)^(1/3), at least big enough for the
// lattice (spacing 1.1 = the largest diameter) to hold N sites; gdot L kept at 1.8.
std::string shear3d(long n) {
  const double sites = std::ceil(std::cbrt(static_cast<double>(n)) - 1e-9);
  const double edge = std::max(18.0 * std::cbrt(n / 4000.0), 1.1 * sites + 0.01);
  std::string t = replace(embedded("shear3d_le"), "count: 4000", fmt::format("count: {}", n));
  t = replace(t, "shear_rate: 0.1", fmt::format("shear_rate: {:.6g}", 0.1 * 18.0 / edge));
  return replace(t, "size: [18, 18, 18]", fmt::format("size: [{:.4f}, {:.4f}, {:.4f}]", edge, edge, edge));
}

// default (2D) with N disks: the 42 x 42 box scaled by (N/1000)^(1/2); gdot L kept at 2.1.
std::string default2d(long n) {
  const double edge = 42.0 * std::sqrt(n / 1000.0);
  std::string t = replace(embedded("default"), "count: 1000", fmt::format("count: {}", n));
  t = replace(t, "shear_rate: 0.05", fmt::format("shear_rate: {:.6g}", 0.05 * 42.0 / edge));
  return replace(t, "size: [42, 42]", fmt::format("size: [{:.4f}, {:.4f}]", edge, edge));
}

void run_steps(benchmark::State& state, const std::string& text, const std::string& name) {
  System s = build_system(load_scene_text(text, name));
  VelocityVerlet vv(s);
  vv.setup();
  const long builds0 = s.list.builds();
  for (auto _ : state) vv.step(nullptr, true);  // as the run loop steps between the states it reads
  vv.complete_kick();
  const double n = static_cast<double>(s.particles.size());
  const double steps = static_cast<double>(state.iterations());
  std::vector<SnapshotContact> contacts;
  vv.step(&contacts);  // outside the timed loop: how many contacts the state has
  state.SetItemsProcessed(static_cast<std::int64_t>(n * steps));
  state.counters["particle_steps/s"] = benchmark::Counter(n * steps, benchmark::Counter::kIsRate);
  state.counters["N"] = n;
  state.counters["contacts/particle"] = static_cast<double>(contacts.size()) / n;
  state.counters["pairs/particle"] = static_cast<double>(s.list.pairs().size()) / n;
  state.counters["rebuilds/1k_steps"] = 1000.0 * static_cast<double>(s.list.builds() - builds0) / steps;
  state.SetComplexityN(static_cast<std::int64_t>(n));
}

void BM_Step(benchmark::State& state, const char* scene) { run_steps(state, embedded(scene), std::string("embedded:") + scene); }
void BM_StepScaling3d(benchmark::State& state) { run_steps(state, shear3d(state.range(0)), "shear3d_le(N)"); }
void BM_StepScaling2d(benchmark::State& state) { run_steps(state, default2d(state.range(0)), "default(N)"); }
// shear3d_le(N) on range(1) threads (core/util/threads.hpp), timed by the wall clock: the speed-up
// against N is the ratio of the two thread counts' particle_steps/s in the same run.
void BM_StepThreads3d(benchmark::State& state) {
  set_threads(static_cast<int>(state.range(1)));
  state.counters["threads"] = threads();
  run_steps(state, shear3d(state.range(0)), "shear3d_le(N)");
  set_threads(1);
}

}  // namespace

// At least 2 s per scene: the list is rebuilt about every 1000 steps of shear3d_le, and the
// average must include a few rebuilds.
BENCHMARK_CAPTURE(BM_Step, shear3d_le, "shear3d_le")->Unit(benchmark::kMicrosecond)->MinTime(2.0);
BENCHMARK_CAPTURE(BM_Step, default2d, "default")->Unit(benchmark::kMicrosecond)->MinTime(2.0);
BENCHMARK_CAPTURE(BM_Step, shear2d_walls, "shear2d_walls")->Unit(benchmark::kMicrosecond)->MinTime(2.0);
BENCHMARK(BM_StepScaling3d)->Arg(1000)->Arg(4000)->Arg(8000)->Arg(32000)->Arg(64000)->Arg(128000)
    ->Unit(benchmark::kMicrosecond)->MinTime(1.0)->Complexity();
BENCHMARK(BM_StepThreads3d)->ArgsProduct({{1000, 4000, 32000}, {1, 2}})->ArgNames({"N", "threads"})
    ->Unit(benchmark::kMicrosecond)->MinTime(1.0)->UseRealTime();
BENCHMARK(BM_StepScaling2d)->Arg(1000)->Arg(4000)->Arg(16000)->Arg(64000)
    ->Unit(benchmark::kMicrosecond)->MinTime(1.0)->Complexity();
