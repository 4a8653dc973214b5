// SPDX-License-Identifier: MIT
// Drums against the real LAMMPS: the core's turning cylinder and end caps become rotating LAMMPS
// regions under fix wall/gran/region (core/lammps/translate_deck.cpp). With the linear law the
// translation is exact, so a grain rolling on the turning wall and cap, in 3D and in 2D (where the
// rotation maps to LAMMPS's -z), and a small 3D drum follow LAMMPS to round-off.
//
// Tolerance: the rows' own "same algorithm" bound, 1e-8 relative. The one source of difference
// besides the order of floating-point operations is LAMMPS's angular velocity of a region, the
// difference (theta_n - theta_{n-1}) / dt of theta_n = omega n dt, whose rounding is about
// eps n relative: 1e-12 after 6000 steps, grown by the rolling contacts to the measured 1e-11 ..
// 1e-9. A many-grain drum is chaotic: its difference, 3e-13 at step 600, grows by about two
// decades per 400 steps after that, so its particle check stays early.
#include <gtest/gtest.h>

#include <functional>
#include <iostream>

#include "core/lammps/compare.hpp"
#include "verification/lammps/lammps_test_util.hpp"

namespace demcheck {
namespace {

using namespace testing_lammps;

CrosscheckReport run(const std::string& yaml, const ScratchDir& dir, std::int64_t check_step,
                     const std::function<void(LammpsDeck&)>& edit = {}) {
  CrosscheckOptions o;
  o.dir = dir.str();
  o.lmp = kLmp;
  o.check_step = check_step;
  o.edit_deck = edit;
  CrosscheckReport r = crosscheck_lammps(scene(yaml), o);
  std::cout << r.table();
  for (const std::string& n : r.notes) std::cout << "  note: " << n << "\n";
  return r;
}

const char* kContact = R"(
contact:
  normal: {law: linear, stiffness: 20000, damping: lammps_gamman, gamman: 30}
  tangential: {law: history, friction: 0.5, damping: lammps_gammat, gammat: 15, convention: lammps}
)";

// One sphere pressed by gravity into the bottom of a drum and against its front cap, both
// turning at 0.2 about +y: it is carried up, rolls back, and spins about x against the cap.
std::string rolling_3d() {
  return std::string(R"(
scene: roll-cap-3d
dimension: 3
domain: {size: [11, 3, 11]}
particles:
  list:
    - {position: [6.0, 0.7, 1.2], velocity: [0, 0, -0.5], radius: 0.5}
forces: [{gravity: [0, -0.3, -1]}]
walls:
  - {type: cylinder, name: drum, axis: [0, 1, 0], point: [5.5, 0, 5.5], radius: 5, rotation_rate: 0.2}
  - {type: plane, name: cap, normal: [0, 1, 0], point: [5.5, 0, 5.5], rotation_rate: 0.2}
time: {dt: 0.001, duration: 6, scheme: lammps}
)") + kContact;
}

TEST(CrosscheckDrum, GrainRollingOnTheTurningWallAndCapAgreesToRoundOff) {
  if (!have_lmp()) GTEST_SKIP() << kLmp << " not installed";
  ScratchDir dir;
  const CrosscheckReport r = run(rolling_3d(), dir, 6000);
  EXPECT_EQ(r.kind, "particles");
  EXPECT_TRUE(r.passed()) << r.table();
  EXPECT_LT(find_row(r, "max |x_core - x_LAMMPS|").difference, 1e-8);  // measured 6.5e-10
  EXPECT_LT(find_row(r, "max R |w_core - w_LAMMPS|").difference, 1e-8);
}

// The test can fail: a rotation axis written with the wall's angular velocity as its length
// (LAMMPS multiplies the rate by the axis as given) turns the walls 5 times slower.
TEST(CrosscheckDrum, ANonUnitRotationAxisIsCaught) {
  if (!have_lmp()) GTEST_SKIP() << kLmp << " not installed";
  ScratchDir dir;
  const CrosscheckReport r = run(rolling_3d(), dir, 6000, [](LammpsDeck& d) {
    for (std::size_t k; (k = d.input.find(" 0 1 0 units box")) != std::string::npos;)
      d.input.replace(k, 16, " 0 0.2 0 units box");
  });
  EXPECT_FALSE(r.passed());
  EXPECT_GT(find_row(r, "max |x_core - x_LAMMPS|").difference, 1e-3);
}

// 2D: the core's rotation about +y is LAMMPS's about -z (the reflection y <-> z).
TEST(CrosscheckDrum, DiskRollingInA2dDrumAgreesToRoundOff) {
  if (!have_lmp()) GTEST_SKIP() << kLmp << " not installed";
  ScratchDir dir;
  const CrosscheckReport r = run(std::string(R"(
scene: roll-2d
dimension: 2
domain: {size: [11, 11]}
particles:
  shape: disk
  list:
    - {position: [6.0, 1.2], velocity: [0.3, -0.5], radius: 0.5}
forces: [{gravity: [0, -1]}]
walls:
  - {type: cylinder, name: drum, point: [5.5, 5.5], radius: 5, rotation_rate: 0.4}
time: {dt: 0.001, duration: 6, scheme: lammps}
)") + kContact, dir, 6000);
  EXPECT_TRUE(r.passed()) << r.table();
  EXPECT_LT(find_row(r, "max |v_core - v_LAMMPS|").difference, 1e-8);  // measured 1.9e-10
  EXPECT_TRUE(slurp(dir.str() + "/lammps/in.lammps").find("rotate v_theta0 5.5 5.5 0 -0 -0 -1") != std::string::npos);
}

// 110 spheres in a drum of radius 5 d with turning caps, 8000 steps: particle level after the
// first wall contacts (step 600), bulk level over the second half.
TEST(CrosscheckDrum, SmallDrumAgreesAtParticleAndBulkLevel) {
  if (!have_lmp()) GTEST_SKIP() << kLmp << " not installed";
  ScratchDir dir;
  const CrosscheckReport r = run(std::string(R"(
scene: drum-crosscheck
dimension: 3
domain: {size: [11, 3, 11]}
particles: {count: 110, diameter: {mean: 1.0}, seed: 5}
forces: [{gravity: [0, 0, -1]}]
walls:
  - {type: cylinder, name: drum, axis: [0, 1, 0], point: [5.5, 0, 5.5], radius: 5, rotation_rate: 0.2}
  - {type: plane, name: cap_front, normal: [0, 1, 0], point: [5.5, 0, 5.5], rotation_rate: 0.2}
  - {type: plane, name: cap_back, normal: [0, -1, 0], point: [5.5, 3, 5.5], rotation_rate: -0.2}
time: {dt: 0.001, duration: 8, scheme: lammps}
)") + kContact, dir, 600);
  EXPECT_EQ(r.kind, "bulk");
  EXPECT_TRUE(r.passed()) << r.table();
  EXPECT_LT(find_row(r, "max |x_core - x_LAMMPS|").difference, 1e-10);  // measured 3.3e-13
  for (const char* q : {"phi", "P^c", "T,", "mu,"}) EXPECT_EQ(find_row(r, q).verdict, "pass") << q;
}

}  // namespace
}  // namespace demcheck
