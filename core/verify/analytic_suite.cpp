// SPDX-License-Identifier: MIT
#include "core/verify/analytic_suite.hpp"

#include <cmath>

#include "core/verify/cases.hpp"

namespace demcheck {

double AnalyticCheck::error() const {
  const double d = std::fabs(measured - expected);
  if (!std::isfinite(measured)) return INFINITY;
  return relative ? d / std::fabs(expected) : d;
}

const std::vector<AnalyticCase>& analytic_cases() {
  static const std::vector<AnalyticCase> cases = [] {
    std::vector<AnalyticCase> c;
    add_normal_cases(c);
    add_hertz_cases(c);
    add_tangential_cases(c);
    add_gravity_cases(c);
    return c;
  }();
  return cases;
}

}  // namespace demcheck
