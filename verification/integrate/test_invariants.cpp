// SPDX-License-Identifier: MIT
// Property tests of the integrator where no closed form exists (design.md §7): momentum
// conservation, time reversibility, exact free fall, 2D confinement, bit-identical reruns.
#include <gtest/gtest.h>

#include <cmath>

#include <fmt/format.h>

#include "core/forces/gravity.hpp"
#include "core/scene/build.hpp"
#include "core/integrate/verlet.hpp"
#include "verification/support/random_config.hpp"

using namespace demcheck;

namespace {
Vec3 momentum(const System& s) {
  Vec3 m = Vec3::Zero();
  for (std::size_t i = 0; i < s.particles.size(); ++i) m += s.particles.mass[i] * s.particles.v[i];
  return m;
}
double momentum_scale(const System& s) {
  double m = 0;
  for (std::size_t i = 0; i < s.particles.size(); ++i) m += s.particles.mass[i] * s.particles.v[i].norm();
  return m;
}
}  // namespace

// Every pair force acts equally and oppositely, so total momentum in a periodic box changes only by
// round-off: a few ulps of the summed |m v| per step. Tolerance: 1e-13 of that sum per step.
TEST(Invariants, MomentumIsConservedToRoundOffInPeriodicBoxes) {
  for (int dim : {2, 3})
    for (bool le : {false, true}) {
      test::ConfigOptions o;
      o.dimension = dim;
      o.lees_edwards = le;
      o.seed = 5 + dim;
      System s = test::random_system(o);
      VelocityVerlet vv(s);
      vv.setup();
      const Vec3 p0 = momentum(s);
      const double scale = momentum_scale(s);
      const int steps = 500;
      double fsum = 0, fscale = 0;
      for (int k = 0; k < steps; ++k) {
        vv.step();
        Vec3 f = Vec3::Zero();
        for (const Vec3& fi : s.particles.f) {
          f += fi;
          fscale = std::max(fscale, fi.norm());
        }
        fsum = std::max(fsum, f.norm());
      }
      // Under Lees-Edwards a particle crossing z is remapped with v_x -= gdot Lz (LAMMPS remap v),
      // which changes the lab-frame momentum by design; what must hold is the pair antisymmetry,
      // sum_i F_i = 0 at every step (round-off: 1e-13 of the largest force times N).
      EXPECT_LT(fsum, 1e-13 * fscale * s.particles.size()) << "dim " << dim << " LE " << le;
      if (!le) {
        EXPECT_LT((momentum(s) - p0).norm(), 1e-13 * scale * steps) << "dim " << dim;
      }
      EXPECT_GT(s.list.builds(), 1);
    }
}

// Velocity Verlet is time-reversible for velocity-independent forces: N steps forward, reverse
// the velocities, N steps forward again gives back the start. Frictionless, undamped linear
// contacts in a periodic box started from a non-overlapping packing with thermal velocities
// (about 10 collisions per particle over the run). Round-off (1e-16) is amplified by the chaos of
// the collisions; 1e-9 of a diameter leaves that margin while a non-reversible scheme (e.g. a
// first-order Euler kick) misses by about dt v = 1e-3.
TEST(Invariants, UndampedFrictionlessDynamicsIsTimeReversible) {
  for (int dim : {2, 3}) {
    const std::string text = fmt::format(R"(scene: reversibility
dimension: {}
domain: {{size: {}, periodic: {}}}
particles: {{count: 300, diameter: {{mean: 1.0, spread: 0.2}}, seed: 9, initial_velocity: {{temperature: 1.0}}}}
contact: {{normal: {{law: linear, stiffness: 1000, damping: none}}}}
time: {{dt_over_tc: 0.02, steps: 1}}
)", dim, dim == 2 ? "[25, 25]" : "[10, 10, 10]", dim == 2 ? "[x, z]" : "[x, y, z]");
    System s = build_system(load_scene_text(text, "reversibility"));
    VelocityVerlet vv(s);
    vv.setup();
    const std::vector<Vec3> x0 = s.particles.x;
    const int n = 1000;
    long touching = 0;
    for (int k = 0; k < n; ++k) {
      vv.step();
      for (const Pair& q : s.list.pairs()) {
        const double rs = s.particles.radius[q.first] + s.particles.radius[q.second];
        touching += s.box.separation(s.particles.x[q.first], s.particles.x[q.second]).norm() < rs;
      }
    }
    for (auto& v : s.particles.v) v = -v;
    VelocityVerlet back(s);
    back.setup();
    for (int k = 0; k < n; ++k) back.step();
    double err = 0;
    for (std::size_t i = 0; i < x0.size(); ++i) err = std::max(err, s.box.separation(s.particles.x[i], x0[i]).norm());
    EXPECT_LT(err, 1e-9) << "dim " << dim;
    EXPECT_GT(touching, 50 * n / 10) << "too few contacts: the test would not exercise the contact forces";
  }
}

// Constant force: velocity Verlet is exact, z(t) = z0 + v0 t - g t^2 / 2. Tolerance: 1e-12
// relative (accumulated round-off of 10^4 additions).
TEST(Invariants, FreeFallIsExactToRoundOff) {
  System s;
  s.dimension = 3;
  s.box.length = Vec3(100, 100, 1e6);
  add_particle(s.particles, Vec3(50, 50, 5e5), 0.5, 1.0, Shape::Sphere, -1, Vec3(0.1, 0, 3.0));
  s.terms.push_back(std::make_unique<Gravity>(Vec3(0, 0, -9.81)));
  s.dt = 1e-3;
  VelocityVerlet vv(s);
  vv.setup();
  const int n = 10000;
  for (int k = 0; k < n; ++k) vv.step();
  const double t = n * s.dt;
  EXPECT_NEAR(s.particles.x[0].z(), 5e5 + 3.0 * t - 0.5 * 9.81 * t * t, 1e-12 * 5e5);
  EXPECT_NEAR(s.particles.v[0].z(), 3.0 - 9.81 * t, 1e-12 * 100);
  EXPECT_NEAR(s.particles.x[0].x(), 50 + 0.1 * t, 1e-12 * 50);
}

// 2D scenes move in x-z: the y components of position, velocity and force stay exactly zero and the
// angular velocity has only a y component.
TEST(Invariants, TwoDimensionalScenesStayInTheXZPlane) {
  test::ConfigOptions o;
  o.dimension = 2;
  o.periodic_z = false;
  System s = test::random_system(o);
  VelocityVerlet vv(s);
  vv.setup();
  for (int k = 0; k < 300; ++k) vv.step();
  for (std::size_t i = 0; i < s.particles.size(); ++i) {
    ASSERT_EQ(s.particles.x[i].y(), 0.0);
    ASSERT_EQ(s.particles.v[i].y(), 0.0);
    ASSERT_EQ(s.particles.omega[i].x(), 0.0);
    ASSERT_EQ(s.particles.omega[i].z(), 0.0);
  }
}

// Same configuration, same binary: bit-identical trajectories.
TEST(Invariants, RerunsAreBitIdentical) {
  test::ConfigOptions o;
  o.lees_edwards = true;
  System a = test::random_system(o), b = test::random_system(o);
  VelocityVerlet va(a), vb(b);
  va.setup();
  vb.setup();
  for (int k = 0; k < 300; ++k) {
    va.step();
    vb.step();
  }
  for (std::size_t i = 0; i < a.particles.size(); ++i) {
    ASSERT_EQ(a.particles.x[i], b.particles.x[i]);
    ASSERT_EQ(a.particles.omega[i], b.particles.omega[i]);
  }
}

// Under Lees-Edwards a particle that crosses z is remapped (v_x -= gdot Lz) when the list is
// rebuilt; the velocities the dashpots see must be taken after that remap, or every contact of a
// crossing particle sees a relative velocity off by gdot Lz for one step. Check at every step that
// the dashpot velocity stays within a force kick of the particle's velocity (a missed remap is off
// by gdot Lz = 20 here).
TEST(Invariants, DashpotVelocitiesFollowTheLeesEdwardsRemap) {
  const std::string text = R"(scene: remap
dimension: 2
domain: {size: [20, 20], periodic: [x, z], lees_edwards: {shear_rate: 1.0}}
particles: {count: 150, diameter: {mean: 1.0, spread: 0.2}, seed: 3, initial_velocity: {affine_shear: true, temperature: 0.1}}
contact: {normal: {law: linear, stiffness: 2000, restitution: 0.5}}
time: {dt_over_tc: 0.02, steps: 1}
)";
  System s = build_system(load_scene_text(text, "remap"));
  VelocityVerlet vv(s);
  vv.setup();
  const long builds0 = s.list.builds();
  double worst = 0;
  for (int k = 0; k < 2000; ++k) {
    vv.step();
    for (std::size_t i = 0; i < s.particles.size(); ++i)
      worst = std::max(worst, (s.v_force[i] - s.particles.v[i]).norm());
  }
  EXPECT_GT(s.list.builds(), builds0 + 5) << "no rebuilds: no remap was exercised";
  EXPECT_LT(worst, 2.0) << "a dashpot velocity missed the Lees-Edwards remap";
}
