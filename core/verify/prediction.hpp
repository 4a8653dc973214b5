// SPDX-License-Identifier: MIT
// How far one more sample (or the mean of k more) may fall from the mean of n samples of a normal
// quantity: the two-sided prediction interval mean +- t_{n-1}(1 - alpha/2) s sqrt(1/k + 1/n), s the
// samples' standard deviation (n - 1 in its denominator). The golden tolerances are built on it
// (core/verify/golden_tolerances.cpp).
#pragma once

namespace demcheck {

// The t with P(T <= t) = p for Student's t with nu degrees of freedom, p in [0.5, 1), nu >= 1.
// From the regularised incomplete beta function (Eigen's betainc): P(T > t) = I_x(nu/2, 1/2) / 2
// with x = nu / (nu + t^2), solved for x by bisection.
double student_t_quantile(double p, int nu);

// The half-width above: a new sample lands outside it with probability alpha. n >= 2, s >= 0.
// For the mean of k new samples the interval is t s sqrt(1/k + 1/n).
double prediction_half_width(int n, double s, double alpha, int k = 1);

}  // namespace demcheck
