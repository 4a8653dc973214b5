// SPDX-License-Identifier: MIT
// Stability on stiff and extreme cases (verification.md §5): each case either runs correctly or
// stops with a message that names the numbers, the particle, the step and the likely cause.
#include <gtest/gtest.h>

#include <cmath>

#include "core/integrate/run.hpp"
#include "core/scene/build.hpp"
#include "core/scene/scene.hpp"
#include "core/verify/cases.hpp"
#include "core/verify/stability_map.hpp"

using namespace demcheck;

namespace {
const char* kShear = R"(scene: stability
dimension: 2
domain: {size: [24, 24], periodic: [x, z], lees_edwards: {shear_rate: 0.1}}
particles: {count: 300, diameter: {mean: 1.0, spread: 0.2}, seed: 4, initial_velocity: {affine_shear: true, temperature: 0.01}}
contact:
  normal: {law: linear, stiffness: 2000, restitution: 0.1}
  tangential: {law: history, friction: 0.4}
time: {dt: 0.0006, steps: 3000}
)";
std::string sub(std::string s, const std::string& a, const std::string& b) {
  const auto k = s.find(a);
  EXPECT_NE(k, std::string::npos) << a;
  return k == std::string::npos ? s : s.replace(k, a.size(), b);
}
}  // namespace

TEST(Stability, StiffnessTimesTenThousandAtFixedDtIsRefused) {
  RunOptions o;
  o.progress = false;
  EXPECT_NO_THROW(run_scene(load_scene_text(kShear, "s.yaml"), o));
  try {
    build_system(load_scene_text(sub(kShear, "stiffness: 2000", "stiffness: 2e7"), "s.yaml"));
    FAIL() << "k x 1e4 at the same dt puts dt*omega at 100x the limit";
  } catch (const SceneError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("stability limit"), std::string::npos) << m;
    EXPECT_NE(m.find("dt * omega_max"), std::string::npos) << m;
  }
}

TEST(Stability, ExtremeRestitutionsKeepTheirValue) {
  const double rho = closed::unit_mass_density;
  for (double e : {0.01, 0.999}) {
    ImpactSetup u;
    u.model = linear_model(1e4, e);
    u.rho1 = u.rho2 = rho;
    u.dt = closed::linear_tc(1e4, 0.5, e) / 100;
    const ImpactResult r = run_impact(u);
    ASSERT_TRUE(r.separated) << "e = " << e;
    // Second-order scheme at t_c/100: 1e-4 absolute (see the work-precision table).
    EXPECT_NEAR(normal_restitution(u, r), e, 1e-4) << "e = " << e;
  }
}

TEST(Stability, FrictionZeroAndHundredShearWithoutBlowUp) {
  for (const char* mu : {"law: none", "law: history, friction: 100"}) {
    const std::string text = sub(kShear, "law: history, friction: 0.4", mu);
    RunOptions o;
    o.progress = false;
    const RunResult r = run_scene(load_scene_text(text, "s.yaml"), o);
    EXPECT_EQ(r.steps, 3000) << mu;
  }
}

TEST(Stability, ImpactSpeedTimesHundredStopsOnTheOverlapNamingParticlesAndStep) {
  // Hertz pair whose dt was chosen at v = 1 (dt_over_tc 0.02, impact_speed 1), hit at v = 100:
  // delta_max/R grows as v^{4/5} from 0.02 to 0.8, past the 0.2 limit.
  const std::string text = R"(scene: fast
dimension: 3
domain: {size: [8, 8, 8], origin: [-4, -4, -4]}
particles:
  list:
    - {position: [-0.6, 0, 0], velocity: [50, 0, 0], radius: 0.5}
    - {position: [0.6, 0, 0], velocity: [-50, 0, 0], radius: 0.5}
contact: {normal: {law: hertz, stiffness: 300, restitution: 0.5}}
time: {dt_over_tc: 0.02, impact_speed: 1.0, steps: 400}
)";
  RunOptions o;
  o.progress = false;
  try {
    run_scene(load_scene_text(text, "fast.yaml"), o);
    FAIL() << "a 0.8 R overlap must stop the run";
  } catch (const StabilityError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("particles 0 and 1"), std::string::npos) << m;
    EXPECT_NE(m.find("step "), std::string::npos) << m;
    EXPECT_NE(m.find("Likely cause"), std::string::npos) << m;
  }
}

TEST(Stability, TheRunReportsItsDeepestOverlapAsTheClosedFormGivesIt) {
  // A head-on linear pair, relative speed v = 2, e = 0.5: the overlap is the damped oscillator's,
  // delta(t) = (v/w_d) exp(-zeta w0 t) sin(w_d t), whose maximum is
  //   delta_max = (v/w0) exp(-zeta/sqrt(1 - zeta^2) atan(sqrt(1 - zeta^2)/zeta)),
  // w0 = sqrt(k/m*), zeta = -ln e / sqrt(pi^2 + ln^2 e) (physics.md 1.2).
  const std::string text = R"(scene: pair
dimension: 3
domain: {size: [8, 8, 8], origin: [-4, -4, -4]}
particles:
  list:
    - {position: [-0.6, 0, 0], velocity: [1, 0, 0], radius: 0.5}
    - {position: [0.6, 0, 0], velocity: [-1, 0, 0], radius: 0.5}
contact: {normal: {law: linear, stiffness: 1000, restitution: 0.5}}
time: {dt_over_tc: 0.002, steps: 2500}
)";
  const Scene sc = load_scene_text(text, "pair.yaml");
  const System sys = build_system(sc);
  const double m = 0.5 * sys.particles.mass[0], w0 = std::sqrt(1000 / m);
  const double le = std::log(0.5), zeta = -le / std::sqrt(M_PI * M_PI + le * le), root = std::sqrt(1 - zeta * zeta);
  const double expected = 2.0 / w0 * std::exp(-zeta / root * std::atan(root / zeta)) / 0.5;  // over the radius
  RunOptions o;
  o.progress = false;
  const RunResult r = run_scene(sc, o);
  // dt = t_c/500: the sampled peak is low by (w_d dt)^2 / 8 = 2e-5 and the scheme's error is of
  // order (w dt)^2 = 4e-5 (measured 7e-7 relative); 1e-3 bounds both
  EXPECT_NEAR(r.deepest_overlap, expected, 1e-3 * expected);
  // at the peak's time: the contact starts when the 0.2 gap has closed at speed 2, t = 0.1
  EXPECT_NEAR(r.deepest_time, 0.1 + std::atan(root / zeta) / (w0 * root), 2 * sys.dt);
}

TEST(Stability, SmallParticleDeepInsideALargeOneIsCaughtAtTheStart) {
  const std::string text = R"(scene: inside
dimension: 3
domain: {size: [10, 10, 10], origin: [-5, -5, -5]}
particles:
  list:
    - {position: [0, 0, 0], radius: 1.0}
    - {position: [0.3, 0, 0], velocity: [0, 0.5, 0], radius: 0.1}
contact: {normal: {law: linear, stiffness: 1000, restitution: 0.5}}
time: {dt_over_tc: 0.02, steps: 100}
)";
  RunOptions o;
  o.progress = false;
  try {
    run_scene(load_scene_text(text, "inside.yaml"), o);
    FAIL() << "an overlap of 8 radii must be refused";
  } catch (const StabilityError& e) {
    EXPECT_NE(std::string(e.what()).find("step 0: particles 0 and 1"), std::string::npos) << e.what();
  }
}

TEST(Stability, NonFiniteStateNamesTheParticle) {
  Scene sc = load_scene_text(kShear, "s.yaml");
  TimestepInfo ti;
  System s = build_system(sc, &ti);
  s.particles.v[17].x() = std::nan("");
  try {
    check_stability(s, 0.2, 1e9, ti);
    FAIL();
  } catch (const StabilityError& e) {
    EXPECT_NE(std::string(e.what()).find("particle 17"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("non-finite"), std::string::npos) << e.what();
  }
}

// The stability map's classes, each from a real run (core/verify/stability_map.hpp): well inside
// the guard the impact is accurate to the work-precision table's figures (2e-4 at t_c/dt = 100,
// under the 1 % tolerance); at dt/t_c = 0.2 the e error of a heavily damped pair is above 1 %;
// past the undamped Verlet limit (dt omega = 2 at dt/t_c ~ 0.52 for e = 0.1) the pack blows up.
TEST(StabilityMap, CellsAreStableInaccurateAndUnstableWhereTheNumbersSay) {
  const StabilityCell fine = stability_cell(0.01, 1e5, 0.5, 0.01);
  EXPECT_EQ(fine.status, "stable") << fine.detail;
  EXPECT_LT(fine.error, 1e-3) << fine.detail;
  EXPECT_EQ(fine.pack_steps, 4000);
  const StabilityCell coarse = stability_cell(0.2, 1e5, 0.1, 0.01);
  EXPECT_NE(coarse.status, "stable") << coarse.detail;
  EXPECT_GT(coarse.dt_omega, kStabilityLimit) << "past the guard the run-time check would refuse";
  const StabilityCell wild = stability_cell(0.6, 1e3, 0.1, 0.01);
  EXPECT_EQ(wild.status, "unstable") << wild.detail;
  EXPECT_LT(wild.pack_steps, 4000) << "it stopped before the end";
  EXPECT_NE(wild.detail.find("stopped at step"), std::string::npos) << wild.detail;
  // Classification is consistent with the numbers it reports.
  const StabilityMap m = stability_map({0.02, 0.1}, {1e3}, {0.5, 0.9}, 0.01);
  ASSERT_EQ(m.cells.size(), 4u);
  for (const StabilityCell& c : m.cells) {
    if (c.status == "stable") {
      EXPECT_LE(c.error, m.tolerance) << c.detail;
    }
    if (c.status == "inaccurate") {
      EXPECT_GT(c.error, m.tolerance) << c.detail;
    }
  }
}

TEST(Stability, AGrainThatLeavesTheBoxStopsTheRunButTheTopIsOpen) {
  // A grain falls from z = 1 in a box periodic in x with nothing under it: past z = -2r = -1 (at
  // t = 2) it has left the domain, and the run stops naming it. The same grain thrown upwards at 5
  // climbs past the box's top (z = 10) to 13.5 and is still at 13 by t = 6: the top of z is open
  // (vertically unbounded domains), so that run goes on.
  const auto scene = [](const char* velocity) {
    return std::string(R"(scene: leak
dimension: 2
domain: {size: [10, 10], periodic: [x]}
particles:
  list:
    - {position: [5, 1], velocity: )") + velocity + R"(, radius: 0.5}
contact: {normal: {law: linear, stiffness: 1000, restitution: 0.5}}
forces: [{gravity: [0, -1]}]
time: {dt_over_tc: 0.02, duration: 6}
stability: {check_every: 10}
)";
  };
  RunOptions o;
  o.progress = false;
  try {
    run_scene(load_scene_text(scene("[0, 0]"), "leak.yaml"), o);
    FAIL() << "a grain falling out of the box must stop the run";
  } catch (const StabilityError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("particle 0 left the box through its lower z bound"), std::string::npos) << m;
    EXPECT_NE(m.find("glued base"), std::string::npos) << m;
  }
  EXPECT_NO_THROW(run_scene(load_scene_text(scene("[0, 5]"), "up.yaml"), o));
}
