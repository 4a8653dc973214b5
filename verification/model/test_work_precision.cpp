// SPDX-License-Identifier: MIT
// Error against run time: the observed order of each scheme, and the LAMMPS-compatible scheme
// against the errors real LAMMPS (Debian lmp, 29 Sep 2021) measured on the same impact
// (lammps.md, "Accuracy against time step": Hooke e = 0.9, t_c errors -1.22e-3 at N = 50,
// -5.68e-4 at N = 100, -2.73e-4 at N = 200).
#include <gtest/gtest.h>

#include "core/verify/work_precision.hpp"

using namespace demcheck;

TEST(WorkPrecision, ConsistentSchemeIsSecondOrderForTheLinearLaw) {
  for (double e : {0.9, 0.5, 0.1}) {
    const auto s = work_precision("linear", ContactScheme::Consistent, e, {100, 500, 1000}, 1);
    // The asymptotic order from N = 500 to 1000: 2 within 0.15 (at N <= 200 the extrapolated
    // velocity's higher-order terms still show, e.g. 1.7 for e = 0.9 between 100 and 200).
    EXPECT_NEAR(s.points[2].order_e, 2.0, 0.15) << "e = " << e;
    EXPECT_NEAR(s.points[2].order_tc, 2.0, 0.15) << "e = " << e;
    EXPECT_LT(s.points[0].e_error, 1e-4) << "e = " << e << " at t_c/100";
  }
}

TEST(WorkPrecision, LammpsSchemeIsFirstOrderAndMatchesRealLammps) {
  const auto s = work_precision("linear", ContactScheme::Lammps, 0.9, {50, 100, 200}, 1);
  EXPECT_NEAR(s.points[2].order_tc, 1.0, 0.15);
  // The contact duration does not depend on the onset phase at first order: LAMMPS's figures
  // are reproduced to 5 % (the onset phase of LAMMPS's run is not known).
  const double lammps_tc[3] = {1.22e-3, 5.68e-4, 2.73e-4};
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(s.points[k].tc_error, lammps_tc[k], 0.05 * lammps_tc[k]) << "N = " << s.points[k].steps_per_contact;
  // And the consistent scheme beats it at every N.
  const auto c = work_precision("linear", ContactScheme::Consistent, 0.9, {50, 100, 200}, 1);
  for (int k = 0; k < 3; ++k) {
    EXPECT_LT(c.points[k].e_error, s.points[k].e_error);
    EXPECT_LT(c.points[k].tc_error, s.points[k].tc_error);
  }
}

TEST(WorkPrecision, HertzReferenceIsConvergedAndErrorsFall) {
  const auto s = work_precision("hertz", ContactScheme::Consistent, 0.5, {20, 50, 200}, 1);
  EXPECT_NEAR(s.e_reference, 0.5, 1e-4) << "the LIGGGHTS mapping returns e to ~1e-5";
  EXPECT_LT(s.points[2].e_error, s.points[0].e_error);
  EXPECT_LT(s.points[2].tc_error, s.points[0].tc_error);
}
