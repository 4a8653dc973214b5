// SPDX-License-Identifier: MIT
// Output frames (core/system/snapshot.hpp): with_snapshot lends the particle arrays to the frame
// instead of copying them. The frame it hands out must be take_snapshot's, field by field, and the
// system must get every array back unchanged, also when the frame's user throws.
#include <gtest/gtest.h>

#include <stdexcept>

#include "core/integrate/verlet.hpp"
#include "core/system/snapshot.hpp"
#include "verification/support/random_config.hpp"

using namespace demcheck;

namespace {
void expect_same(const Snapshot& a, const Snapshot& b) {
  EXPECT_EQ(a.step, b.step);
  EXPECT_EQ(a.time, b.time);
  EXPECT_EQ(a.dimension, b.dimension);
  EXPECT_EQ(a.box.lo, b.box.lo);
  EXPECT_EQ(a.box.length, b.box.length);
  EXPECT_EQ(a.box.le_offset, b.box.le_offset);
  EXPECT_EQ(a.box.le_velocity, b.box.le_velocity);
  EXPECT_EQ(a.id, b.id);
  EXPECT_EQ(a.position, b.position);
  EXPECT_EQ(a.velocity, b.velocity);
  EXPECT_EQ(a.omega, b.omega);
  EXPECT_EQ(a.radius, b.radius);
  EXPECT_EQ(a.mass, b.mass);
  EXPECT_EQ(a.fixed, b.fixed);
}
}  // namespace

TEST(Frames, LentFrameEqualsTheCopyAndTheArraysComeBack) {
  test::ConfigOptions o;
  o.lees_edwards = true;
  o.periodic_z = true;
  System s = test::random_system(o);
  s.particles.group[3] = 0;  // one glued grain, so that `fixed` is not all zero
  s.groups.emplace_back();
  VelocityVerlet vv(s);
  vv.setup();
  std::vector<SnapshotContact> contacts;
  for (int k = 0; k < 5; ++k) vv.step(k == 4 ? &contacts : nullptr);
  ASSERT_FALSE(contacts.empty());
  const Snapshot copy = take_snapshot(s);
  const Particles before = s.particles;
  bool called = false;
  with_snapshot(s, contacts, [&](const Snapshot& lent) {
    called = true;
    expect_same(lent, copy);
    ASSERT_EQ(lent.contacts.size(), contacts.size());
    EXPECT_EQ(lent.contacts.front().i, contacts.front().i);
    EXPECT_EQ(lent.contacts.back().force, contacts.back().force);
    EXPECT_TRUE(s.particles.x.empty()) << "the frame should hold the positions, not a copy";
  });
  EXPECT_TRUE(called);
  EXPECT_EQ(s.particles.id, before.id);
  EXPECT_EQ(s.particles.x, before.x);
  EXPECT_EQ(s.particles.v, before.v);
  EXPECT_EQ(s.particles.omega, before.omega);
  EXPECT_EQ(s.particles.radius, before.radius);
  EXPECT_EQ(s.particles.mass, before.mass);

  EXPECT_THROW(with_snapshot(s, {}, [](const Snapshot&) { throw std::runtime_error("disk full"); }),
               std::runtime_error);
  EXPECT_EQ(s.particles.x, before.x) << "a throwing writer must not lose the positions";
  EXPECT_EQ(s.particles.radius, before.radius);
  vv.step();  // and the run goes on with them
  EXPECT_EQ(s.particles.size(), before.size());
}
