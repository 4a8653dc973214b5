// SPDX-License-Identifier: MIT
// Many grains, the core against the real LAMMPS: a 3D Lees-Edwards shear (triclinic box, fix
// deform) and a 2D shear between glued walls (fix move + fix freeze, x-z -> x-y), each with the
// core's LAMMPS parameterisation: positions after a few hundred steps agree to round-off grown by
// the contacts, and phi, P, T, mu agree within the fluctuations.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "core/lammps/compare.hpp"
#include "verification/lammps/lammps_test_util.hpp"

namespace demcheck {
namespace {

using namespace testing_lammps;

CrosscheckReport run(const std::string& yaml, const ScratchDir& dir, std::int64_t check_step = 0) {
  CrosscheckOptions o;
  o.dir = dir.str();
  o.lmp = kLmp;
  o.check_step = check_step;
  CrosscheckReport r = crosscheck_lammps(scene(yaml), o);
  std::cout << r.table();
  for (const std::string& n : r.notes) std::cout << "  note: " << n << "\n";
  std::cout << "core " << r.core_seconds << " s, LAMMPS " << r.lammps_seconds << " s\n";
  return r;
}

const char* kShear3d = R"(
scene: le-shear-3d-small
dimension: 3
domain: {size: [8, 8, 8], periodic: [x, y, z], lees_edwards: {shear_rate: 0.5}}
particles:
  count: 300
  diameter: {mean: 1.0, spread: 0.1}
  seed: 3
  packing: {method: lattice}
  initial_velocity: {affine_shear: true, temperature: 0.05}
contact:
  normal: {law: linear, stiffness: 20000, damping: lammps_gamman, gamman: 60}
  tangential: {law: history, friction: 0.5, stiffness_ratio: 0.2857142857142857, damping_ratio: 0.5, convention: lammps}
time: {dt_over_tc: 0.02, steps: 800, scheme: lammps}
neighbor: {skin: 0.3}
)";

TEST(CrosscheckBulk, LeesEdwards3dAgreesAtParticleAndBulkLevel) {
  if (!have_lmp()) GTEST_SKIP() << kLmp << " not installed";
  ScratchDir dir;
  const CrosscheckReport r = run(kShear3d, dir);
  EXPECT_EQ(r.kind, "bulk");
  EXPECT_TRUE(r.passed()) << r.table();
  EXPECT_LT(find_row(r, "max |x_core - x_LAMMPS|").difference, 1e-11);
  for (const char* q : {"phi", "P^c", "T,", "mu,", "c_mu"}) EXPECT_EQ(find_row(r, q).verdict, "pass") << q;
}

const char* kWalls2d = R"(
scene: glued-walls-2d-small
dimension: 2
domain: {size: [20, 18], periodic: [x]}
particles:
  shape: disk
  count: 200
  diameter: {mean: 1.0, spread: 0.2}
  seed: 5
  initial_velocity: {temperature: 0.1}
contact:
  normal: {law: linear, stiffness: 2000, damping: lammps_gamman, gamman: 40}
  tangential: {law: history, friction: 0.4, stiffness_ratio: 0.5, convention: lammps}
walls:
  - {type: glued, side: bottom, thickness: 2.0, velocity: [-1.0, 0.0]}
  - {type: glued, side: top, thickness: 2.0, velocity: [1.0, 0.0]}
forces: [{gravity: [0.0, -0.2]}]
time: {dt_over_tc: 0.02, steps: 1200, scheme: lammps}
)";

TEST(CrosscheckBulk, GluedWalls2dAgreesAtParticleAndBulkLevel) {
  if (!have_lmp()) GTEST_SKIP() << kLmp << " not installed";
  ScratchDir dir;
  const CrosscheckReport r = run(kWalls2d, dir);
  EXPECT_EQ(r.kind, "bulk");
  EXPECT_TRUE(r.passed()) << r.table();
  EXPECT_LT(find_row(r, "max |x_core - x_LAMMPS|").difference, 1e-11);
  for (const char* q : {"phi", "P^c", "T,", "mu,"}) EXPECT_EQ(find_row(r, q).verdict, "pass") << q;
}

// 2D Lees-Edwards: LAMMPS's xy tilt (gradient y) is the core's offset (gradient z).
TEST(CrosscheckBulk, LeesEdwards2dParticleLevel) {
  if (!have_lmp()) GTEST_SKIP() << kLmp << " not installed";
  ScratchDir dir;
  const CrosscheckReport r = run(R"(
scene: le-shear-2d-small
dimension: 2
domain: {size: [10, 10], periodic: [x, z], lees_edwards: {shear_rate: 0.5}}
particles:
  count: 60
  diameter: {mean: 1.0, spread: 0.2}
  seed: 11
  initial_velocity: {affine_shear: true, temperature: 0.05}
contact:
  normal: {law: linear, stiffness: 2000, damping: lammps_gamman, gamman: 30}
  tangential: {law: history, friction: 0.4, convention: lammps}
time: {dt_over_tc: 0.02, steps: 2000, scheme: lammps}
)", dir);
  EXPECT_EQ(r.kind, "particles");
  EXPECT_TRUE(r.passed()) << r.table();
  EXPECT_LT(find_row(r, "max |v_core - v_LAMMPS|").difference, 1e-10);
}

}  // namespace
}  // namespace demcheck
