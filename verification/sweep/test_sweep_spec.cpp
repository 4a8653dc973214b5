// SPDX-License-Identifier: MIT
// Sweep files: member expansion (vary product, explicit members, seeds), the overrides applied to
// the base scene, and the errors a user meets first.
#include <gtest/gtest.h>

#include "core/scene/scene.hpp"
#include "core/sweep/sweep_spec.hpp"
#include "core/util/input_error.hpp"

using namespace demcheck;

namespace {
const char* kBase = R"(scene: base
dimension: 2
domain: {size: [12, 16], periodic: [x]}
particles: {shape: disk, count: 60, diameter: {mean: 1.0, spread: 0.2}, seed: 5}
contact:
  normal: {law: linear, stiffness: 2000, restitution: 0.1}
  tangential: {law: history, friction: 0.4}
walls:
  - {type: glued, side: bottom, thickness: 2.0}
  - {type: glued, side: top, thickness: 2.0, pressure: 1.0}
drive: {mean_shear_rate: 0.2}
time: {dt_over_tc: 0.02, duration: 8}
output: {every: 0.5}
)";

std::string with_base(const std::string& rest) {
  std::string base = kBase, indented;
  for (std::size_t a = 0; a < base.size();) {
    const std::size_t b = base.find('\n', a);
    indented += "  " + base.substr(a, b - a) + "\n";
    a = b + 1;
  }
  return "sweep: s\nscene:\n" + indented + rest;
}

std::string error_of(const std::string& text) {
  try {
    const SweepSpec sp = load_sweep_text(text, "s.yaml");
    for (const SweepMember& m : sp.members) load_scene_text(member_scene_text(sp, m), m.name);
  } catch (const InputError& e) {
    return e.what();
  }
  return "<no error>";
}
}  // namespace

TEST(SweepSpec, VaryIsTheCartesianProductFirstKeySlowest) {
  const SweepSpec sp = load_sweep_text(
      with_base("vary:\n  drive.mean_shear_rate: [0.1, 0.2]\n  contact.normal.restitution: [0.1, 0.5, 0.9]\n"), "s.yaml");
  ASSERT_EQ(sp.members.size(), 6u);
  EXPECT_EQ(sp.members[0].name, "mean_shear_rate0.1_restitution0.1");
  EXPECT_EQ(sp.members[5].name, "mean_shear_rate0.2_restitution0.9");
  const Scene sc = load_scene_text(member_scene_text(sp, sp.members[4]), "m");
  EXPECT_DOUBLE_EQ(sc.drive_shear_rate, 0.2);
  EXPECT_DOUBLE_EQ(sc.normal.restitution, 0.5);
}

TEST(SweepSpec, MembersSetSeveralKeysIncludingListElementsAndSeedsMultiply) {
  const SweepSpec sp = load_sweep_text(
      with_base("members:\n  - {name: slow, set: {drive.mean_shear_rate: 0.05, time.duration: 20, walls.1.pressure: 2.5},"
                " analysis: {from: 10}}\nseeds: [7, 8]\nanalysis: {from: 3, blocks: 4, yield_bins: 8, yield_min_count: 4,"
                " yield_plateau_bins: 1, max_fixed_fraction: 0.01}\n"),
      "s.yaml");
  ASSERT_EQ(sp.members.size(), 2u);
  EXPECT_EQ(sp.members[1].name, "slow_seed8");
  EXPECT_EQ(sp.members[1].analysis.t_from, 10);   // the member's analysis key wins
  EXPECT_EQ(sp.members[1].analysis.blocks, 4u);   // the sweep's others stay
  EXPECT_EQ(sp.members[1].analysis.yield.nbins, 8u);
  EXPECT_EQ(sp.members[1].analysis.yield.min_count, 4u);
  EXPECT_EQ(sp.members[1].analysis.yield.plateau_bins, 1u);
  EXPECT_DOUBLE_EQ(sp.members[1].analysis.rheology.max_fixed_fraction, 0.01);
  const Scene sc = load_scene_text(member_scene_text(sp, sp.members[1]), "m");
  EXPECT_DOUBLE_EQ(sc.drive_shear_rate, 0.05);
  EXPECT_DOUBLE_EQ(sc.duration, 20);
  EXPECT_EQ(sc.particles.seed, 8u);
  ASSERT_EQ(sc.walls.size(), 2u);
  EXPECT_DOUBLE_EQ(sc.walls[1].pressure, 2.5);
  EXPECT_DOUBLE_EQ(sc.walls[0].pressure, 0.0) << "the other wall is untouched";
}

TEST(SweepSpec, ErrorsNameTheMemberAndTheKey) {
  // A key the scene does not know: refused by the scene loader, named with the member.
  std::string m = error_of(with_base("members:\n  - {name: typo, set: {drive.mean_shear_rat: 0.1}}\n"));
  EXPECT_NE(m.find("mean_shear_rat"), std::string::npos) << m;
  m = error_of(with_base("members:\n  - {name: far, set: {walls.5.pressure: 1}}\n"));
  EXPECT_NE(m.find("member far"), std::string::npos) << m;
  EXPECT_NE(m.find("past the end"), std::string::npos) << m;
  m = error_of(with_base("members:\n  - {name: idx, set: {walls.top.pressure: 1}}\n"));
  EXPECT_NE(m.find("use its index"), std::string::npos) << m;
  m = error_of(with_base("vary:\n  drive.mean_shear_rate: []\n"));
  EXPECT_NE(m.find("non-empty list"), std::string::npos) << m;
  m = error_of(with_base("members:\n  - {name: a}\n  - {name: a}\n"));
  EXPECT_NE(m.find("two members are named 'a'"), std::string::npos) << m;
  m = error_of(with_base("members:\n  - {name: a/b}\n"));
  EXPECT_NE(m.find("names a folder"), std::string::npos) << m;
  m = error_of(with_base(""));
  EXPECT_NE(m.find("vary"), std::string::npos) << m;
  m = error_of(with_base("vary: {drive.mean_shear_rate: [0.1]}\njobz: 2\n"));
  EXPECT_NE(m.find("jobz"), std::string::npos) << m;
  m = error_of(with_base("vary: {drive.mean_shear_rate: [0.1]}\nanalysis: {max_fixed_fraction: 1.5}\n"));
  EXPECT_NE(m.find("max_fixed_fraction"), std::string::npos) << m;
  m = error_of("sweep: s\nscene: embedded:nope\nvary: {a: [1]}\n");
  EXPECT_NE(m.find("no embedded scene 'nope'"), std::string::npos) << m;
}

TEST(SweepSpec, EmbeddedSweepsLoadAndTheirMembersBuild) {
  for (const char* name : {"embedded:dry_shear_2d_rates", "embedded:dry_shear_2d_dt"}) {
    const SweepSpec sp = load_sweep(name);
    EXPECT_GE(sp.members.size(), 4u) << name;
    for (const SweepMember& m : sp.members) EXPECT_NO_THROW(load_scene_text(member_scene_text(sp, m), m.name)) << m.name;
  }
}
