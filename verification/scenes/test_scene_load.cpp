// SPDX-License-Identifier: MIT
// Scene files: every embedded scene loads and builds; bad input gets an error that names
// file:line:column, the key and what was expected; impossible or contradictory requests are refused
// before anything runs.
#include <gtest/gtest.h>

#include "core/scene/build.hpp"
#include "core/scene/embedded.hpp"
#include "core/scene/scene.hpp"
#include "core/util/input_error.hpp"

using namespace demcheck;

namespace {
const char* kBase = R"(scene: t
dimension: 2
domain: {size: [20, 20], periodic: [x, z]}
particles:
  count: 100
  diameter: {mean: 1.0, spread: 0.2}
  seed: 3
contact:
  normal: {law: linear, stiffness: 2000, restitution: 0.5}
time: {dt_over_tc: 0.02, steps: 10}
)";

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto k = s.find(from);
  EXPECT_NE(k, std::string::npos) << from;
  if (k != std::string::npos) s.replace(k, from.size(), to);
  return s;
}

std::string input_error(const std::string& text) {
  try {
    load_scene_text(text, "s.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "<no error>";
}
}  // namespace

TEST(Scenes, EveryEmbeddedSceneLoadsAndBuilds) {
  ASSERT_GE(embedded_scenes().size(), 3u);
  for (const auto& e : embedded_scenes()) {
    Scene sc = load_scene_text(e.text, "embedded:" + e.name);
    TimestepInfo ti;
    System s = build_system(sc, &ti);
    EXPECT_GT(s.particles.size(), 0u) << e.name;
    EXPECT_GT(ti.t_contact, 0) << e.name;
    EXPECT_LT(s.dt * ti.omega_max, kStabilityLimit) << e.name;
  }
}

TEST(Scenes, BaseSceneBuildsWithoutGravityOrFriction) {
  Scene sc = load_scene_text(kBase, "s.yaml");
  System s = build_system(sc);
  EXPECT_EQ(s.particles.size(), 100u);
  EXPECT_TRUE(s.terms.empty()) << "no force term was named, none may run";
  EXPECT_EQ(s.model.tangential, ContactModel::Tangential::None);
  for (const Vec3& x : s.particles.x) EXPECT_EQ(x.y(), 0.0);
}

TEST(Scenes, UnknownKeyNamesItsLineAndColumn) {
  const std::string msg = input_error(replace(kBase, "seed: 3", "seed: 3\n  sead: 4"));
  EXPECT_NE(msg.find("s.yaml:8:3"), std::string::npos) << msg;
  EXPECT_NE(msg.find("sead"), std::string::npos) << msg;
}

TEST(Scenes, WrongTypesAndRangesNameTheKey) {
  std::string msg = input_error(replace(kBase, "stiffness: 2000", "stiffness: stiff"));
  EXPECT_NE(msg.find("contact.normal.stiffness"), std::string::npos) << msg;
  EXPECT_NE(msg.find("s.yaml:9:"), std::string::npos) << msg;
  msg = input_error(replace(kBase, "size: [20, 20]", "size: [20, -1]"));
  EXPECT_NE(msg.find("domain.size"), std::string::npos) << msg;
  msg = input_error(replace(kBase, "size: [20, 20]", "size: [20, 20, 20]"));
  EXPECT_NE(msg.find("2"), std::string::npos) << msg;
  msg = input_error(replace(kBase, "restitution: 0.5", "restitution: 1.5"));
  EXPECT_NE(msg.find("restitution"), std::string::npos) << msg;
  msg = input_error(replace(kBase, "law: linear", "law: hooke"));
  EXPECT_NE(msg.find("hertz"), std::string::npos) << "the error lists the allowed laws: " << msg;
  msg = input_error(replace(kBase, "count: 100", "count: -5"));
  EXPECT_NE(msg.find("particles.count"), std::string::npos) << msg;
}

TEST(Scenes, TheSampledContactStressIsReadAndItsBadValuesNameTheKey) {
  const Scene sc = load_scene_text(kBase + std::string("output: {contact_stress: {bin: 0.1, samples_per_tc: 4}}\n"), "s.yaml");
  EXPECT_TRUE(sc.contact_stress);
  EXPECT_EQ(sc.contact_stress_bin, 0.1);
  EXPECT_EQ(sc.contact_stress_samples_per_tc, 4.0);
  const Scene plain = load_scene_text(kBase + std::string("output: {contact_stress: {}}\n"), "s.yaml");
  EXPECT_TRUE(plain.contact_stress);
  EXPECT_EQ(plain.contact_stress_bin, 0.0);  // a twentieth of the mean diameter, at the run
  EXPECT_EQ(plain.contact_stress_samples_per_tc, 10.0);
  EXPECT_FALSE(load_scene_text(kBase, "s.yaml").contact_stress);
  std::string msg = input_error(kBase + std::string("output: {contact_stress: {bin: -0.1}}\n"));
  EXPECT_NE(msg.find("output.contact_stress.bin"), std::string::npos) << msg;
  msg = input_error(kBase + std::string("output: {contact_stress: {samples_per_tc: 0}}\n"));
  EXPECT_NE(msg.find("samples_per_tc"), std::string::npos) << msg;
  msg = input_error(kBase + std::string("output: {contact_stress: {bins: 0.1}}\n"));
  EXPECT_NE(msg.find("bins"), std::string::npos) << msg;
  // A compressed box would leave the sampler's bins behind.
  msg = input_error(replace(kBase, "periodic: [x, z]}", "periodic: [x, z], compress: {to: [18, 18], duration: 1}}") +
                    "output: {contact_stress: {}}\n");
  EXPECT_NE(msg.find("domain.compress"), std::string::npos) << msg;
}

TEST(Scenes, ContradictoryPhysicsIsRefusedWithAReason) {
  std::string msg = input_error(replace(kBase, "periodic: [x, z]}", "periodic: [x], lees_edwards: {shear_rate: 1}}"));
  EXPECT_NE(msg.find("periodic: [x, z]"), std::string::npos) << msg;
  msg = input_error(replace(kBase, "dimension: 2", "dimension: 3") + "walls: []\n");
  EXPECT_NE(msg.find("domain.size"), std::string::npos) << msg;
  msg = input_error(std::string(kBase) + "walls:\n  - {type: glued, side: bottom}\n");
  EXPECT_NE(msg.find("periodic"), std::string::npos) << msg;
  msg = input_error(replace(kBase, "restitution: 0.5}", "restitution: 0.5}\n  tangential: {law: history, friction: 0}"));
  EXPECT_NE(msg.find("law: none"), std::string::npos) << msg;
  msg = input_error(replace(kBase, "dt_over_tc: 0.02", "dt_over_tc: 0.02, dt: 0.001"));
  EXPECT_NE(msg.find("exactly one"), std::string::npos) << msg;
}

TEST(Scenes, PackingRegionOutsideTheDomainIsRefusedNamingTheAxis) {
  // verification/fuzz/crashes/scene-ub-packing-region-outside-domain: grains drawn out to 8.6e111.
  std::string msg = input_error(replace(kBase, "seed: 3", "seed: 3\n  packing: {region: {lo: [0, 0], hi: [20, 8e111]}}"));
  EXPECT_NE(msg.find("particles.packing.region"), std::string::npos) << msg;
  EXPECT_NE(msg.find("along z"), std::string::npos) << msg;
  msg = input_error(replace(kBase, "seed: 3", "seed: 3\n  packing: {region: {lo: [-1, 0], hi: [20, 10]}}"));
  EXPECT_NE(msg.find("along x"), std::string::npos) << msg;
  // The whole domain is a valid region.
  EXPECT_NO_THROW(load_scene_text(replace(kBase, "seed: 3", "seed: 3\n  packing: {region: {lo: [0, 0], hi: [20, 20]}}"), "s.yaml"));
}

TEST(Scenes, ImpossiblePackingIsRefusedNamingTheNumbers) {
  Scene sc = load_scene_text(replace(kBase, "count: 100", "count: 1000"), "s.yaml");
  try {
    build_system(sc);
    FAIL() << "1000 disks of d = 1 do not fit a 20 x 20 box by sequential addition";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("impossible packing"), std::string::npos) << e.what();
  }
}

TEST(Scenes, ImpossibleGluedWallPackingIsASceneErrorNamingTheWall) {
  // verification/fuzz/crashes/scene-throw-glued-wall-packing-domain: the wall's packing error escaped.
  const std::string text = replace(replace(kBase, "size: [20, 20], periodic: [x, z]}", "size: [6, 1e80], periodic: [x]}"),
                                   "seed: 3", "seed: 3") +
                           "walls:\n  - {type: glued, name: floor, side: bottom, thickness: 2.0}\n";
  try {
    build_system(load_scene_text(text, "s.yaml"));
    FAIL() << "a domain 1e80 tall cannot be packed";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("glued wall 'floor'"), std::string::npos) << e.what();
  }
}

TEST(Scenes, TimeStepPastTheStabilityLimitIsRefused) {
  // t_c of the lightest pair is about 0.02 here; dt = 0.05 is far past 0.5 / omega.
  Scene sc = load_scene_text(replace(kBase, "dt_over_tc: 0.02", "dt: 0.05"), "s.yaml");
  try {
    build_system(sc);
    FAIL() << "dt past the stability limit must be refused";
  } catch (const SceneError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("stability limit"), std::string::npos) << m;
    EXPECT_NE(m.find("dt/t_c"), std::string::npos) << m;
  }
}

TEST(Scenes, ResourceBoundRefusesBeforeAllocating) {
  const std::string msg = input_error(replace(kBase, "count: 100", "count: 900000000000"));
  EXPECT_NE(msg.find("refused before allocating"), std::string::npos) << msg;
}
