// SPDX-License-Identifier: MIT
// The shear-cell drive (core/integrate/wall_drive.hpp): a glued wall under constant confining
// pressure and a constant mean shear rate between two glued walls.
#include <gtest/gtest.h>

#include <cmath>

#include "core/integrate/verlet.hpp"
#include "core/integrate/wall_drive.hpp"
#include "core/scene/build.hpp"
#include "core/util/input_error.hpp"
#include "verification/support/group_com.hpp"

using namespace demcheck;
using demcheck::test::group_com_z;

namespace {

std::string cell(const std::string& top_extra, const std::string& drive, const std::string& packing = "") {
  return "scene: cell\ndimension: 2\ndomain: {size: [20, 40], periodic: [x]}\n"
         "particles: {shape: disk, count: 60, diameter: {mean: 1.0, spread: 0.2}, seed: 2" +
         packing +
         "}\n"
         "contact:\n  normal: {law: linear, stiffness: 2000, restitution: 0.1}\n"
         "  tangential: {law: history, friction: 0.4}\n"
         "walls:\n  - {type: glued, side: bottom, thickness: 3.0}\n"
         "  - {type: glued, side: top, thickness: 3.0" +
         top_extra + "}\n" + drive + "time: {dt_over_tc: 0.02, steps: 10}\n";
}


}  // namespace

// Before the top wall reaches the grains (packed near the bottom), it falls under the constant
// force P A: z(t) = z0 - (P A / 2M) t^2, which velocity Verlet integrates exactly (constant force),
// so the tolerance is round-off of z ~ 40 (1e-12). Its grains move rigidly with it.
TEST(WallDrive, PressureWallFallsFreelyUnderPA) {
  const std::string text = cell(", pressure: 2.5", "", ", packing: {method: random, region: {lo: [0, 3], hi: [20, 9]}}");
  System s = build_system(load_scene_text(text, "cell"));
  ASSERT_EQ(s.groups.size(), 2u);
  const RigidGroup& top = s.groups[1];
  ASSERT_GT(top.pressure, 0);
  const double area = s.box.length.x() * s.box.length.y(), a = 2.5 * area / top.mass;
  const double z0 = group_com_z(s, 1), g0 = top.z;
  EXPECT_NEAR(g0, z0, 1e-12);
  VelocityVerlet vv(s);
  vv.setup();
  const int n = 400;
  for (int k = 0; k < n; ++k) vv.step();
  const double t = n * s.dt;
  ASSERT_GT(group_com_z(s, 1) - 3.0, 9.0 + 1.0) << "the wall reached the grains: the test would not be free fall";
  EXPECT_NEAR(s.groups[1].z, z0 - 0.5 * a * t * t, 1e-12 * z0);
  EXPECT_NEAR(group_com_z(s, 1), z0 - 0.5 * a * t * t, 1e-11 * z0);
  EXPECT_NEAR(s.groups[1].velocity.z(), -a * t, 1e-12 * a * t);
  EXPECT_EQ(s.groups[0].velocity.z(), 0.0);  // the bottom wall has no pressure: it stays put
}

// With damping c the half kicks are v <- v + h (-P A - c v) / M (h = dt/2, explicit), so after 2n
// half kicks from rest v = v_inf (1 - (1 - h c/M)^(2n)) exactly, v_inf = -P A / c: the landing
// speed is capped at P A / c. The tolerance is round-off (1e-12). The continuous solution
// v_inf (1 - exp(-gamma t)), gamma = c/M: per step (1 - h gamma)^2 = exp(-gamma dt - (gamma dt)^2/4 ...),
// so after gamma t = 3.3 with gamma dt = 0.008 the exponent is off by gamma t gamma dt / 4 = 7e-3 and
// v by e^(-3.3) 7e-3 = 3e-4 of v_inf: tolerance 1e-3.
TEST(WallDrive, DampedPressureWallApproachesTheTerminalSpeedPAOverC) {
  const std::string text =
      cell(", pressure: 2.5, damping: 300", "", ", packing: {method: random, region: {lo: [0, 3], hi: [20, 9]}}");
  System s = build_system(load_scene_text(text, "cell"));
  const RigidGroup& top = s.groups[1];
  ASSERT_DOUBLE_EQ(top.damping, 300.0);
  const double area = s.box.length.x() * s.box.length.y(), v_inf = -2.5 * area / 300.0;
  const double h = s.dt / 2, q = 1 - h * 300.0 / top.mass;
  VelocityVerlet vv(s);
  vv.setup();
  const int n = 400;
  for (int k = 0; k < n; ++k) vv.step();
  ASSERT_GT(group_com_z(s, 1) - 3.0, 9.0 + 1.0) << "the wall reached the grains";
  EXPECT_NEAR(s.groups[1].velocity.z(), v_inf * (1 - std::pow(q, 2 * n)), 1e-12 * std::fabs(v_inf));
  const double t = n * s.dt, gamma = 300.0 / top.mass;
  ASSERT_GT(gamma * t, 3.0) << "the test should reach the terminal speed";
  EXPECT_NEAR(s.groups[1].velocity.z(), v_inf * (1 - std::exp(-gamma * t)), 1e-3 * std::fabs(v_inf));
}

// The drive holds the mean shear rate: v_x = -/+ gdot H / 2 with H the gap between the walls'
// centres of mass, at every step as H changes (1e-12: H recomputed from the grains here).
TEST(WallDrive, MeanShearRateFollowsTheGap) {
  System s = build_system(load_scene_text(cell(", pressure: 1.0", "drive: {mean_shear_rate: 0.2}\n"), "cell"));
  ASSERT_TRUE(s.drive.active());
  VelocityVerlet vv(s);
  vv.setup();
  double h_first = 0;
  for (int k = 0; k < 3000; ++k) {
    vv.step();
    if (k == 0) h_first = group_com_z(s, 1) - group_com_z(s, 0);
  }
  // The wall moved since (so the test follows a changing gap), and the speeds match the gap at the
  // start of the last step: the gap then is the current one minus the last step's z motion
  // (taken here with v_z at the end of the step instead of mid-step: an error of dt^2 a_z / 2,
  // far below the 1e-6 h allowed).
  const double h = group_com_z(s, 1) - group_com_z(s, 0) - s.dt * s.groups[1].velocity.z();
  EXPECT_GT(std::fabs(h - h_first), 0.5);
  EXPECT_NEAR(s.groups[1].velocity.x(), 0.5 * 0.2 * h, 1e-6 * h);
  EXPECT_NEAR(s.groups[0].velocity.x(), -s.groups[1].velocity.x(), 1e-15);
  for (std::size_t i = 0; i < s.particles.size(); ++i)
    if (!s.particles.is_free(i)) {
      EXPECT_EQ(s.particles.v[i], s.groups[s.particles.group[i]].velocity);
    }
}

// Contradictory or incomplete drive settings are refused with the key named.
TEST(WallDrive, BadSettingsAreRefused) {
  auto refused = [](const std::string& text, const std::string& needle) {
    try {
      load_scene_text(text, "cell");
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
      return;
    }
    ADD_FAILURE() << "accepted: " << needle;
  };
  refused(cell(", velocity: [1.0, 0]", "drive: {mean_shear_rate: 0.2}\n"), "mean_shear_rate");
  refused(cell(", mass: 3.0", ""), "mass");
  refused(cell(", damping: 3.0", ""), "damping");
  refused(cell(", pressure: 1.0, velocity: [0, 0.5]", ""), "velocity");
  refused("scene: c\ndimension: 2\ndomain: {size: [20, 40], periodic: [x]}\n"
          "particles: {shape: disk, count: 10, diameter: {mean: 1.0}}\n"
          "contact: {normal: {law: linear, stiffness: 2000, restitution: 0.1}}\n"
          "walls:\n  - {type: glued, side: bottom}\ndrive: {mean_shear_rate: 0.2}\n"
          "time: {dt_over_tc: 0.02, steps: 10}\n",
          "one glued wall on each side");
}
