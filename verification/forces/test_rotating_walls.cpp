// SPDX-License-Identifier: MIT
// Cylinder walls and walls that turn about their axis (core/system/walls.hpp): the geometry in
// closed form, and two dynamics checks with closed-form answers.
//  * A sphere set at rest on a surface sliding at U ends up rolling at 2U/7 (classic belt
//    problem). The friction force acts at the contact point, so Q = m v_t + (I/R) omega x n is
//    unchanged by it; Q = 0 at rest, and rolling (v - R omega x n = U) then gives v = U/(1 + mR^2/I)
//    = 2U/7 for a sphere. The scheme updates v and omega with the same F_t, so on a flat wall Q is
//    conserved to round-off every step.
//  * A radial impact on the inside of a large cylinder has the restitution and contact time of the
//    same impact on a plane (R_eff = R_i, m_eff = m_i on every wall).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/integrate/verlet.hpp"
#include "core/scene/build.hpp"
#include "core/scene/embedded.hpp"
#include "core/util/input_error.hpp"

using namespace demcheck;

// The contact pass skips distance() for a grain that surely_apart clears. Its verdict must never
// contradict distance() >= r (else a contact would be lost), even for grains one ulp-scale step
// from the touching shell, and it must clear grains well inside (else it saves nothing).
TEST(RotatingWalls, CylinderPrefilterNeverHidesAContact) {
  Wall w;
  w.shape = Wall::Shape::Cylinder;
  w.normal = Vec3(0.0, 0.6, 0.8);
  w.point = Vec3(20.5, 0.3, 20.5);
  w.radius = 20;
  const Vec3 e1 = w.normal.unitOrthogonal(), e2 = w.normal.cross(e1);
  for (int a = 0; a < 64; ++a) {
    const double phi = 0.1 * a, h = 3.0 * std::sin(0.37 * a);
    for (const double r : {0.45, 0.5, 0.55}) {
      const double shell = w.radius - r;  // a grain this far from the axis just touches
      for (const double rel : {-1e-6, -1e-9, -5e-10, -4e-10, -1e-12, -1e-15, 0.0, 1e-15, 1e-9}) {
        const double rho = shell * (1 + rel);
        const Vec3 x = w.point + h * w.normal + rho * (std::cos(phi) * e1 + std::sin(phi) * e2);
        const bool apart = w.surely_apart(x, r);
        if (apart) {
          EXPECT_GE(w.distance(x), r) << "a contact hidden at rho = shell (1 + " << rel << ")";
        }
        // The margin on rho^2 is 1e-9, so on rho 5e-10: cleared from 1e-9 in, evaluated from 4e-10.
        EXPECT_TRUE(rel > -1e-9 || apart) << "rho = shell (1 + " << rel << ") should be cleared";
        EXPECT_TRUE(rel < -4e-10 || !apart) << "rho = shell (1 + " << rel << ") should be evaluated";
      }
      const Vec3 inside = w.point + h * w.normal + 0.5 * shell * e1;
      EXPECT_TRUE(w.surely_apart(inside, r)) << "a grain half-way to the axis should be cleared";
    }
  }
  Wall plane;
  EXPECT_FALSE(plane.surely_apart(Vec3(0, 0, 5), 0.5));  // planes always take distance()
}

TEST(RotatingWalls, CylinderDistanceNormalAndSurfaceVelocityInClosedForm) {
  Wall w;
  w.shape = Wall::Shape::Cylinder;
  w.normal = Vec3::UnitY();
  w.point = Vec3(1, 0, 2);
  w.center = w.point;
  w.radius = 5;
  w.omega = 0.3 * w.normal;
  Vec3 n;
  // 3 from the axis (the y coordinate does not matter): 2 from the wall, normal towards the axis.
  EXPECT_DOUBLE_EQ(w.distance(Vec3(1 + 3 * 0.6, 7, 2 + 3 * 0.8), n), 2.0);
  EXPECT_NEAR((n - Vec3(-0.6, 0, -0.8)).norm(), 0, 1e-15);
  // Outside the cylinder the distance is negative.
  EXPECT_DOUBLE_EQ(w.distance(Vec3(1, 0, 2 - 6), n), -1.0);
  // omega e_y x (p - c): at the bottom (0, 0, -5) the surface moves along -x at omega R.
  const Vec3 u = w.surface_velocity(Vec3(1, 0, 2 - 5));
  EXPECT_NEAR((u - Vec3(-0.3 * 5, 0, 0)).norm(), 0, 1e-15);
  // A plane turning about its normal through `center`.
  Wall p;
  p.center = Vec3(-10, 0, 0);
  p.omega = Vec3(0, 0, 2);
  EXPECT_NEAR((p.surface_velocity(Vec3(0, 0, 0)) - Vec3(0, 20, 0)).norm(), 0, 1e-15);
  EXPECT_DOUBLE_EQ(p.distance(Vec3(4, 5, 0.25), n), 0.25);
  EXPECT_EQ(n, Vec3::UnitZ());
}

namespace {
// One sphere (d = 1, rho = 1, so m = pi/6, I = m/10) on a wall under gravity g = 1, Hertz with
// e = 0.5 and mu_c = 0.5; the wall's surface at the sphere moves at U = 0.1. The rotation axis is
// 1e5 away, so over the run (the sphere travels about 0.06) the surface velocity under it changes
// by 6e-7 of U, and on the cylinder the restoring slope g x / R_drum changes v by about
// (g / R_drum) T^2 (5/7) / 2 ~ 1.4e-5 of v.
std::string sphere_on(const std::string& wall, const std::string& gravity = "forces: [{gravity: [0, 0, -1]}]\n",
                      const std::string& velocity = "[0, 0, 0]") {
  return "scene: roll\ndimension: 3\ndomain: {size: [4, 4, 4]}\n"
         "particles:\n  list: [{position: [2, 2, 0.5], radius: 0.5, velocity: " + velocity + "}]\n"
         "contact:\n  normal: {law: hertz, stiffness: 8901, restitution: 0.5, poisson_ratio: 0.3}\n"
         "  tangential: {law: history, friction: 0.5}\n" + gravity +
         "walls:\n  - " + wall + "\ntime: {dt_over_tc: 0.02, duration: 2.0, impact_speed: 1.0}\n";
}

struct Rolled {
  Vec3 v;      // mean velocity over the last quarter of the run
  double q_max;  // largest |Q| along the surface over the run (flat walls: round-off)
};

Rolled roll(const std::string& text, const Vec3& n) {
  System s = build_system(load_scene_text(text, "roll.yaml"));
  VelocityVerlet vv(s);
  vv.setup();
  const Particles& p = s.particles;
  const double m = p.mass[0], inertia = 1.0 / p.inv_inertia[0], r = p.radius[0];
  const long steps = static_cast<long>(std::llround(2.0 / s.dt));
  Rolled out{Vec3::Zero(), 0.0};
  long averaged = 0;
  for (long k = 0; k < steps; ++k) {
    vv.step();
    Vec3 q = m * p.v[0] + (inertia / r) * p.omega[0].cross(n);
    q -= q.dot(n) * n;
    out.q_max = std::max(out.q_max, q.norm());
    if (k >= 3 * steps / 4) {
      out.v += p.v[0];
      ++averaged;
    }
  }
  out.v /= static_cast<double>(averaged);
  return out;
}
}  // namespace

// The sliding phase lasts 2U / (7 mu_c g) = 0.057 of the 2.0 run; after it the tangential spring
// rings down through its dashpot. Tolerance 1e-3 of U on the mean rolling velocity: the run-time
// effects above are below 1e-5 of U, the residual ringing averages out over the last 0.5.
TEST(RotatingWalls, SphereOnATurningFloorRollsAtTwoSeventhsOfTheSurfaceSpeed) {
  const double u = 0.1;
  // Floor z = 0 turning at 1e-6 about z through (2 - 1e5, 2, 0): the surface under the sphere
  // moves along +y at 1e-6 * 1e5 = 0.1.
  const Rolled r = roll(sphere_on("{type: plane, normal: [0, 0, 1], point: [0, 0, 0], rotation_rate: 1e-6, "
                                  "center: [-99998, 2, 0]}"),
                        Vec3::UnitZ());
  EXPECT_NEAR(r.v.y(), 2.0 * u / 7.0, 1e-3 * u) << "v = " << r.v.transpose();
  EXPECT_NEAR(r.v.x(), 0.0, 1e-3 * u);
  EXPECT_LT(r.q_max, 1e-12) << "the friction force must not change m v_t + (I/R) omega x n";
  // The same plane, not turning: nothing moves the sphere along the floor.
  const Rolled still = roll(sphere_on("{type: plane, normal: [0, 0, 1], point: [0, 0, 0]}"), Vec3::UnitZ());
  EXPECT_LT(still.v.head<2>().norm(), 1e-12);
}

TEST(RotatingWalls, SphereAtTheBottomOfATurningDrumRollsAtTwoSeventhsOfTheWallSpeed) {
  const double u = 0.1;
  // Drum of radius 1e5 about y through (2, 0, 0.5 + 1e5): its bottom passes z = 0 under the sphere
  // and moves along -x at omega R = 1e-6 * 1e5 = 0.1 (omega e_y x (-R e_z) = -omega R e_x).
  const Rolled r = roll(sphere_on("{type: cylinder, axis: [0, 1, 0], point: [2, 0, 100000], radius: 100000, "
                                  "rotation_rate: 1e-6}"),
                        Vec3::UnitZ());
  EXPECT_NEAR(r.v.x(), -2.0 * u / 7.0, 1e-3 * u) << "v = " << r.v.transpose();
  EXPECT_NEAR(r.v.y(), 0.0, 1e-3 * u);
  // On the curved wall gravity has a component g x / R_drum along the surface, which changes Q by
  // at most m g x_max T / R_drum, x_max = (2/7) U T the distance rolled (6.0e-7 here; the tilt of
  // the normal adds a term of the same order divided by 1e5).
  const double m = M_PI / 6.0, t = 2.0, x_max = 2.0 / 7.0 * u * t;
  EXPECT_LT(r.q_max, m * 1.0 * x_max * t / 1e5);
}

// Radial impact at 1 sqrt(g d) (no gravity) on the inside of a cylinder of radius 1e5, and on the
// plane tangent to it: the overlap geometries differ by delta^2 / (2 R_drum) ~ 1e-10 d, so the
// rebound speeds agree to 1e-9, and both give the constant-restitution target e = 0.5 within the
// 1e-3 the analytic suite allows Hertz at t_c/dt = 50.
TEST(RotatingWalls, RadialImpactOnACylinderHasThePlaneWallsRestitution) {
  const std::string none = "";
  const auto rebound = [&](const std::string& wall) {
    System s = build_system(load_scene_text(sphere_on(wall, none, "[0, 0, -1]"), "impact.yaml"));
    VelocityVerlet vv(s);
    vv.setup();
    for (long k = 0; k < static_cast<long>(std::llround(1.0 / s.dt)); ++k) vv.step();
    return s.particles.v[0].z();
  };
  // The sphere starts at z = 0.5 touching z = 0: move the walls 0.2 below so that it flies first.
  const double plane = rebound("{type: plane, normal: [0, 0, 1], point: [0, 0, -0.2]}");
  const double cyl = rebound("{type: cylinder, axis: [0, 1, 0], point: [2, 0, 99999.8], radius: 100000}");
  EXPECT_NEAR(plane, 0.5, 1e-3);
  EXPECT_NEAR(cyl, plane, 1e-9);
}

TEST(RotatingWalls, BadWallsAreRefusedNamingTheKey) {
  const auto error = [](const std::string& wall) {
    try {
      load_scene_text(sphere_on(wall), "w.yaml");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("<no error>");
  };
  std::string msg = error("{type: cylinder, axis: [0, 1, 0], point: [2, 0, 2]}");
  EXPECT_NE(msg.find("radius"), std::string::npos) << msg;
  msg = error("{type: cylinder, axis: [0, 0, 0], point: [2, 0, 2], radius: 3}");
  EXPECT_NE(msg.find("axis"), std::string::npos) << msg;
  msg = error("{type: plane, normal: [0, 0, 1], point: [0, 0, 0], velocity: [1, 0, 0], rotation_rate: 1}");
  EXPECT_NE(msg.find("not both"), std::string::npos) << msg;
  msg = error("{type: plane, normal: [0, 0, 1], point: [0, 0, 0], center: [1, 1, 0]}");
  EXPECT_NE(msg.find("rotation_rate"), std::string::npos) << msg;
}

// A generated packing never starts a grain in contact with a plane or cylinder wall: the CI drum's
// 640 grains are all inside its cylinder and between its end caps.
TEST(RotatingWalls, GeneratedPackingStartsClearOfEveryWall) {
  std::string text;
  for (const auto& e : embedded_scenes())
    if (e.name == "golden_drum_3d_dry_ci") text = e.text;
  ASSERT_FALSE(text.empty());
  const System s = build_system(load_scene_text(text, "drum.yaml"));
  ASSERT_EQ(s.walls.size(), 3u);
  ASSERT_EQ(s.particles.size(), 640u);
  double closest = 1e300;
  for (std::size_t i = 0; i < s.particles.size(); ++i)
    for (const Wall& w : s.walls) closest = std::min(closest, w.distance(s.particles.x[i]) - s.particles.radius[i]);
  EXPECT_GE(closest, 0.0);
}
