// SPDX-License-Identifier: MIT
// The analytic contact suite (core/verify): every check of every case within its tolerance. The
// expected values are closed forms computed in the suite, never numbers taken from the core.
#include <gtest/gtest.h>

#include "core/verify/analytic_suite.hpp"

using namespace demcheck;

class AnalyticSuite : public ::testing::TestWithParam<std::size_t> {};

TEST_P(AnalyticSuite, EveryCheckWithinItsTolerance) {
  const AnalyticCase& c = analytic_cases().at(GetParam());
  const auto checks = c.run();
  ASSERT_FALSE(checks.empty()) << c.name;
  for (const AnalyticCheck& k : checks) {
    EXPECT_TRUE(k.pass()) << k.name << ": expected " << k.expected << ", measured " << k.measured << ", error "
                          << k.error() << " > tolerance " << k.tolerance << " (" << k.why << ")";
    EXPECT_FALSE(k.why.empty()) << k.name << " has no reason for its tolerance";
  }
}

INSTANTIATE_TEST_SUITE_P(Cases, AnalyticSuite, ::testing::Range<std::size_t>(0, analytic_cases().size()),
                         [](const ::testing::TestParamInfo<std::size_t>& info) {
                           std::string n = analytic_cases().at(info.param).name;
                           for (char& ch : n)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return n;
                         });
