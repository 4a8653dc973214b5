// SPDX-License-Identifier: MIT
// The near list's refilter split over threads (VerletList::refresh_near, core/neighbor/verlet_list.cpp):
// each thread compacts a chunk of the pair range in place and the chunks are moved together, and
// each clears the histories of its chunk's pairs that left near(). The result must be the one pass
// of one thread, entry for entry, whatever the thread count: the contact pass walks near() in that
// order, and its sums are bit-identical only if the list is.
#include <gtest/gtest.h>

#include <random>

#include "core/util/threads.hpp"
#include "verification/support/random_config.hpp"

using namespace demcheck;

namespace {
struct Refiltered {
  std::vector<std::uint32_t> near;
  std::vector<Vec3> history;
};

// A list built on a random packing and filtered once, then the particles displaced (so that pairs
// leave and enter near()), every listed pair given a nonzero history, and the list refiltered on
// `threads` threads.
Refiltered refilter(int threads, std::size_t* before = nullptr) {
  test::ConfigOptions o;
  o.n = 3000;
  o.seed = 17;
  System s = test::random_system(o);
  VerletList list(0.3);
  std::vector<Vec3> history;
  list.build(s.box, s.particles.x, s.particles.radius, 3, &history);
  list.refresh_near(s.box, s.particles.x, s.particles.radius, &history);
  if (before) *before = list.near().size();
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-0.1, 0.1);
  for (Vec3& x : s.particles.x) x += Vec3(u(rng), u(rng), u(rng));
  for (std::size_t k = 0; k < history.size(); ++k) history[k] = Vec3(1.0 + k, 2.0, 3.0);
  list.needs_rebuild(s.box, s.particles.x, s.particles.radius);  // marks the refilter due
  set_threads(threads);
  set_parallel_minimum(512);
  list.refresh_near(s.box, s.particles.x, s.particles.radius, &history);
  set_parallel_minimum(kParallelMinimum);
  set_threads(1);
  return {list.near(), history};
}
}  // namespace

TEST(NearRefilter, ThreadsGiveTheOnePassList) {
  std::size_t before = 0;
  const Refiltered one = refilter(1, &before);
  // The displacements (up to 0.17 d against a near skin of 0.1 d) must move pairs both ways.
  ASSERT_GT(one.near.size(), 1000u);
  ASSERT_NE(one.near.size(), before);
  std::size_t cleared = 0;
  for (const Vec3& h : one.history) cleared += h.isZero(0.0) ? 1 : 0;
  ASSERT_GT(cleared, 0u) << "no pair left near(): the history clearing would go untested";
  if (!threads_available()) GTEST_SKIP() << "built without OpenMP: one thread only";
  for (int t : {2, 3}) {
    const Refiltered many = refilter(t);
    EXPECT_EQ(many.near, one.near) << t << " threads";
    ASSERT_EQ(many.history.size(), one.history.size());
    std::size_t differ = 0;
    for (std::size_t k = 0; k < one.history.size(); ++k) differ += many.history[k] == one.history[k] ? 0 : 1;
    EXPECT_EQ(differ, 0u) << t << " threads: histories cleared differently";
  }
}
