// SPDX-License-Identifier: MIT
// The analytic contact suite (verification.md §1-2): each case runs the real core and compares
// with a closed form computed here, independently of the code under test, with its tolerance
// and the reason for it. `demcheck verify` prints the table; verification/model asserts it.
#pragma once
#include <functional>
#include <string>
#include <vector>

namespace demcheck {

struct AnalyticCheck {
  std::string name;       // "linear.restitution e=0.9"
  double expected = 0;
  double measured = 0;
  double tolerance = 0;   // on `error`
  bool relative = false;  // error = |measured - expected| / |expected| (else absolute)
  std::string why;        // one line: why this tolerance
  double wall_seconds = 0;
  double error() const;
  bool pass() const { return error() <= tolerance; }
};

struct AnalyticCase {
  std::string name;  // group name, e.g. "chung_ooi.4"
  std::string what;  // one line
  std::function<std::vector<AnalyticCheck>()> run;
};

const std::vector<AnalyticCase>& analytic_cases();

}  // namespace demcheck
