// SPDX-License-Identifier: MIT
#include "core/analysis/layers.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace demcheck {

SolidProfile::SolidProfile(double lo, double hi, double bin) : lo_(lo), hi_(hi), bin_(bin) {
  if (!(hi > lo) || !(bin > 0) || !std::isfinite(hi - lo) || !((hi - lo) / bin <= 1e7))
    throw std::invalid_argument("layers: the region needs hi > lo, and at most 1e7 fine bins");
  solid_.assign(std::size_t(std::ceil((hi - lo) / bin)), 0.0);
}

void SolidProfile::add(const Snapshot& s) {
  // Volume of a sphere of radius r below height u above its centre: pi (r^2 u - u^3 / 3) + const.
  const auto below = [](double r, double u) {
    u = std::clamp(u, -r, r);
    return M_PI * (r * r * u - u * u * u / 3.0);
  };
  const std::size_t n = solid_.size();
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double z = s.position[i].z(), r = s.radius[i];
    if (!std::isfinite(z) || !(r > 0)) continue;
    const double a = std::floor((z - r - lo_) / bin_), b = std::floor((z + r - lo_) / bin_);
    if (b < 0 || a >= double(n)) continue;
    for (std::size_t j = std::size_t(std::max(a, 0.0)); j <= std::size_t(std::min(b, double(n - 1))); ++j) {
      const double z1 = lo_ + double(j) * bin_, z2 = std::min(hi_, z1 + bin_);
      solid_[j] += below(r, z2 - z) - below(r, z1 - z);
    }
  }
  area_ = s.box.length.x() * s.box.length.y();
  frames_ += 1;
}

double SolidProfile::phi(std::size_t j) const {
  const double z1 = lo_ + double(j) * bin_, z2 = std::min(hi_, z1 + bin_);
  return solid_[j] / (frames_ * area_ * (z2 - z1));
}

std::vector<double> SolidProfile::edges(const LayerRule& rule, double d) const {
  if (!(rule.solid > 0) || !(rule.min > 0) || !(rule.max >= rule.min) || !std::isfinite(rule.max))
    throw std::invalid_argument("layers: needs solid > 0 and 0 < min <= max");
  if (frames_ == 0 || !(area_ > 0)) throw std::invalid_argument("layers: no frame to measure phi on");
  const double target = rule.solid * d, thin = rule.min * d, thick = rule.max * d;
  std::vector<double> e{lo_};
  double held = 0;  // integral of phi dz since the last edge
  for (std::size_t j = 0; j < solid_.size(); ++j) {
    const double top = std::min(hi_, lo_ + double(j + 1) * bin_);
    held += phi(j) * (top - std::min(hi_, lo_ + double(j) * bin_));
    const double h = top - e.back();
    // a fine bin is the resolution: cut at its top once the layer holds its solid (and is not too
    // thin), or is as thick as allowed
    if ((held >= target && h >= thin * (1 - 1e-9)) || h >= thick * (1 - 1e-9)) {
      e.push_back(top);
      held = 0;
    }
  }
  if (e.back() < hi_) {
    // the last layer: to hi, merged into the one below when thinner than allowed
    if (e.size() > 1 && hi_ - e.back() < thin) e.back() = hi_;
    else e.push_back(hi_);
  }
  return e;
}

}  // namespace demcheck
