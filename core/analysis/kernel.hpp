// SPDX-License-Identifier: MIT
// The coarse-graining kernel along one axis: a Gaussian of standard deviation w truncated at
// |x| = c w and renormalised, W(x) = exp(-x^2 / 2w^2) / (sqrt(2 pi) w erf(c / sqrt 2)).
//
// Fields are cell averages, not point samples: a grain at x gives cell [a, b] the weight
//   g(x) = (1 / (b - a)) * integral_a^b W(y - x) dy = (F(b - x) - F(a - x)) / (b - a),
//   F(t) = erf(clip(t) / (sqrt2 w)) / (2 erf(c / sqrt2)),  clip(t) = min(max(t, -c w), c w),
// in closed form. Summed over cells times the cell length it is exactly 1 for a grain whose
// kernel lies inside the grid (or is wrapped periodically), so the mass and virial integrals are
// exact for every width and spacing (verification.md section 4). The mean of g along a segment
// (the contact-stress line integral) is also in closed form, through the antiderivative
//   H(t) = integral_0^t F(s) ds
//        = (t erf(t / sqrt2 w) + sqrt(2/pi) w (exp(-t^2 / 2w^2) - 1)) / (2 erf(c / sqrt2))  (|t| <= c w)
// continued linearly with slope +-1/2 beyond the cut-off.
#pragma once
#include <algorithm>
#include <cmath>

namespace demcheck {

class AxisKernel {
 public:
  AxisKernel() = default;
  AxisKernel(double width, double cutoff)
      : w_(width), cut_(cutoff * width), inv_sqrt2w_(1.0 / (std::sqrt(2.0) * width)),
        norm_(0.5 / std::erf(cutoff / std::sqrt(2.0))), h_cut_(h_inside(cut_)) {}

  double width() const { return w_; }
  double support() const { return cut_; }  // half-width of the support, c w

  // Integral of W from -infinity to t, minus 1/2.
  double F(double t) const { return norm_ * std::erf(std::clamp(t, -cut_, cut_) * inv_sqrt2w_); }

  double H(double t) const {
    const double a = std::fabs(t);
    return a <= cut_ ? h_inside(t) : h_cut_ + 0.5 * (a - cut_);
  }

  // Mean kernel weight over the cell [a, b] of a grain at x (units 1/length).
  double cell_weight(double a, double b, double x) const { return (F(b - x) - F(a - x)) / (b - a); }

  // Mean over s in [0, 1] of cell_weight(a, b, x0 - s dx): the line integral along a branch.
  double segment_weight(double a, double b, double x0, double dx) const {
    // Below this length the closed form loses digits to cancellation; Simpson's rule on the
    // (smooth at that scale) cell weight is then exact to O(dx^4 / w^4).
    if (std::fabs(dx) < 1e-4 * w_)
      return (cell_weight(a, b, x0) + 4.0 * cell_weight(a, b, x0 - 0.5 * dx) + cell_weight(a, b, x0 - dx)) / 6.0;
    // (1/dx) integral_{x0-dx}^{x0} g(u) du with g(u) = (F(b-u) - F(a-u)) / (b-a).
    const double x1 = x0 - dx;
    const double ib = H(b - x1) - H(b - x0);  // integral of F(b - u) du from x1 to x0
    const double ia = H(a - x1) - H(a - x0);
    return (ib - ia) / ((b - a) * dx);
  }

 private:
  double h_inside(double t) const {
    return norm_ * (t * std::erf(t * inv_sqrt2w_) +
                    std::sqrt(2.0 / M_PI) * w_ * (std::exp(-t * t * inv_sqrt2w_ * inv_sqrt2w_) - 1.0));
  }

  double w_ = 1.0, cut_ = 3.0, inv_sqrt2w_ = 1.0, norm_ = 0.5, h_cut_ = 0.0;
};

}  // namespace demcheck
