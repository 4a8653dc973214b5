// SPDX-License-Identifier: MIT
// The wall pass evaluates only the particles that can reach a wall before the list's next rebuild
// (core/forces/wall_candidates.hpp). The brute-force neighbour mode evaluates every particle
// every step, with the same pairs in the same order, so the two must give bit-identical
// trajectories: a particle the set leaves out that would have touched changes the run.
#include <gtest/gtest.h>

#include <string>

#include "core/integrate/verlet.hpp"
#include "core/scene/build.hpp"
#include "core/scene/embedded.hpp"

using namespace demcheck;

// The CI dry drum (640 grains, a turning cylinder and two plane end caps, gravity), 4000 steps
// from its generated packing: the grains fall onto the cylinder, and the list is rebuilt tens of
// times while they roll and slide on it.
TEST(WallCandidates, DrumRunIsBitIdenticalToEvaluatingEveryParticle) {
  std::string text;
  for (const auto& e : embedded_scenes())
    if (e.name == "golden_drum_3d_dry_ci") text = e.text;
  ASSERT_FALSE(text.empty());
  System a = build_system(load_scene_text(text, "drum.yaml"));
  System b = build_system(load_scene_text(text, "drum.yaml"));
  b.neighbor_mode = NeighborMode::BruteForce;
  ASSERT_EQ(a.walls.size(), 3u);
  VelocityVerlet va(a), vb(b);
  va.setup();
  vb.setup();
  double wall_force = 0;
  for (int k = 0; k < 4000; ++k) {
    va.step();
    vb.step();
    wall_force += a.walls[0].force.norm();
    ASSERT_EQ(a.walls[0].force, b.walls[0].force) << "step " << k;
  }
  EXPECT_GT(a.list.builds(), 10) << "too few rebuilds: the candidate sets would hardly change";
  EXPECT_GT(wall_force, 0.0) << "the grains never reached the cylinder";
  for (std::size_t i = 0; i < a.particles.size(); ++i) {
    ASSERT_EQ(a.particles.x[i], b.particles.x[i]) << "particle " << i;
    ASSERT_EQ(a.particles.v[i], b.particles.v[i]) << "particle " << i;
  }
}
