// SPDX-License-Identifier: MIT
// The same binary, scene and seed give bit-identical H5MD particle data (design.md §4); a
// different seed gives a different packing.
#include <gtest/gtest.h>

#include <cstdio>

#include "core/integrate/run.hpp"
#include "core/io/h5md_reader.hpp"
#include "core/scene/embedded.hpp"

using namespace demcheck;

namespace {
std::vector<Snapshot> run_to(const std::string& text, const std::string& path) {
  RunOptions o;
  o.progress = false;
  o.output_file = path;
  Scene sc = load_scene_text(text, "det.yaml");
  sc.xdmf = false;
  run_scene(sc, o);
  return read_h5md(path);
}
const char* kScene = R"(scene: det
dimension: 2
domain: {size: [20, 20], periodic: [x, z], lees_edwards: {shear_rate: 0.2}}
particles: {count: 150, diameter: {mean: 1.0, spread: 0.2}, seed: SEED, initial_velocity: {affine_shear: true, temperature: 0.05}}
contact:
  normal: {law: linear, stiffness: 2000, restitution: 0.1}
  tangential: {law: history, friction: 0.4}
time: {dt_over_tc: 0.02, steps: 1500}
output: {every: 0.2}
)";
std::string with_seed(const char* s) {
  std::string t = kScene;
  t.replace(t.find("SEED"), 4, s);
  return t;
}
}  // namespace

TEST(Determinism, SameSceneAndSeedGiveBitIdenticalOutput) {
  const std::string dir = ::testing::TempDir();
  const auto a = run_to(with_seed("5"), dir + "/det_a.h5");
  const auto b = run_to(with_seed("5"), dir + "/det_b.h5");
  const auto c = run_to(with_seed("6"), dir + "/det_c.h5");
  ASSERT_GT(a.size(), 5u);
  ASSERT_EQ(a.size(), b.size());
  std::size_t contacts = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    ASSERT_EQ(a[k].position, b[k].position) << "frame " << k;
    ASSERT_EQ(a[k].velocity, b[k].velocity) << "frame " << k;
    ASSERT_EQ(a[k].omega, b[k].omega) << "frame " << k;
    ASSERT_EQ(a[k].contacts.size(), b[k].contacts.size()) << "frame " << k;
    for (std::size_t q = 0; q < a[k].contacts.size(); ++q) ASSERT_EQ(a[k].contacts[q].force, b[k].contacts[q].force);
    contacts += a[k].contacts.size();
  }
  EXPECT_GT(contacts, 0u) << "no contacts: the comparison would miss the force loop";
  EXPECT_NE(a.back().position, c.back().position) << "the seed must matter";
}
