// SPDX-License-Identifier: MIT
// The deferred second half kick (VelocityVerlet::step's defer_kick): a step leaves its particles'
// last half kick to the next step's first pass. That pass must add the same increment twice, so a
// run that defers must give the bits of a run that does not, in both contact schemes, with glued
// grains and a moving wall, Lees-Edwards images and list rebuilds on the way. Exact equality is the
// tolerance: the arithmetic is the same operations in the same order (-ffp-contract=off).
#include <gtest/gtest.h>

#include "core/integrate/verlet.hpp"
#include "verification/support/random_config.hpp"

using namespace demcheck;

namespace {
System make(ContactScheme scheme, bool lees_edwards) {
  test::ConfigOptions o;
  o.lees_edwards = lees_edwards;
  o.periodic_z = lees_edwards;  // else two plane walls, the upper one moving
  System s = test::random_system(o);
  s.scheme = scheme;
  s.groups.emplace_back();
  s.groups[0].velocity = Vec3(0.05, 0, 0);
  s.particles.group[3] = 0;  // a glued grain: its velocity is the group's, never kicked
  s.particles.group[7] = 0;
  return s;
}

void expect_same_state(const System& a, const System& b) {
  EXPECT_EQ(a.step, b.step);
  EXPECT_EQ(a.particles.x, b.particles.x);
  EXPECT_EQ(a.particles.v, b.particles.v);
  EXPECT_EQ(a.particles.omega, b.particles.omega);
  EXPECT_EQ(a.particles.f, b.particles.f);
  EXPECT_EQ(a.particles.torque, b.particles.torque);
  EXPECT_EQ(a.pair_history, b.pair_history);
}

void check(ContactScheme scheme, bool lees_edwards) {
  System full = make(scheme, lees_edwards), deferred = make(scheme, lees_edwards);
  VelocityVerlet a(full), b(deferred);
  a.setup();
  b.setup();
  for (int k = 1; k <= 300; ++k) {
    a.step();
    const bool observed = k % 37 == 0;  // the run loop completes the kick where it reads the state
    b.step(nullptr, !observed);
    EXPECT_EQ(b.kick_pending(), !observed);
    if (observed) expect_same_state(full, deferred);
  }
  b.complete_kick();
  EXPECT_FALSE(b.kick_pending());
  expect_same_state(full, deferred);
  EXPECT_GT(full.list.builds(), 1) << "the run should cross a list rebuild";

  // The pending state is the half step's, not the end's: the test above can tell the two apart.
  a.step();
  b.step(nullptr, true);
  EXPECT_NE(full.particles.v, deferred.particles.v);
  b.complete_kick();
  b.complete_kick();  // a second call has nothing left to do
  expect_same_state(full, deferred);
}
}  // namespace

TEST(DeferredKick, SameBitsAsFullStepsLammpsScheme) { check(ContactScheme::Lammps, false); }
TEST(DeferredKick, SameBitsAsFullStepsConsistentScheme) { check(ContactScheme::Consistent, false); }
TEST(DeferredKick, SameBitsUnderLeesEdwards) { check(ContactScheme::Lammps, true); }
