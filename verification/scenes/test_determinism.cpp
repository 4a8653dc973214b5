// SPDX-License-Identifier: MIT
// The same binary, scene and seed give bit-identical H5MD particle data (design.md §4), whatever
// the thread count (core/util/threads.hpp); a different seed gives a different packing.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <utility>

#include "core/integrate/run.hpp"
#include "core/io/h5md_reader.hpp"
#include "core/scene/embedded.hpp"
#include "core/util/threads.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

using namespace demcheck;

namespace {
std::vector<Snapshot> run_to(const std::string& text, const std::string& path, int threads = 1) {
  set_threads(threads);
  set_parallel_minimum(512);  // the scenes' 1000 particles split (the default threshold is higher)
  RunOptions o;
  o.progress = false;
  o.output_file = path;
  Scene sc = load_scene_text(text, "det.yaml");
  sc.xdmf = false;
  run_scene(sc, o);
  set_threads(1);
  set_parallel_minimum(kParallelMinimum);
  return read_h5md(path);
}
const char* kScene = R"(scene: det
dimension: 2
domain: {size: [20, 20], periodic: [x, z], lees_edwards: {shear_rate: 0.2}}
particles: {count: 150, diameter: {mean: 1.0, spread: 0.2}, seed: SEED, initial_velocity: {affine_shear: true, temperature: 0.05}}
contact:
  normal: {law: linear, stiffness: 2000, restitution: 0.1}
  tangential: {law: history, friction: 0.4}
time: {dt_over_tc: 0.02, steps: 1500}
output: {every: 0.2}
)";
std::string with_seed(const char* s) {
  std::string t = kScene;
  t.replace(t.find("SEED"), 4, s);
  return t;
}
}  // namespace

TEST(Determinism, SameSceneAndSeedGiveBitIdenticalOutput) {
  const std::string dir = ::testing::TempDir();
  const auto a = run_to(with_seed("5"), dir + "/det_a.h5");
  const auto b = run_to(with_seed("5"), dir + "/det_b.h5");
  const auto c = run_to(with_seed("6"), dir + "/det_c.h5");
  ASSERT_GT(a.size(), 5u);
  ASSERT_EQ(a.size(), b.size());
  std::size_t contacts = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    ASSERT_EQ(a[k].position, b[k].position) << "frame " << k;
    ASSERT_EQ(a[k].velocity, b[k].velocity) << "frame " << k;
    ASSERT_EQ(a[k].omega, b[k].omega) << "frame " << k;
    ASSERT_EQ(a[k].contacts.size(), b[k].contacts.size()) << "frame " << k;
    for (std::size_t q = 0; q < a[k].contacts.size(); ++q) ASSERT_EQ(a[k].contacts[q].force, b[k].contacts[q].force);
    contacts += a[k].contacts.size();
  }
  EXPECT_GT(contacts, 0u) << "no contacts: the comparison would miss the force loop";
  EXPECT_NE(a.back().position, c.back().position) << "the seed must matter";
}

namespace {
// Every frame equal byte for byte: positions, velocities, spins, and the contact forces. Returns
// the number of contacts compared; reports only the first difference (the arrays are long).
std::size_t expect_same_frames(const std::vector<Snapshot>& a, const std::vector<Snapshot>& b, const std::string& what) {
  EXPECT_EQ(a.size(), b.size()) << what;
  std::size_t contacts = 0;
  for (std::size_t k = 0; k < std::min(a.size(), b.size()); ++k) {
    const auto first_diff = [](const std::vector<Vec3>& u, const std::vector<Vec3>& v) -> long {
      if (u.size() != v.size()) return 0;
      for (std::size_t i = 0; i < u.size(); ++i)
        if (u[i] != v[i]) return static_cast<long>(i);
      return -1;
    };
    for (const auto& [field, d] : {std::pair<const char*, long>{"position", first_diff(a[k].position, b[k].position)},
                                   {"velocity", first_diff(a[k].velocity, b[k].velocity)},
                                   {"omega", first_diff(a[k].omega, b[k].omega)}})
      if (d >= 0) {
        ADD_FAILURE() << what << ": frame " << k << " differs first in " << field << " of particle " << d;
        return contacts;
      }
    if (a[k].contacts.size() != b[k].contacts.size()) {
      ADD_FAILURE() << what << ": frame " << k << " has " << a[k].contacts.size() << " against " << b[k].contacts.size() << " contacts";
      return contacts;
    }
    for (std::size_t q = 0; q < a[k].contacts.size(); ++q)
      if (a[k].contacts[q].force != b[k].contacts[q].force) {
        ADD_FAILURE() << what << ": frame " << k << " differs first in the force of contact " << q;
        return contacts;
      }
    contacts += a[k].contacts.size();
  }
  return contacts;
}

// The golden 2D shear cell (glued rough walls, pressure-controlled damped top wall, history
// contacts) with the viscous drag of the suspensions, shortened: every threaded loop of a step
// (kick, drift, skin check, the pair pass in lanes with its cross pairs, drag) is exercised, and the contact-collecting
// output steps go through the one-thread path in between.
std::string wall_cell() {
  std::string t;
  for (const auto& e : embedded_scenes())
    if (e.name == "golden_dry_shear_2d_ci") t = e.text;
  EXPECT_FALSE(t.empty());
  t.replace(t.find("duration: 100"), 13, "duration: 6");
  t.replace(t.find("every: 0.5"), 10, "every: 1.0");
  return t + "forces: [{viscous_drag: {viscosity: 0.1}}]\n";
}

// 3D Hertz spheres settling under gravity onto a plane floor with a moving plane lid: the threaded
// particle-wall pass and its ordered sum onto the walls.
const char* kSettling = R"(scene: settle3d
dimension: 3
domain: {size: [14, 14, 14], periodic: [x, y]}
particles: {count: 700, diameter: {mean: 1.0, spread: 0.1}, seed: 4, initial_velocity: {temperature: 0.1}}
contact:
  normal: {law: hertz, stiffness: 20000, restitution: 0.5}
  tangential: {law: history, friction: 0.5}
forces: [{gravity: [0, 0, -1]}]
walls:
  - {type: plane, name: floor, normal: [0, 0, 1], point: [0, 0, 0]}
  - {type: plane, name: lid, normal: [0, 0, -1], point: [0, 0, 14], velocity: [0.2, 0, 0]}
time: {dt_over_tc: 0.02, duration: 6}
output: {every: 1.0, contacts: true}
)";
}  // namespace

TEST(Determinism, ThreadCountDoesNotChangeTheOutput) {
  if (!threads_available()) GTEST_SKIP() << "built without OpenMP: one thread only";
  set_parallel_minimum(512);
  ASSERT_GE(1000u, parallel_minimum()) << "the scenes must be large enough for the loops to split";
  set_parallel_minimum(kParallelMinimum);
  const std::string dir = ::testing::TempDir();
  for (const auto& [name, text] : {std::pair<std::string, std::string>{"wall cell", wall_cell()},
                                   std::pair<std::string, std::string>{"settling", kSettling}}) {
    const auto one = run_to(text, dir + "/thr_1.h5", 1);
    ASSERT_GT(one.size(), 4u) << name;
    for (int n : {2, 3}) {
      const auto many = run_to(text, dir + "/thr_n.h5", n);
      const std::string what = name + ", " + std::to_string(n) + " threads";
      EXPECT_GT(expect_same_frames(one, many, what), 0u) << "no contacts: the comparison would miss the force loop";
    }
    EXPECT_NE(one.front().position, one.back().position) << name << ": the particles must move";
  }
}

// OpenMP may give a region fewer threads than asked (OMP_THREAD_LIMIT, OMP_DYNAMIC, or a region
// inside an active one, as here). The pair pass then still has threads() lanes to run; every
// lane must run, or their pairs lose their forces.
TEST(Determinism, ATeamSmallerThanAskedGivesTheSameOutput) {
  if (!threads_available()) GTEST_SKIP() << "built without OpenMP: one thread only";
  // The settling scene's first 0.6 time units, grains colliding as they fall. (Short: every
  // region inside another costs libgomp a team of its own, some 50 times a plain loop's time.)
  std::string text = kSettling;
  text.replace(text.find("duration: 6"), 11, "duration: 0.6");
  text.replace(text.find("every: 1.0"), 10, "every: 0.1");
  const std::string dir = ::testing::TempDir();
  const auto one = run_to(text, dir + "/team_1.h5", 1);
  std::vector<Snapshot> starved;
#ifdef _OPENMP
  // Inside an active region (two threads, one of them running the scene) with one active level
  // allowed, every region of the run gets a team of one.
  const int levels = omp_get_max_active_levels();
  omp_set_max_active_levels(1);
#pragma omp parallel num_threads(2)
#pragma omp single
  starved = run_to(text, dir + "/team_n.h5", 3);  // three lanes, a team of one
  omp_set_max_active_levels(levels);
#endif
  EXPECT_GT(expect_same_frames(one, starved, "3 lanes on a team of 1"), 100u) << "too few contacts to exercise the lanes";
}
