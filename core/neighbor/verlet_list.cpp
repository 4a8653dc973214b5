// SPDX-License-Identifier: MIT
#include "core/neighbor/verlet_list.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "core/util/threads.hpp"

namespace demcheck {

namespace {
std::uint64_t key(const Pair& p) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(p.first)) << 32) |
         static_cast<std::uint32_t>(p.second);
}
}  // namespace

void VerletList::build(const Box& box, const std::vector<Vec3>& x, const std::vector<double>& radius,
                       int dimension, std::vector<Vec3>* history, bool brute_force,
                       bool keep_reference) {
  std::vector<Pair> fresh;
  fresh.reserve(pairs_.size() + 16);
  const std::size_t n = x.size();
  if (brute_force) {
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 1; j < n; ++j) {
        const double reach = radius[i] + radius[j] + skin_;
        if (box.separation(x[i], x[j]).squaredNorm() < reach * reach)
          fresh.emplace_back(static_cast<std::int32_t>(i), static_cast<std::int32_t>(j));
      }
  } else {
    double rmax = 0;
    for (double r : radius) rmax = std::max(rmax, r);
    cells_.build(box, x, 2.0 * rmax + skin_, dimension);
  }
  for (std::size_t i = 0; i < n && !brute_force; ++i) {
    const int c = cells_.cell_of(i);
    for (int nb : cells_.stencil(c)) {
      for (const std::int32_t* pj = cells_.begin(nb); pj != cells_.end(nb); ++pj) {
        const std::size_t j = static_cast<std::size_t>(*pj);
        if (j <= i) continue;
        const double reach = radius[i] + radius[j] + skin_;
        if (box.separation(x[i], x[j]).squaredNorm() < reach * reach)
          fresh.emplace_back(static_cast<std::int32_t>(i), static_cast<std::int32_t>(j));
      }
    }
  }
  // Cells are visited in sorted order, so pairs of one i are not sorted by j: sort for a
  // deterministic, cache-friendly order independent of the cell grid.
  std::sort(fresh.begin(), fresh.end());

  if (history) {
    std::unordered_map<std::uint64_t, Vec3> kept;
    for (std::size_t k = 0; k < pairs_.size() && k < history->size(); ++k)
      if ((*history)[k].squaredNorm() > 0) kept.emplace(key(pairs_[k]), (*history)[k]);
    history->assign(fresh.size(), Vec3::Zero());
    if (!kept.empty())
      for (std::size_t k = 0; k < fresh.size(); ++k) {
        auto it = kept.find(key(fresh[k]));
        if (it != kept.end()) (*history)[k] = it->second;
      }
  }
  pairs_.swap(fresh);
  ++version_;
  if (keep_reference) return;
  x_at_build_ = x;
  le_shift_ = 0.0;
  ++builds_;
}

bool VerletList::needs_rebuild(const Box& /*box*/, const std::vector<Vec3>& x) const {
  if (x.size() != x_at_build_.size()) return true;
  // The largest displacement: max is exact, so the split loop gives the serial answer.
  double max2 = 0;
  bool broken = false;  // max(a, NaN) would keep a and skip a broken particle
#ifdef _OPENMP
#pragma omp parallel for schedule(static) reduction(max : max2) reduction(|| : broken) if (split_loop(x.size()))
#endif
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double d2 = (x[i] - x_at_build_[i]).squaredNorm();
    if (!std::isfinite(d2)) broken = true;
    else max2 = std::max(max2, d2);
  }
  return broken || 2.0 * std::sqrt(max2) + std::fabs(le_shift_) > skin_;
}

std::vector<Pair> brute_force_contacts(const Box& box, const std::vector<Vec3>& x,
                                       const std::vector<double>& radius) {
  std::vector<Pair> out;
  for (std::size_t i = 0; i < x.size(); ++i)
    for (std::size_t j = i + 1; j < x.size(); ++j) {
      const double rs = radius[i] + radius[j];
      if (box.separation(x[i], x[j]).squaredNorm() < rs * rs)
        out.emplace_back(static_cast<std::int32_t>(i), static_cast<std::int32_t>(j));
    }
  return out;
}

}  // namespace demcheck
