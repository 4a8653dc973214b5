// SPDX-License-Identifier: MIT
// The near list's adapted skin (core/neighbor/verlet_list.cpp): each step tests the near pairs,
// each refilter the whole list, and the skin is moved to where the two costs per step are equal,
//   a E = b N_list / T   (E: near pairs apart at the refilter, T: the period's steps, b / a =
//   VerletList::kRefilterCost),
// so over a run the periods that the criterion ends must scatter about that balance. Whether every
// contact stays in near() with a moving skin is FastEqualsReference.NearListHoldsEveryContactEveryStep;
// that a checkpoint carries the skin is Restart.SplitRunIsBitIdenticalToOneRun.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/integrate/verlet.hpp"
#include "verification/support/random_config.hpp"

using namespace demcheck;

TEST(NearAdaptation, PeriodsScatterAboutTheBalanceOfTestsAndRefilters) {
  for (const bool sheared : {false, true}) {
    test::ConfigOptions o;
    o.n = 500;
    o.seed = 5;
    o.lees_edwards = sheared;
    System s = test::random_system(o);  // overlapping start: it expands into a colliding gas
    VelocityVerlet vv(s);
    vv.setup();
    const double initial = s.list.near_skin();
    double sum_log = 0;
    long periods = 0;
    for (int k = 0; k < 4000; ++k) {
      const VerletList::NearAdaptation before = s.list.near_adaptation();
      const long refilters = s.list.near_refreshes();
      vv.step();
      const double skin = s.list.near_skin();
      ASSERT_GE(skin, VerletList::kNearMin * s.list.skin() * (1 - 1e-12)) << "step " << k;
      ASSERT_LE(skin, VerletList::kNearMax * s.list.skin() * (1 + 1e-12)) << "step " << k;
      // A refilter after setup ends a period on its criterion (nothing here forces a rebuild):
      // T = its steps, E and N_list as the update saw them, from the state before this step.
      if (s.list.near_refreshes() == refilters || k < 2000 || before.extra == 0) continue;
      const double T = static_cast<double>(before.age + 1);
      const double ratio = VerletList::kRefilterCost * static_cast<double>(before.pairs_at_build) /
                           (T * static_cast<double>(before.extra));
      sum_log += std::log(ratio);
      ++periods;
    }
    ASSERT_GT(periods, 10) << "too few adapted periods in the second half to judge the balance";
    const double mean_ratio = std::exp(sum_log / periods);
    std::printf("%s: near skin %.4g -> %.4g of the skin, %ld periods, geometric mean of b N_list / (T a E) = %.3f\n",
                sheared ? "Lees-Edwards" : "periodic", initial / s.list.skin(), s.list.near_skin() / s.list.skin(),
                periods, mean_ratio);
    // The controller moves the skin by sqrt(ratio) (at most 2x) each period, so at its fixed point
    // the ratio scatters about 1; a mean off by more than the largest single correction (2x each
    // way) means it does not converge there (a wrong sign or exponent runs to a bound instead).
    EXPECT_GT(mean_ratio, 0.5);
    EXPECT_LT(mean_ratio, 2.0);
  }
}
