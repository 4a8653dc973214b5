// SPDX-License-Identifier: MIT
// The (e, stiffness) <-> constants maps and the contact-time formulas against physics.md §1.2's
// table (computed there from the exact damped-oscillator solution) and against each other.
#include <gtest/gtest.h>

#include <cmath>

#include "core/model/damping.hpp"
#include "core/model/normal_linear.hpp"

using namespace demcheck;

TEST(DampingMaps, MatchThePhysicsTable) {
  // physics.md §1.2: e -> (zeta, t_c omega_0), printed to 4-5 digits and truncated (0.21545 is
  // printed 0.2154): tolerance one unit of the last printed digit.
  struct Row { double e, zeta, tcw; };
  for (const Row& r : {Row{0.9, 0.03352, 3.1434}, Row{0.5, 0.2154, 3.2172}, Row{0.1, 0.5912, 3.8951}}) {
    EXPECT_NEAR(zeta_from_restitution(r.e), r.zeta, 1e-4) << r.e;
    EXPECT_NEAR(linear_contact_time(1.0, 1.0, zeta_from_restitution(r.e)), r.tcw, 1e-4) << r.e;
  }
}

TEST(DampingMaps, RoundTripsAreExact) {
  for (double e = 0.01; e <= 1.0; e += 0.07) EXPECT_NEAR(restitution_from_zeta(zeta_from_restitution(e)), e, 1e-14);
  const double z = zeta_from_restitution(0.3);
  EXPECT_NEAR(linear_stiffness_from_contact_time(linear_contact_time(2000, 0.26, z), 0.26, z), 2000, 1e-9);
  EXPECT_THROW(zeta_from_restitution(0.0), std::invalid_argument);
  EXPECT_THROW(zeta_from_restitution(1.2), std::invalid_argument);
}

TEST(DampingMaps, HertzConstantAndRayleighTime) {
  // verification.md §0: 2.86827 from 2 (15/16)^{2/5} (2/5) B(2/5, 1/2).
  EXPECT_NEAR(hertz_tc_constant(), 2.86827, 5e-6);
  // verification.md §1 table, Chung-Ooi 1 glass: T_R = 12.93 us (R = 10 mm, rho 2800, E 4.8e10, nu 0.2).
  EXPECT_NEAR(rayleigh_time(0.010, 2800, 4.8e10, 0.20) * 1e6, 12.93, 0.01);
  // ... and t_c = 40.34 us, delta_max = 274.11 um, F_max = 10697 N at v = 20 m/s.
  const double y = 4.8e10 / (2 * (1 - 0.04)), m = 2800 * 4.0 / 3.0 * kPi * 1e-6 / 2;
  EXPECT_NEAR(hertz_contact_time(y, 0.005, m, 20) * 1e6, 40.34, 0.01);
  EXPECT_NEAR(hertz_max_overlap(y, 0.005, m, 20) * 1e6, 274.11, 0.01);
  EXPECT_NEAR(hertz_max_force(y, 0.005, m, 20), 10697, 1);
}

TEST(DampingMaps, ClippingIsOffByDefaultAndCutsOnlyAttraction) {
  NormalLinear law;
  law.kn = 100;
  law.c_sqrt = 1.0;
  ContactState s;
  s.delta = 1e-3;
  s.m_eff = 1;
  s.v_force = Vec3(0, 0, 1);  // separating fast: the dashpot pulls
  EXPECT_LT(law.eval(s).fn, 0) << "attraction kept by default (the analytic e assumes it)";
  law.clip = true;
  EXPECT_EQ(law.eval(s).fn, 0);
  s.v_force = Vec3(0, 0, -1);
  EXPECT_GT(law.eval(s).fn, 0);
}
