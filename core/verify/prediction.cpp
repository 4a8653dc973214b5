// SPDX-License-Identifier: MIT
#include "core/verify/prediction.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include <unsupported/Eigen/SpecialFunctions>

namespace demcheck {
namespace {

double betainc(double a, double b, double x) {
  Eigen::Array<double, 1, 1> aa, bb, xx;
  aa << a;
  bb << b;
  xx << x;
  return Eigen::betainc(aa, bb, xx)(0);
}

}  // namespace

double student_t_quantile(double p, int nu) {
  if (!(p >= 0.5 && p < 1.0)) throw std::invalid_argument("student_t_quantile: p = " + std::to_string(p) + ", expected [0.5, 1)");
  if (nu < 1) throw std::invalid_argument("student_t_quantile: nu = " + std::to_string(nu) + ", expected >= 1");
  if (p == 0.5) return 0.0;
  // I_x(nu/2, 1/2) rises from 0 at x = 0 (t infinite) to 1 at x = 1 (t = 0); find where it is 2(1 - p).
  const double target = 2.0 * (1.0 - p);
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 2000; ++i) {  // until the bracket cannot shrink: x may be as small as 1e-30
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    (betainc(0.5 * nu, 0.5, mid) < target ? lo : hi) = mid;
  }
  const double x = 0.5 * (lo + hi);
  return std::sqrt(double(nu) * (1.0 - x) / x);
}

double prediction_half_width(int n, double s, double alpha, int k) {
  if (n < 2) throw std::invalid_argument("prediction_half_width: " + std::to_string(n) + " samples, at least 2 needed");
  if (k < 1) throw std::invalid_argument("prediction_half_width: the mean of " + std::to_string(k) + " new samples");
  if (!(alpha > 0 && alpha < 1)) throw std::invalid_argument("prediction_half_width: alpha = " + std::to_string(alpha));
  return student_t_quantile(1.0 - 0.5 * alpha, n - 1) * s * std::sqrt(1.0 / double(k) + 1.0 / double(n));
}

}  // namespace demcheck
