// SPDX-License-Identifier: MIT
// Fixed, deterministic workloads for the instruction-count regression gate (ci/perf-gate): each
// one is set up, then its measured part runs inside demcheck_perf_measured(), which the gate has
// callgrind collect alone (--collect-atstart=no --toggle-collect=demcheck_perf_measured), so
// set-up, scene parsing and process start-up are not counted. Same binary, same input: the same
// instruction count on any load.
//   demcheck_perf --list        the workload names
//   demcheck_perf NAME          run one (prints its wall time; the time is not what is gated)
#include <chrono>
#include <cstdio>
#include <cstring>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/forces/contacts.hpp"
#include "core/integrate/verlet.hpp"
#include "core/scene/build.hpp"
#include "core/scene/embedded.hpp"
#include "verification/support/random_config.hpp"

using namespace demcheck;

// The measured region. extern "C", never inlined and never cloned (GCC would otherwise call a
// demcheck_perf_measured.constprop.0 from some workloads): callgrind finds it by this plain name.
#if defined(__GNUC__) && !defined(__clang__)
#define DEMCHECK_PERF_REGION __attribute__((noinline, noipa))
#else
#define DEMCHECK_PERF_REGION __attribute__((noinline))
#endif
extern "C" DEMCHECK_PERF_REGION void demcheck_perf_measured(const std::function<void()>& body) {
  body();
  asm volatile("" ::: "memory");
}

namespace {

std::string embedded(const std::string& name) {
  for (const auto& e : embedded_scenes())
    if (e.name == name) return e.text;
  return {};
}

System random(int dimension, std::size_t n, bool hertz, bool friction) {
  test::ConfigOptions o;
  o.dimension = dimension;
  o.n = n;
  o.phi = 0.5;
  o.hertz = hertz;
  o.friction = friction;
  o.seed = 17;
  System s = test::random_system(o);
  for (std::size_t i = 0; i < s.particles.size(); ++i) s.box.wrap(s.particles.x[i], s.particles.v[i]);
  return s;
}

// Verlet-list rebuilds (cells, pair test, sort, history carry-over) of a random system.
void rebuilds(int dimension, std::size_t n, int times) {
  System s = random(dimension, n, false, true);
  VerletList list(0.2);
  std::vector<Vec3> hist;
  list.build(s.box, s.particles.x, s.particles.radius, dimension, &hist);
  for (Vec3& h : hist) h = Vec3(1e-3, 0.0, 2e-3);
  demcheck_perf_measured([&] {
    for (int k = 0; k < times; ++k) list.build(s.box, s.particles.x, s.particles.radius, dimension, &hist);
  });
}

// Force passes over a random system whose list and histories VelocityVerlet::setup made.
void force_passes(bool hertz, bool friction, int times) {
  System s = random(3, 4000, hertz, friction);
  VelocityVerlet vv(s);
  vv.setup();
  const auto forces = make_contact_forces(s);
  demcheck_perf_measured([&] {
    for (int k = 0; k < times; ++k) forces->compute(s, nullptr);
  });
}

// Velocity-Verlet steps of an embedded scene from its start.
void steps(const std::string& scene, int times) {
  System s = build_system(load_scene_text(embedded(scene), "embedded:" + scene));
  VelocityVerlet vv(s);
  vv.setup();
  demcheck_perf_measured([&] {
    for (int k = 0; k < times; ++k) vv.step(nullptr, true);  // as the run loop steps between reads
    vv.complete_kick();
  });
}

struct Workload {
  const char* name;
  std::function<void()> run;
};

// Sized for about 1-4 s each under callgrind on the CI machine (50-100x slower than native).
const std::vector<Workload>& workloads() {
  static const std::vector<Workload> w = {
      {"rebuild_3d_n4000_x4", [] { rebuilds(3, 4000, 4); }},
      {"rebuild_2d_n4000_x4", [] { rebuilds(2, 4000, 4); }},
      {"force_linear_history_n4000_x20", [] { force_passes(false, true, 20); }},
      {"force_hertz_history_n4000_x20", [] { force_passes(true, true, 20); }},
      {"force_linear_n4000_x20", [] { force_passes(false, false, 20); }},
      {"step_shear3d_le_x100", [] { steps("shear3d_le", 100); }},
      {"step_default2d_x400", [] { steps("default", 400); }},
      {"step_shear2d_walls_x200", [] { steps("shear2d_walls", 200); }},
  };
  return w;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s --list | NAME\n", argv[0]);
    return 2;
  }
  if (std::strcmp(argv[1], "--list") == 0) {
    for (const Workload& w : workloads()) std::printf("%s\n", w.name);
    return 0;
  }
  for (const Workload& w : workloads())
    if (w.name == std::string(argv[1])) {
      const auto t0 = std::chrono::steady_clock::now();
      w.run();
      std::printf("%s: %.3f s (set-up included)\n", w.name,
                  std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      return 0;
    }
  std::fprintf(stderr, "%s: no workload '%s' (--list names them)\n", argv[0], argv[1]);
  return 2;
}
