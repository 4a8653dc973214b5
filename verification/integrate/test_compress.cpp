// SPDX-License-Identifier: MIT
// Affine compression of a periodic box (domain.compress, core/integrate/verlet.cpp): the edges go
// linearly to their target and stay there, and positions are remapped with them.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/integrate/verlet.hpp"
#include "core/scene/build.hpp"
#include "core/util/input_error.hpp"

using namespace demcheck;

namespace {
std::string scene(const std::string& extra = "") {
  return "scene: c\ndimension: 2\ndomain: {size: [20, 10], periodic: [x, z], compress: {to: [10, 8], duration: 1.0}}\n"
         "particles:\n  list: [{position: [15, 5], radius: 0.5}]\n"
         "contact:\n  normal: {law: linear, stiffness: 2000, restitution: 0.5}\n" + extra +
         "time: {dt: 0.001, steps: 1500}\n";
}
}  // namespace

// A lone grain at rest at (15, 5) in a 20 x 10 box compressed to 10 x 8 over t = 1: the edges are
// L(t) = L0 + (L1 - L0) t (to round-off of the step count), the grain sits at lo + (x0 - lo) L(t)/L0
// (the remap is exact up to one rounding per step: 1e-12), and from t = 1 on nothing moves.
TEST(Compress, EdgesFollowTheRampAndPositionsAreRemappedAffinely) {
  System s = build_system(load_scene_text(scene(), "c.yaml"));
  VelocityVerlet vv(s);
  vv.setup();
  for (int k = 0; k < 500; ++k) vv.step();
  EXPECT_NEAR(s.box.length.x(), 15.0, 1e-9);
  EXPECT_NEAR(s.box.length.z(), 9.0, 1e-9);
  EXPECT_NEAR(s.particles.x[0].x(), 15.0 * 15.0 / 20.0, 1e-12 * 500);
  EXPECT_NEAR(s.particles.x[0].z(), 5.0 * 9.0 / 10.0, 1e-12 * 500);
  for (int k = 0; k < 1000; ++k) vv.step();
  EXPECT_EQ(s.box.length.x(), 10.0);
  EXPECT_EQ(s.box.length.z(), 8.0);
  EXPECT_NEAR(s.particles.x[0].x(), 7.5, 1e-12 * 1500);
  EXPECT_NEAR(s.particles.x[0].z(), 4.0, 1e-12 * 1500);
  EXPECT_EQ(s.particles.v[0].norm(), 0.0) << "the remap moves positions, not velocities";
}

TEST(Compress, NonPeriodicAxesAndWallsAreRefused) {
  std::string text = scene();
  text.replace(text.find("periodic: [x, z]"), 16, "periodic: [x]");
  try {
    load_scene_text(text, "c.yaml");
    ADD_FAILURE() << "compressing a non-periodic z";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("periodic"), std::string::npos) << e.what();
  }
  try {
    build_system(load_scene_text(scene("walls: [{type: plane, normal: [0, 1], point: [0, 0]}]\n"), "c.yaml"));
    ADD_FAILURE() << "compression with a wall";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("walls"), std::string::npos) << e.what();
  }
}
