// SPDX-License-Identifier: MIT
#include "core/neighbor/verlet_list.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>

#include "core/util/threads.hpp"

namespace demcheck {

void VerletList::build(const Box& box, const std::vector<Vec3>& x, const std::vector<double>& radius,
                       int dimension, std::vector<Vec3>* history, bool brute_force,
                       bool keep_reference) {
  // The histories that are not zero (touching pairs: a few per particle), in pair order, merged
  // below with the sorted new list. A hash map of them made the rebuild 2.6x slower at N = 1e5
  // (docs/benchmarks.md). Then the old list and histories are freed before the new ones are
  // allocated: at 1e6 spheres each is 24-72 MB, and holding old and new at once made a rebuild
  // the run's memory peak.
  std::vector<std::pair<Pair, Vec3>> kept;
  if (history) {
    for (std::size_t k = 0; k < pairs_.size() && k < history->size(); ++k)
      if ((*history)[k].squaredNorm() > 0) kept.emplace_back(pairs_[k], (*history)[k]);
    const auto by_pair = [](const std::pair<Pair, Vec3>& a, const std::pair<Pair, Vec3>& b) { return a.first < b.first; };
    if (!std::is_sorted(kept.begin(), kept.end(), by_pair)) std::sort(kept.begin(), kept.end(), by_pair);  // a restored list
  }
  const std::size_t last = pairs_.size();
  std::vector<Pair>().swap(pairs_);
  std::vector<Pair> fresh;
  fresh.reserve(last + last / 32 + 16);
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
  int scratch[CellList::kMaxInterior];
  for (std::size_t i = 0; i < n && !brute_force; ++i) {
    const int c = cells_.cell_of(i);
    for (int nb : cells_.stencil(c, scratch)) {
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
  // The first build grows the list by doubling: give back what it over-allocated (later builds
  // reserve the last size plus 3 %).
  if (fresh.capacity() > fresh.size() + fresh.size() / 8 + 16) fresh.shrink_to_fit();

  if (history) {
    history->clear();  // its kept entries are out; reallocate only if it must grow, after freeing
    if (history->capacity() < fresh.size()) {
      std::vector<Vec3>().swap(*history);
      history->reserve(fresh.size() + fresh.size() / 32);
    }
    history->assign(fresh.size(), Vec3::Zero());
    std::size_t k = 0;
    for (const auto& [pair, xi] : kept) {
      while (k < fresh.size() && fresh[k] < pair) ++k;
      if (k == fresh.size()) break;
      if (fresh[k] == pair) (*history)[k] = xi;
    }
  }
  pairs_.swap(fresh);
  ++version_;
  if (keep_reference) return;
  pairs_at_build_ = static_cast<long>(pairs_.size());
  x_at_build_ = x;
  le_shift_ = 0.0;
  ++builds_;
}

namespace {
// The largest displacement since `ref` (and the largest radius): in the sheared frame when s != 0,
// u_i = x_i - ref_i - s (ref_i.z - zc) e_x. NaN or infinite positions give infinity. max is
// exact, so any order of the terms (the split loop's threads) gives the same answer. The plain
// loop runs every step over every particle: it reads raw doubles and keeps no branch (a NaN fails
// d2 <= DBL_MAX, which max() would skip). GCC keeps it scalar (a max reduction by select is not
// vectorised without -ffast-math); four independent maxima gave 1.00-1.02x on the dense shear,
// whose step streams this loop's x and ref from L3, so it stays one (docs/benchmarks.md).
struct Reach {
  double max2 = 0, rmax = 0;
  bool broken = false;
};
Reach largest_range(const double* x, const double* ref, const double* radius, std::size_t lo, std::size_t hi,
                    double s, double zc) {
  double max2 = 0, rm = 0;
  unsigned bad = 0;
  for (std::size_t i = lo; i < hi; ++i) {
    const double ux = (x[3 * i] - ref[3 * i]) - s * (ref[3 * i + 2] - zc);
    const double uy = x[3 * i + 1] - ref[3 * i + 1], uz = x[3 * i + 2] - ref[3 * i + 2];
    const double d2 = (ux * ux + uy * uy) + uz * uz;
    bad |= !(d2 <= DBL_MAX);
    max2 = d2 > max2 ? d2 : max2;
    rm = radius[i] > rm ? radius[i] : rm;
  }
  return {max2, rm, bad != 0};
}
void largest_displacement(const std::vector<Vec3>& x, const std::vector<Vec3>& ref, const std::vector<double>& radius,
                          double s, double zc, double& umax, double& rmax) {
  static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 rows are three packed doubles");
  const double *px = x.data()->data(), *pr = ref.data()->data();
  const std::size_t n = x.size();
  Reach all;
  if (!split_loop(n)) {
    all = largest_range(px, pr, radius.data(), 0, n, s, zc);
  } else {
    double max2 = 0, rm = 0;
    bool broken = false;
#ifdef _OPENMP
#pragma omp parallel reduction(max : max2, rm) reduction(|| : broken)
#endif
    {
      const TeamPlace me = team_place();
      const std::size_t lo = n * me.index / me.size, hi = n * (me.index + 1) / me.size;
      const Reach mine = largest_range(px, pr, radius.data(), lo, hi, s, zc);
      max2 = std::max(max2, mine.max2);
      rm = std::max(rm, mine.rmax);
      broken = broken || mine.broken;
    }
    all = {max2, rm, broken};
  }
  umax = all.broken ? INFINITY : std::sqrt(all.max2);
  rmax = all.rmax;
}
}  // namespace

// In a Lees-Edwards box (with `affine`: nothing else deformed the box since the reference) the
// displacements are measured in the sheared frame: u_i = x_i - x_i0 - s (z_i0 - z_c) e_x, s the
// strain since (the offset travelled over L_z). A pair's separation then changes by
// u_i - u_j + s Z0 e_x, Z0 the z separation of its image at the reference, and a pair that touches
// now has |Z0| < 2 R_max + 2 u_max. So it has closed in by at most
//   2 u_max + |s| (2 R_max + 2 u_max)
// which replaces 2 max|x_i - x_i0| + |offset travelled| of the lab frame: the affine flow moves
// neighbours together, and only its gradient across one pair counts, not across the box.
//
// Two levels: while the near list's criterion holds (closing since its refilter <= near_skin), the
// list holds too, because each refilter checked the list with the margin the next near period
// can use up: closing since the build <= C1 + |s1| near_skin + near_skin, C1 the closing bound
// from the build to the refilter and s1 its strain (the Z0 bound of the first stretch grows by the
// second's 2 u <= near_skin). So a step measures one displacement, and the list's only at a refilter.
//
// The near skin adapts (adapted_near_skin): each step tests every near pair, each refilter every
// listed pair. With N_near = N_touch + rho s near pairs at near skin s, and a refilter every
// T = s / w steps, the cost per step a (N_touch + rho s) + b N_list / T is least where its two
// s-dependent parts are equal: a E = b N_list / T, E = N_near - N_touch the near pairs that do not
// touch. Both parts scale with s (E ~ s, 1 / T ~ 1 / s), so the skin that balances them is
// s sqrt(b N_list / (T a E)). At the end of each near period that its criterion ended, the skin
// moves to that value (by at most a factor 2, within [kNearMin, kNearMax] skin), from E counted at
// the period's refilter, T its length in steps and N_list the list's size at its build: values
// that the brute-force mode (whose list is rebuilt every step) sees the same, so both keep one
// schedule. The update comes before the list's margin check below, which then allows for it.
double VerletList::adapted_near_skin() const {
  const double refilter = kRefilterCost * static_cast<double>(pairs_at_build_) / static_cast<double>(std::max<long>(near_age_, 1));
  const double extra = static_cast<double>(near_extra_);
  const double factor = extra > 0 ? std::clamp(std::sqrt(refilter / extra), 0.5, 2.0) : 2.0;
  return std::clamp(near_skin_ * factor, kNearMin * skin_, kNearMax * skin_);
}

bool VerletList::needs_rebuild(const Box& box, const std::vector<Vec3>& x, const std::vector<double>& radius,
                               bool affine) {
  near_due_ = true;
  ++near_age_;
  if (x.size() != x_at_build_.size() || radius.size() != x.size()) return true;
  const bool sheared = affine && box.lees_edwards && box.length.z() > 0;
  const double zc = box.lo.z() + 0.5 * box.length.z();
  const auto closing = [&](double shift, double u, double rmax) {
    const double s = sheared ? shift / box.length.z() : 0.0;
    return sheared ? 2.0 * u + std::fabs(s) * (2.0 * rmax + 2.0 * u) : 2.0 * u + std::fabs(shift);
  };
  double u = 0, rmax = 0;
  if (x_at_near_.size() == x.size() && near_builds_ == builds_) {
    const double shift = le_shift_ - le_shift_at_near_;
    largest_displacement(x, x_at_near_, radius, sheared ? shift / box.length.z() : 0.0, zc, u, rmax);
    if (closing(shift, u, rmax) <= near_skin_) {
      near_due_ = false;
      return false;
    }
    near_skin_ = adapted_near_skin();  // this near period ended on its criterion: its length tells
  }
  largest_displacement(x, x_at_build_, radius, sheared ? le_shift_ / box.length.z() : 0.0, zc, u, rmax);
  const double s1 = sheared ? le_shift_ / box.length.z() : 0.0;
  return !(closing(le_shift_, u, rmax) + near_skin_ * (1.0 + std::fabs(s1)) <= skin_);
}

void VerletList::refresh_near(const Box& box, const std::vector<Vec3>& x, const std::vector<double>& radius,
                              std::vector<Vec3>* history) {
  // Two things: the schedule (the reference the criterion measures from, moved when it is due or
  // the list was built: the same steps in the brute-force mode, whose list changes every step)
  // and the content (refiltered then, and whenever the list changed).
  const bool due = near_due_ || near_builds_ != builds_ || x_at_near_.size() != x.size();
  const bool changed = near_version_ != version_;
  if (!due && !changed) return;
  const bool had = !changed;  // near_ indexes this list: histories of pairs that leave it to clear
  // A branch-free compaction (which pairs are in is not predictable), with the minimum image only
  // for a pair that needs it: Box::separation's shortcut gives the same bits otherwise.
  std::vector<std::uint32_t> fresh(pairs_.size());
  const Vec3 half = box.half_periods();
  const double near_skin = near_skin_;
  const Pair* pairs = pairs_.data();
  // Pairs [k0, k1) compacted into fresh from k0 on; returns how many are in, and counts the
  // touching ones.
  const auto filter = [&](std::size_t k0, std::size_t k1, std::size_t& touching) {
    std::uint32_t* out = fresh.data() + k0;
    std::size_t m = 0, touch = 0;
    for (std::size_t k = k0; k < k1; ++k) {
      const std::size_t i = static_cast<std::size_t>(pairs[k].first), j = static_cast<std::size_t>(pairs[k].second);
      const double d2 = box.squared_separation(x[i], x[j], half);
      const double rs = radius[i] + radius[j], reach = rs + near_skin;
      // A NaN distance stays in, as the contact loop treats it as touching.
      out[m] = static_cast<std::uint32_t>(k);
      m += d2 >= reach * reach ? 0 : 1;
      touch += d2 < rs * rs ? 1 : 0;
    }
    touching = touch;
    return m;
  };
  // Near pairs in [k0, k1) that left (both lists ascending: near_ from e0, fresh's [f0, f1)):
  // apart, so their history is cleared.
  const auto clear_left = [&](std::size_t k1, std::size_t e0, std::size_t f0, std::size_t f1) {
    std::size_t t = f0;
    for (std::size_t e = e0; e < near_.size() && near_[e] < k1; ++e) {
      const std::uint32_t k = near_[e];
      while (t < f1 && fresh[t] < k) ++t;
      if ((t == f1 || fresh[t] != k) && k < history->size()) (*history)[k].setZero();
    }
  };
  std::size_t m = 0, touching = 0;
  if (!split_loop(pairs_.size())) {
    m = filter(0, pairs_.size(), touching);
    if (had && history) clear_left(pairs_.size(), 0, 0, m);
  } else {
    // In chunks of the pair range, one a thread, each compacted in place; then the chunks are
    // moved together: the same list as one pass gives.
    std::vector<std::size_t> count(static_cast<std::size_t>(threads()) + 1, 0), touch(count.size(), 0);
#ifdef _OPENMP
#pragma omp parallel num_threads(threads())
#endif
    {
      const TeamPlace me = team_place();
      const std::size_t nt = me.size, t = me.index;
      const std::size_t k0 = pairs_.size() * t / nt, k1 = pairs_.size() * (t + 1) / nt;
      count[t] = filter(k0, k1, touch[t]);
      if (had && history) {
        const std::size_t e0 = static_cast<std::size_t>(std::lower_bound(near_.begin(), near_.end(), k0) - near_.begin());
        clear_left(k1, e0, k0, k0 + count[t]);
      }
#ifdef _OPENMP
#pragma omp barrier
#pragma omp single
#endif
      for (std::size_t u = 0; u < nt; ++u) {
        const std::size_t k0u = pairs_.size() * u / nt;
        if (k0u != m) std::copy(fresh.begin() + static_cast<std::ptrdiff_t>(k0u), fresh.begin() + static_cast<std::ptrdiff_t>(k0u + count[u]),
                                fresh.begin() + static_cast<std::ptrdiff_t>(m));
        m += count[u];
        touching += touch[u];
      }
    }
  }
  fresh.resize(m);
  near_.swap(fresh);
  ++near_stamp_;
  near_version_ = version_;
  near_due_ = false;
  if (!due) return;
  x_at_near_ = x;
  le_shift_at_near_ = le_shift_;
  near_builds_ = builds_;
  ++near_refreshes_;
  near_extra_ = static_cast<long>(near_.size() - touching);
  near_age_ = 0;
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
