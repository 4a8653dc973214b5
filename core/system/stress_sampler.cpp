// SPDX-License-Identifier: MIT
#include "core/system/stress_sampler.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace demcheck {

bool fold_segment(double zi, double bz, const Mat3& t, double lo, double bin, bool periodic, std::vector<Mat3>& bins) {
  const long long nb = static_cast<long long>(bins.size());
  if (periodic) zi -= std::floor((zi - lo) / (double(nb) * bin)) * (double(nb) * bin);  // into [lo, lo + L)
  const double a = std::min(zi - bz, zi), b = std::max(zi - bz, zi), len = b - a;
  bool inside = true;
  auto add = [&](long long k, double frac) {
    if (!(frac > 0)) return;  // a piece of no length: a segment ending on a bin edge (the box's top too)
    if (periodic) k = ((k % nb) + nb) % nb;
    else if (k < 0 || k >= nb) {
      inside = false;
      return;
    }
    bins[static_cast<std::size_t>(k)].noalias() += frac * t;
  };
  if (len <= 1e-12 * bin) {
    // A point on the bins' own bounds (a wall contact at the box's top or bottom) is inside them.
    long long k = static_cast<long long>(std::floor((zi - lo) / bin));
    if (!periodic && k == nb && zi - (lo + double(nb) * bin) <= 1e-12 * bin) k = nb - 1;
    if (!periodic && k == -1 && lo - zi <= 1e-12 * bin) k = 0;
    add(k, 1.0);
    return inside;
  }
  const long long k0 = static_cast<long long>(std::floor((a - lo) / bin));
  const long long k1 = static_cast<long long>(std::floor((b - lo) / bin));
  if (k1 <= k0) {
    add(k0, 1.0);
    return inside;
  }
  // The end bins hold the pieces from a up and down to b; the bins between are covered whole and
  // each gets the same share bin / len (one scaled tensor for all of them: the pass's hot loop).
  const double inv = 1.0 / len;
  add(k0, (lo + double(k0 + 1) * bin - a) * inv);
  add(k1, (b - (lo + double(k1) * bin)) * inv);
  if (k1 > k0 + 1) {
    const Mat3 share = (bin * inv) * t;
    for (long long k = k0 + 1; k < k1; ++k) {
      if (periodic) bins[static_cast<std::size_t>(((k % nb) + nb) % nb)] += share;
      else if (k >= 0 && k < nb) bins[static_cast<std::size_t>(k)] += share;
      else inside = false;
    }
  }
  return inside;
}

StressSampler::StressSampler(const System& s, double bin) {
  if (!(bin > 0) || !std::isfinite(bin))
    throw std::invalid_argument("output.contact_stress.bin must be > 0, got " + std::to_string(bin));
  const double length = s.box.length.z();
  lo_ = s.box.lo.z();
  periodic_ = s.box.periodic[2];
  std::size_t n = 0;
  if (periodic_) {
    n = static_cast<std::size_t>(std::max(1.0, std::round(length / bin)));
    bin_ = length / double(n);
  } else {
    n = static_cast<std::size_t>(std::max(1.0, std::ceil(length / bin)));
    bin_ = bin;
  }
  if (n > 10'000'000)
    throw std::invalid_argument("output.contact_stress.bin " + std::to_string(bin) + " makes " + std::to_string(n) +
                                " bins over the box's z edge; give a coarser bin");
  sum_.assign(n, Mat3::Zero());
  const std::vector<std::int64_t>& id = s.particles.id;
  const std::int64_t max_id = id.empty() ? 0 : *std::max_element(id.begin(), id.end());
  const std::int64_t min_id = id.empty() ? 0 : *std::min_element(id.begin(), id.end());
  if (min_id >= 0 && max_id < 4 * std::int64_t(id.size()) + 16) {
    dense_.assign(static_cast<std::size_t>(max_id) + 1, -1);
    for (std::size_t i = 0; i < id.size(); ++i) dense_[static_cast<std::size_t>(id[i])] = std::int64_t(i);
  } else {
    for (std::size_t i = 0; i < id.size(); ++i) sparse_.push_back({id[i], i});
    std::sort(sparse_.begin(), sparse_.end());
  }
}

std::size_t StressSampler::index_of(std::int64_t id) const {
  if (!dense_.empty()) {
    if (id >= 0 && std::size_t(id) < dense_.size() && dense_[std::size_t(id)] >= 0) return std::size_t(dense_[std::size_t(id)]);
  } else {
    const auto it = std::lower_bound(sparse_.begin(), sparse_.end(), std::pair<std::int64_t, std::size_t>{id, 0});
    if (it != sparse_.end() && it->first == id) return it->second;
  }
  throw std::logic_error("contact stress sampler: a contact names particle id " + std::to_string(id) +
                         ", which the run does not have");
}

void StressSampler::add(const System& s, const std::vector<SnapshotContact>& contacts) {
  const std::vector<Vec3>& x = s.particles.x;
  for (const SnapshotContact& c : contacts) {
    const Mat3 t = c.force * c.branch.transpose();
    if (!fold_segment(x[index_of(c.i)].z(), c.branch.z(), t, lo_, bin_, periodic_, sum_)) outside_ += 1.0;
  }
  ++samples_;
}

StressProfile StressSampler::take() {
  StressProfile p;
  p.lo = lo_;
  p.bin = bin_;
  p.samples = samples_;
  p.value.assign(sum_.size(), Mat3::Zero());
  if (samples_ > 0) {
    const double inv = 1.0 / double(samples_);
    for (std::size_t k = 0; k < sum_.size(); ++k) p.value[k] = inv * sum_[k];
    p.outside = outside_ * inv;
  }
  for (Mat3& m : sum_) m.setZero();
  samples_ = 0;
  outside_ = 0;
  return p;
}

std::vector<double> StressSampler::state() const {
  std::vector<double> out;
  out.reserve(9 * sum_.size() + 2);
  for (const Mat3& m : sum_)
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) out.push_back(m(r, c));
  out.push_back(double(samples_));
  out.push_back(outside_);
  return out;
}

void StressSampler::restore(const std::vector<double>& state) {
  if (state.size() != 9 * sum_.size() + 2)
    throw std::invalid_argument("contact stress sampler: the checkpoint holds " + std::to_string(state.size()) +
                                " values, this run's bins need " + std::to_string(9 * sum_.size() + 2));
  for (std::size_t k = 0; k < sum_.size(); ++k)
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) sum_[k](r, c) = state[9 * k + 3 * r + c];
  samples_ = static_cast<std::int64_t>(state[9 * sum_.size()]);
  outside_ = state[9 * sum_.size() + 1];
}

}  // namespace demcheck
