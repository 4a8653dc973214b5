// SPDX-License-Identifier: MIT
// Pair lubrication (core/forces/lubrication.hpp): the resistance functions' exact limits for equal
// spheres, and the head-on squeeze of two spheres against its closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "core/forces/lubrication.hpp"
#include "core/integrate/verlet.hpp"
#include "core/scene/build.hpp"
#include "core/util/input_error.hpp"

using namespace demcheck;

// Equal spheres (beta = 1): the squeeze term tends to the two-sphere Reynolds result
// (3/2) pi eta a^2 / h, with the next term 6 pi eta a (9/40) ln(a/h), so A_sq h / ((3/2) pi eta a^2)
// = 1 + (9/10) (h/a) ln(a/h) + O(h^2 ln h); the shear term is exactly pi eta a ln(a/h) (its h ln h
// coefficient 16 - 45 + 58 - 45 + 16 vanishes); the pump term 8 pi eta a^3 (1/5 + 47/250 h/a) ln(a/h).
TEST(Lubrication, EqualSpheresHaveTheReynoldsSqueezeAndTheLogarithmicShear) {
  const double eta = 0.3, a = 0.5;
  for (double x : {1e-6, 1e-4, 1e-2}) {
    const double h = x * a, L = std::log(1.0 / x);
    const LubricationCoefficients c = lubrication_coefficients(eta, a, a, h);
    const double reynolds = 1.5 * M_PI * eta * a * a / h;
    EXPECT_NEAR(c.squeeze / reynolds, 1.0 + 0.9 * x * L + 3.0 / 112.0 * 4.0 * x * x * L, 1e-12);
    EXPECT_NEAR(c.shear, M_PI * eta * a * L, 1e-12 * c.shear);
    EXPECT_NEAR(c.pump, 8.0 * M_PI * eta * a * a * a * (0.2 + 47.0 / 250.0 * x) * L, 1e-12 * c.pump);
  }
}

namespace {
// Two spheres of radius a = 0.5 (m = pi/6) on the x axis, gap h0 = 0.02 (x0 = 0.04 < h_max = 0.05),
// closing at 0.01, no gravity, eta = 1e-3: the squeeze stops them before h_min.
std::string pair_scene(double dt, double duration = 20) {
  return "scene: squeeze\ndimension: 3\ndomain: {size: [6, 4, 4]}\n"
         "particles:\n  list: [{position: [2.49, 2, 2], radius: 0.5, velocity: [0.005, 0, 0]},"
         " {position: [3.51, 2, 2], radius: 0.5, velocity: [-0.005, 0, 0]}]\n"
         "contact:\n  normal: {law: linear, stiffness: 2000, restitution: 0.5}\n"
         "forces: [{lubrication: {viscosity: 0.001}}]\n"
         "time: {dt: " + std::to_string(dt) + ", duration: " + std::to_string(duration) + "}\n";
}

// v(h) from m* dv = -A_sq(h) dh (v = dh/dt; head-on, so no shear or pump):
// v - v0 = -(6 pi eta a^2 / m*) [G(x) - G(x0)], x = h/a,
// G(x) = c1 ln x + c2 (x - x ln x) + c3 (x^2/4 - x^2 ln(x) / 2), c1 = 1/4, c2 = 9/40, c3 = 3/112.
double closed_form_v(double eta, double a, double m_eff, double v0, double x0, double x) {
  const auto G = [](double y) {
    return 0.25 * std::log(y) + 9.0 / 40.0 * (y - y * std::log(y)) + 3.0 / 112.0 * (0.25 * y * y - 0.5 * y * y * std::log(y));
  };
  return v0 - 6.0 * M_PI * eta * a * a / m_eff * (G(x) - G(x0));
}

struct Squeezed {
  double h, v, v_closed, p_total;
};
Squeezed squeeze(double dt, double duration) {
  System s = build_system(load_scene_text(pair_scene(dt, duration), "squeeze.yaml"));
  VelocityVerlet vv(s);
  vv.setup();
  const long steps = std::lround(duration / dt);
  for (long k = 0; k < steps; ++k) vv.step();
  const Particles& p = s.particles;
  const double h = (p.x[1] - p.x[0]).norm() - 1.0;
  const double m_eff = 0.5 * p.mass[0];
  Squeezed out;
  out.h = h;
  out.v = p.v[1].x() - p.v[0].x();
  out.v_closed = closed_form_v(1e-3, 0.5, m_eff, -0.01, 0.04, h / 0.5);
  out.p_total = (p.mass[0] * p.v[0] + p.mass[1] * p.v[1]).norm();
  return out;
}
}  // namespace

// At t = 2 the pair has closed 70 % of its gap and still closes at 0.4 v0. The dashpot-velocity
// estimate of the Consistent scheme is O(dt^2), so the error in v(h) is of order (dt gamma)^2 |v0|
// with gamma = A_sq / m* <= 2 along the path: 1.6e-7 at dt = 2e-3 (tolerance 2e-7), a quarter of it
// at 1e-3; halving dt must cut the error at least to 0.6 of it. Run on to t = 20 the pair stops
// (v within 1e-8 of the closed form's, which tends to 0) above h_min.
TEST(Lubrication, HeadOnSqueezeFollowsTheClosedFormApproach) {
  const Squeezed coarse = squeeze(2e-3, 2.0), fine = squeeze(1e-3, 2.0);
  ASSERT_LT(fine.h, 0.3 * 0.02) << "the pair must have closed most of its gap";
  ASSERT_GT(std::fabs(fine.v), 0.3 * 0.01) << "and still be closing";
  EXPECT_NEAR(coarse.v, coarse.v_closed, 2e-7);
  EXPECT_NEAR(fine.v, fine.v_closed, 5e-8);
  const double ec = std::fabs(coarse.v - coarse.v_closed), ef = std::fabs(fine.v - fine.v_closed);
  std::printf("squeeze at t = 2: h = %.6g, v = %.9g (closed form %.9g); error %.3g at dt = 2e-3, %.3g at 1e-3\n",
              fine.h, fine.v, fine.v_closed, ec, ef);
  if (ec > 1e-12) {
    EXPECT_LT(ef, 0.6 * ec) << "errors " << ec << " and " << ef;
  }
  EXPECT_LT(fine.p_total, 1e-15) << "F_j = -F_i: the pair's momentum stays zero";
  const Squeezed stop = squeeze(1e-3, 20.0);
  EXPECT_GT(stop.h, 0.001 * 0.5) << "stopped above h_min, where the closed form holds";
  EXPECT_NEAR(stop.v, stop.v_closed, 1e-8);
  EXPECT_GT(stop.h, 0.0) << "the squeeze alone stops the pair before contact";
}

TEST(Lubrication, TooLargeAStepATooShortSkinAndBadCutoffsAreRefused) {
  std::string text = pair_scene(1e-3);
  text.replace(text.find("viscosity: 0.001"), 16, "viscosity: 10");
  try {
    build_system(load_scene_text(text, "s.yaml"));
    ADD_FAILURE() << "eta = 10 at h_min = 1e-3 a needs dt ~ 1e-5";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("lubrication's stability limit"), std::string::npos) << e.what();
  }
  std::string skin = pair_scene(1e-3) + "neighbor: {skin: 0.01}\n";
  try {
    build_system(load_scene_text(skin, "s.yaml"));
    ADD_FAILURE() << "a skin of 0.01 misses gaps up to 0.025";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("skin"), std::string::npos) << e.what();
  }
  std::string cut = pair_scene(1e-3);
  cut.replace(cut.find("viscosity: 0.001"), 16, "viscosity: 0.001, h_min: 0.1, h_max: 0.05");
  try {
    load_scene_text(cut, "s.yaml");
    ADD_FAILURE() << "h_max below h_min";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("h_max"), std::string::npos) << e.what();
  }
}
