// SPDX-License-Identifier: MIT
// The Coulomb test of the tangential law without the square root (core/model/tangential.hpp,
// exceeds): it must give the verdict of sqrt(sq) > cap, the test the law made before, for every
// input, or trajectories would change bits. Checked exhaustively around the boundary (the 64
// representable squares on either side of fl(cap^2)), on random magnitudes over the whole
// double range, and on the special values.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "core/model/tangential.hpp"

using namespace demcheck;

namespace {
bool reference(double sq, double cap) { return std::sqrt(sq) > cap; }
}  // namespace

TEST(CoulombTest, SameVerdictAsTheRootAtTheBoundary) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> mant(1.0, 2.0);
  std::uniform_int_distribution<int> expo(-160, 160);
  long checked = 0, inside = 0;
  for (int k = 0; k < 20000; ++k) {
    const double cap = std::ldexp(mant(rng), expo(rng));
    double sq = cap * cap;
    for (int s = 0; s < 64; ++s) sq = std::nextafter(sq, 0.0);
    for (int s = 0; s < 128; ++s, sq = std::nextafter(sq, INFINITY)) {
      ASSERT_EQ(exceeds(sq, cap), reference(sq, cap)) << "sq " << sq << " cap " << cap;
      inside += reference(sq, cap) ? 0 : 1;
      ++checked;
    }
  }
  // both verdicts occur in the band, or the test would not look at the boundary at all
  EXPECT_GT(inside, checked / 4);
  EXPECT_LT(inside, 3 * checked / 4);
}

TEST(CoulombTest, SameVerdictAsTheRootEverywhere) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> mant(1.0, 2.0);
  std::uniform_int_distribution<int> expo(-1074, 1023);
  for (int k = 0; k < 200000; ++k) {
    const double sq = std::ldexp(mant(rng), expo(rng)), cap = std::ldexp(mant(rng), expo(rng) / 2);
    ASSERT_EQ(exceeds(sq, cap), reference(sq, cap)) << "sq " << sq << " cap " << cap;
  }
  const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
  const double tiny = std::numeric_limits<double>::denorm_min(), big = std::numeric_limits<double>::max();
  for (double sq : {0.0, tiny, 1e-300, 1.0, big, inf, nan})
    for (double cap : {0.0, tiny, 1e-160, 1e-150, 1.0, 1e150, 1e160, big, inf, nan})
      EXPECT_EQ(exceeds(sq, cap), reference(sq, cap)) << "sq " << sq << " cap " << cap;
}
