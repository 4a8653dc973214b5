// SPDX-License-Identifier: MIT
// Overdamped dynamics (core/integrate/overdamped.hpp), the eta_f -> infinity suspension, against
// the scheme's exact recursions: two overlapping grains pushed apart through the drag, and a lone
// grain carried by the imposed flow.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/integrate/verlet.hpp"
#include "core/scene/build.hpp"
#include "core/util/input_error.hpp"

using namespace demcheck;

namespace {
// Disks (2D, d = 1) in a Lees-Edwards box 20 x 20 sheared at gdot, eta_f = 1, k = 2000,
// frictionless unless `tangential` says otherwise.
std::string scene(const std::string& particles, double gdot, const std::string& extra = "") {
  return "scene: od\ndimension: 2\ndomain: {size: [20, 20], periodic: [x, z], lees_edwards: {shear_rate: " +
         std::to_string(gdot) + "}}\nparticles:\n  list: " + particles +
         "\ncontact:\n  normal: {law: linear, stiffness: 2000, restitution: 0.1}\n" + extra +
         "forces: [{viscous_drag: {viscosity: 1.0}}]\ntime: {scheme: overdamped, dt: 2e-5, steps: 200}\n";
}
}  // namespace

// Two disks on the box's mid-height (U = 0 there) overlapping by delta0 = 0.01: each moves at
// k delta / (3 pi eta d) away from the other, so delta_{n+1} = delta_n (1 - dt r) with
// r = 2 k / (3 pi eta d) = 424 (dt r = 0.0085): after 200 steps exact to round-off (positions ~10
// move by ~1e-5 a step, 200 ulp(10) ~ 4e-13 per grain: tolerance 1e-12 on delta ~ 1.8e-3), and
// within N (dt r)^2 / 2 = 0.0072 (relative) of exp(-r t), tolerance 0.01. The dashpots are off:
// the restitution in the scene plays no part.
TEST(Overdamped, OverlappingPairSeparatesAtTheDragRate) {
  const double gdot = 0.05;
  System s = build_system(load_scene_text(
      scene("[{position: [9.505, 10], radius: 0.5}, {position: [10.495, 10], radius: 0.5}]", gdot), "od.yaml"));
  EXPECT_EQ(s.model.linear.c_sqrt, 0.0);
  EXPECT_TRUE(s.terms.empty()) << "the drag is the dynamics, not a force term";
  VelocityVerlet vv(s);
  vv.setup();
  const double r = 2.0 * 2000.0 / (3.0 * M_PI * 1.0 * 1.0), dt = s.dt;
  for (int k = 0; k < 200; ++k) vv.step();
  const double delta = 1.0 - (s.particles.x[1] - s.particles.x[0]).norm();
  const double exact = 0.01 * std::pow(1.0 - dt * r, 200);
  ASSERT_GT(exact, 1e-3) << "the pair must still overlap for the check to mean something";
  EXPECT_NEAR(delta, exact, 1e-12);
  EXPECT_NEAR(delta / (0.01 * std::exp(-r * 200 * dt)), 1.0, 0.01);
  // They stay on the mid-height line and spin with the fluid, gdot / 2.
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_NEAR(s.particles.x[i].z(), 10.0, 1e-12);
    EXPECT_NEAR(s.particles.omega[i].y(), 0.5 * gdot, 1e-12);
  }
}

// A lone disk at z = 14 (4 above the middle) moves with U = gdot (z - z_mid) exactly.
TEST(Overdamped, LoneGrainFollowsTheImposedFlow) {
  const double gdot = 0.05;
  System s = build_system(load_scene_text(scene("[{position: [3, 14], radius: 0.5}]", gdot), "od.yaml"));
  VelocityVerlet vv(s);
  vv.setup();
  for (int k = 0; k < 200; ++k) vv.step();
  EXPECT_NEAR(s.particles.v[0].x(), gdot * 4.0, 1e-12);
  EXPECT_NEAR(s.particles.x[0].x(), 3.0 + gdot * 4.0 * 200 * s.dt, 1e-12);
  EXPECT_NEAR(s.particles.v[0].z(), 0.0, 1e-15);
}

TEST(Overdamped, WithoutDragOrWithATooLargeStepIsRefused) {
  const std::string one = "[{position: [3, 14], radius: 0.5}]";
  std::string no_drag = scene(one, 0.05);
  no_drag.replace(no_drag.find("forces: [{viscous_drag: {viscosity: 1.0}}]\n"), 43, "");
  try {
    load_scene_text(no_drag, "od.yaml");
    ADD_FAILURE() << "overdamped without a drag";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("viscous_drag"), std::string::npos) << e.what();
  }
  std::string big = scene(one, 0.05);
  big.replace(big.find("dt: 2e-5"), 8, "dt: 2e-3");
  try {
    build_system(load_scene_text(big, "od.yaml"));
    ADD_FAILURE() << "dt r = 0.85 > 0.5 must be refused";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("overdamped contact relaxation"), std::string::npos) << e.what();
  }
}
