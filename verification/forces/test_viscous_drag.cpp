// SPDX-License-Identifier: MIT
// Viscous drag and torque against the imposed affine flow (core/forces/viscous_drag.hpp), on
// grains that touch nothing: their velocity relaxes to U(z) and their spin to gdot/2 at the rates
// 3 pi eta d / m and pi eta d^3 / I, by the scheme's exact recursion.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/forces/viscous_drag.hpp"
#include "core/integrate/verlet.hpp"
#include "core/integrate/wall_drive.hpp"
#include "core/scene/build.hpp"
#include "core/util/input_error.hpp"
#include "verification/support/group_com.hpp"

using namespace demcheck;
using demcheck::test::group_com_z;

namespace {
// Three grains in a tall cell between two glued walls sheared at gdot = 0.4; no pressure, so the
// walls keep their heights and z_mid is fixed. The grains start at rest, far from each other.
std::string cell(const std::string& forces) {
  return "scene: drag\ndimension: 2\ndomain: {size: [30, 40], periodic: [x]}\n"
         "particles: {shape: disk, count: 3, diameter: {mean: 1.0, spread: 0.2}, seed: 3,"
         " packing: {method: random, region: {lo: [0, 12], hi: [30, 28]}}}\n"
         "contact:\n  normal: {law: linear, stiffness: 2000, restitution: 0.1}\n"
         "walls:\n  - {type: glued, side: bottom, thickness: 3.0}\n  - {type: glued, side: top, thickness: 3.0}\n"
         "drive: {mean_shear_rate: 0.4}\n" + forces + "time: {dt_over_tc: 0.02, steps: 10}\n";
}
}  // namespace

// The scheme reads v at the half step, so w_k = v_{k+1/2} - U obeys w_0 = (v_0 - U)(1 - h gamma),
// w_k = w_0 (1 - gamma dt)^k, and the full-step v_n - U = (v_0 - U)(1 - h gamma)^2 (1 - gamma dt)^(n-1)
// (h = dt/2): exact to round-off (1e-12 of |U|). Against exp(-gamma t) the explicit scheme is first
// order: with gamma t ~ 1.9 and gamma dt ~ 1.2e-3 the exponent is off by n (gamma dt)^2 / 2 ~ 1e-3,
// so |v - v_exact| ~ 1e-3 |U| e^(-gamma t) ~ 2e-4 |U| (tolerance 1e-3 |U|).
TEST(ViscousDrag, FreeGrainsRelaxToTheAffineFlowAndItsRotationAtTheStokesRates) {
  const double eta = 0.1;
  System s = build_system(load_scene_text(cell("forces: [{viscous_drag: {viscosity: 0.1}}]\n"), "drag"));
  ASSERT_EQ(s.terms.size(), 1u);
  const double gdot = 0.4, z_mid = 0.5 * (group_com_z(s, 0) + group_com_z(s, 1));
  // U equals the walls' velocities at their centres of mass (the drive's -/+ gdot H / 2).
  apply_shear_drive(s);
  EXPECT_NEAR(affine_flow_x(s, group_com_z(s, 1)), s.groups[1].velocity.x(), 1e-12);
  EXPECT_NEAR(affine_flow_x(s, group_com_z(s, 0)), s.groups[0].velocity.x(), 1e-12);
  std::vector<std::size_t> free;
  for (std::size_t i = 0; i < s.particles.size(); ++i)
    if (s.particles.is_free(i)) free.push_back(i);
  ASSERT_EQ(free.size(), 3u);
  VelocityVerlet vv(s);
  vv.setup();
  const int n = 1500;
  for (int k = 0; k < n; ++k) vv.step();
  const double h = 0.5 * s.dt, t = n * s.dt;
  for (std::size_t i : free) {
    const Particles& p = s.particles;
    const double d = 2 * p.radius[i], u = gdot * (p.x[i].z() - z_mid);
    ASSERT_GT(std::fabs(u), 0.1) << "a grain in the middle would test nothing";
    const double g = 3 * M_PI * eta * d / p.mass[i], gr = M_PI * eta * d * d * d * p.inv_inertia[i];
    const double decay = std::pow(1 - h * g, 2) * std::pow(1 - g * s.dt, n - 1);
    const double decay_r = std::pow(1 - h * gr, 2) * std::pow(1 - gr * s.dt, n - 1);
    EXPECT_NEAR(p.v[i].x(), u * (1 - decay), 1e-12 * std::fabs(u)) << "grain " << i;
    EXPECT_NEAR(p.v[i].z(), 0.0, 1e-15) << "U has no z component";
    EXPECT_NEAR(p.omega[i].y(), 0.5 * gdot * (1 - decay_r), 1e-12 * gdot) << "grain " << i;
    ASSERT_GT(g * t, 1.0);
    EXPECT_NEAR(p.v[i].x(), u * (1 - std::exp(-g * t)), 1e-3 * std::fabs(u)) << "grain " << i;
  }
}

// viscous_drag.from: before that time the drag does nothing (the grains, at rest and touching
// nothing, stay exactly at rest); from it on they relax towards U as above.
TEST(ViscousDrag, ActsOnlyFromItsStartTime) {
  System s = build_system(load_scene_text(cell("forces: [{viscous_drag: {viscosity: 0.1, from: 0.5}}]\n"), "drag"));
  VelocityVerlet vv(s);
  vv.setup();
  const Particles& p = s.particles;
  while (s.time < 0.4) vv.step();
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.is_free(i)) {
      EXPECT_EQ(p.v[i].norm(), 0.0) << "grain " << i << " moved before the drag's start";
    }
  while (s.time < 1.5) vv.step();
  double moving = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.is_free(i)) moving = std::max(moving, std::fabs(p.v[i].x()));
  EXPECT_GT(moving, 0.01) << "after its start the drag pulls the grains towards U";
}

TEST(ViscousDrag, IsRefusedWithoutAShearAndPastItsStabilityLimit) {
  try {
    std::string text = cell("forces: [{viscous_drag: {viscosity: 0.02}}]\n");
    text.replace(text.find("drive: {mean_shear_rate: 0.4}\n"), 30, "");
    load_scene_text(text, "drag");
    ADD_FAILURE() << "drag without an imposed shear was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("needs drive.mean_shear_rate"), std::string::npos) << e.what();
  }
  // eta = 50: gamma = 3 pi 50 d / m ~ 1e3 against dt ~ 6e-4: dt gamma ~ 0.6 for the lightest grain.
  try {
    build_system(load_scene_text(cell("forces: [{viscous_drag: {viscosity: 50}}]\n"), "drag"));
    ADD_FAILURE() << "a drag past its explicit limit was accepted";
  } catch (const SceneError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("viscous drag's stability limit"), std::string::npos) << m;
    EXPECT_NE(m.find("overdamped"), std::string::npos) << m;
  }
  // Without the term named, nothing runs.
  EXPECT_TRUE(build_system(load_scene_text(cell(""), "drag")).terms.empty());
}
