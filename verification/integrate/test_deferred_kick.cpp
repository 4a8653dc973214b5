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

// The Consistent scheme's dashpot velocity is estimated in the step's first pass, before the list
// rebuild wraps particles; a particle that crosses z in a Lees-Edwards box then has its v_x shifted,
// and its estimate must be the one from the shifted velocity:
//   v_force = v(n+1/2) + dt/2 (2 F(n) - F(n-1)) / m,
// checked exactly for every particle after every step (with the kick deferred, v is v(n+1/2) and
// f_prev is F(n) when the step returns), on a run whose rebuilds wrap particles across z.
TEST(DeferredKick, ConsistentEstimateSeesTheWrappedVelocity) {
  test::ConfigOptions o;
  o.lees_edwards = true;
  o.periodic_z = true;
  o.phi = 0.55;
  System s = test::random_system(o);
  s.scheme = ContactScheme::Consistent;
  s.box.le_rate = 1.0;  // le_velocity = L_z: a shift the test cannot miss
  for (Vec3& v : s.particles.v) v *= 4.0;
  VelocityVerlet vv(s);
  vv.setup();
  const double h = 0.5 * s.dt;
  long wrapped = 0;
  for (int k = 0; k < 400; ++k) {
    const std::vector<Vec3> f_n = s.particles.f, f_nm1 = s.f_prev, x0 = s.particles.x;
    vv.step(nullptr, true);
    const Particles& p = s.particles;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Vec3 want = p.v[i] + h * p.inv_mass[i] * (2.0 * f_n[i] - f_nm1[i]);
      ASSERT_EQ(s.v_force[i], want) << "particle " << i << " at step " << s.step;
      if (std::fabs(p.x[i].z() - x0[i].z()) > 0.5 * s.box.length.z()) ++wrapped;
    }
    ASSERT_EQ(s.f_prev, f_n);
  }
  EXPECT_GT(wrapped, 0) << "no particle crossed z at a rebuild: the test checks nothing";
}
