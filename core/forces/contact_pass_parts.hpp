// SPDX-License-Identifier: MIT
// The pieces of the contact pass (core/forces/contacts.cpp) that do not depend on its contact
// laws: the deepest-contact record, a pair's constants and contribution, the lanes the pass is
// split into, the history clearing, the sub-step event weight of the Consistent scheme.
#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/model/contact_state.hpp"
#include "core/system/system.hpp"

namespace demcheck::contact_pass {

// The deepest contact of a pass, found in a fixed order: pairs by index, then walls (wall by
// wall, particle by particle). Ties go to the earliest, so per-thread bests merged by this rule
// give the serial answer.
struct Deepest {
  double ratio = 0;
  std::size_t order = 0;
  void offer(double r, std::size_t at) {
    if (r > ratio || (r == ratio && r > 0 && at < order)) {
      ratio = r;
      order = at;
    }
  }
  // offer(delta / r_min, at), with the division only where it can win: delta / r_min rounds
  // to at least `ratio` only if delta >= ratio r_min (1 - 2^-52), so the margin 1e-12 skips
  // no candidate (and a NaN, which offer() would not take either, is skipped).
  void offer_overlap(double delta, double r_min, std::size_t at) {
    if (!(delta >= ratio * r_min * (1.0 - 1e-12))) return;
    offer(delta / r_min, at);
  }
  void merge(const Deepest& o) { offer(o.ratio, o.order); }
  System::Deepest resolve(const System& sys) const {
    if (!(ratio > 0)) return System::Deepest{};
    const auto& pairs = sys.list.pairs();
    const Particles& p = sys.particles;
    if (order < pairs.size()) return {ratio, p.id[pairs[order].first], p.id[pairs[order].second]};
    const std::size_t at = order - pairs.size(), n = p.size();
    return {ratio, p.id[at % n], -1 - static_cast<std::int64_t>(at / n)};
  }
};

// What a pair's evaluation needs of its two particles alone (fixed while they are: cached per
// near pair by cache_near), each computed by one expression, so that the cached and the direct
// path give the same bits.
struct PairConst {
  double rs, r_eff, m_eff, r_min;
  bool glued;  // both glued: internal to a rigid wall, never evaluated
};
inline PairConst pair_const(const Particles& p, std::size_t i, std::size_t j) {
  PairConst c;
  c.rs = p.radius[i] + p.radius[j];
  const bool fi = p.is_free(i), fj = p.is_free(j);
  c.glued = !fi && !fj;
  c.r_eff = p.radius[i] * p.radius[j] / c.rs;
  c.m_eff = (fi && fj) ? p.mass[i] * p.mass[j] / (p.mass[i] + p.mass[j]) : (fi ? p.mass[i] : p.mass[j]);
  c.r_min = std::min(p.radius[i], p.radius[j]);
  return c;
}

// What one pair contributes: the force on i (j gets its negative), n x F_t (each particle's
// torque is minus its radius times it), and for the watch and the contact output the depth,
// separation vector and overlap.
struct PairForce {
  Vec3 force, nxf, d;
  double depth, delta;
};

// One lane of the pair pass: the particles [p0, p1) it owns, the near() slots [slot0, slot1)
// and list pairs [k0, k1) whose first particle it owns, and its scratch.
struct Lane {
  std::size_t p0 = 0, p1 = 0, slot0 = 0, slot1 = 0, k0 = 0, k1 = 0;
  std::vector<std::uint32_t> touch, prev;  // pair indices of its touching pairs, this step and the last
  std::vector<std::uint32_t> slot;         // the near() slot of each touch entry
  std::size_t m = 0, prev_m = 0;           // how many of touch and prev are this step's and the last's
  struct Cross {
    std::uint32_t j;  // the second particle, which a later lane owns
    PairForce c;
  };
  std::vector<Cross> cross;  // its cross pairs' contributions, in pair order
  Deepest deepest;
  // A pair's first part, staged for its second (the blocked pass); `cross` indexes cross, or -1.
  static constexpr std::size_t kBlock = 32;
  struct Staged {
    ContactState s;
    Vec3 d;
    std::uint32_t t;  // its entry in touch
    std::int32_t cross;
  };
  std::array<Staged, kBlock> stage;
};

// The pass's lanes: `count` ranges of particles, cut where the near pairs split evenly, each
// starting at a particle's first near pair (the list is sorted by pair: first, then second).
class Lanes {
 public:
  // Cut for this near list and count; true if the cuts are those of the last call (the lanes'
  // records of last step's touching pairs then still index their own pairs).
  template <class List>
  bool assign(const List& list, std::size_t n, std::size_t count) {
    if (version_ == list.near_version() && lanes_count_ == count && n_ == n) return true;
    const auto& pairs = list.pairs();
    const auto& near = list.near();
    const std::size_t nn = near.size();
    if (lanes_.size() < count) lanes_.resize(count);
    std::vector<std::size_t> p0(count + 1, 0);
    p0[count] = n;
    for (std::size_t t = 1; t < count; ++t) {
      const std::size_t at = nn * t / count;
      p0[t] = std::max(p0[t - 1], at < nn ? static_cast<std::size_t>(pairs[near[at]].first) : n);
    }
    bool same = lanes_count_ == count && n_ == n;
    for (std::size_t t = 0; t < count; ++t) {
      Lane& l = lanes_[t];
      const std::size_t slot0 = first_at_least(nn, p0[t], [&](std::size_t s) { return pairs[near[s]].first; });
      const std::size_t k0 = first_at_least(pairs.size(), p0[t], [&](std::size_t k) { return pairs[k].first; });
      // (the slots move at every refilter; a lane's record of touching pairs holds pair indices,
      // valid while its pairs [k0, k1) are the same)
      same = same && l.p0 == p0[t] && l.p1 == p0[t + 1] && l.k0 == k0;
      l.p0 = p0[t];
      l.p1 = p0[t + 1];
      l.slot0 = slot0;
      l.k0 = k0;
      if (t > 0) {
        lanes_[t - 1].slot1 = slot0;
        lanes_[t - 1].k1 = k0;
      }
    }
    same = same && lanes_[count - 1].k1 == pairs.size();
    lanes_[count - 1].slot1 = nn;
    lanes_[count - 1].k1 = pairs.size();
    version_ = list.near_version();
    lanes_count_ = count;
    n_ = n;
    return same;
  }
  Lane& lane(std::size_t t) { return lanes_[t]; }

 private:
  // The first s in [0, size) with first_of(s) >= p (first_of ascending), else size.
  template <class First>
  static std::size_t first_at_least(std::size_t size, std::size_t p, const First& first_of) {
    std::size_t lo = 0, hi = size;
    while (lo < hi) {
      const std::size_t mid = lo + (hi - lo) / 2;
      if (static_cast<std::size_t>(first_of(mid)) < p) lo = mid + 1;
      else hi = mid;
    }
    return lo;
  }
  std::vector<Lane> lanes_;
  std::uint64_t version_ = ~std::uint64_t{0};
  std::size_t lanes_count_ = 0, n_ = 0;
};

// Clear the history of every listed pair k in [k0, k1) that is not in keep[0, nk) (ascending).
inline void clear_histories_outside(std::size_t k0, std::size_t k1, const std::uint32_t* keep, std::size_t nk,
                                    Vec3* hist) {
  std::size_t t = 0;
  for (std::size_t k = k0; k < k1; ++k) {
    while (t < nk && keep[t] < k) ++t;
    if ((t == nk || keep[t] != k) && (hist[k].array() != 0.0).any()) hist[k].setZero();  // exact test
  }
}

// Velocities the dashpots see (v_force) and the ones that grow the history (v, half step).
inline const Vec3& vf(const System& s, std::size_t i) {
  return s.scheme == ContactScheme::Consistent ? s.v_force[i] : s.particles.v[i];
}
inline const Vec3& wf(const System& s, std::size_t i) {
  return s.scheme == ContactScheme::Consistent ? s.omega_force[i] : s.particles.omega[i];
}

// Sub-step event correction (Consistent scheme). Velocity Verlet applies the force of step n+1
// over [t_{n+1} - dt/2, t_{n+1} + dt/2]. A contact force that switches on (or off) at the
// geometric contact time t0 inside a step -- the dashpot force jumps there -- is then applied
// for dt instead of dt/2 + tau, tau = |t0 - t_{n+1}| = delta / |v_n|: a first-order error per
// contact. Weighting the jumping part of the force (NormalResult::jump) in that one step by
// 1/2 + tau/dt removes it; the continuous part is left to the midpoint rule. The weight is 1 for
// every step whose contact lasts longer than dt on the side in question.
inline double event_weight(const System& sys, const ContactState& s) {
  if (sys.scheme != ContactScheme::Consistent || sys.dt <= 0) return 1.0;
  const double vn = std::fabs(s.v_force.dot(s.n));
  if (vn * sys.dt <= s.delta) return 1.0;
  return 0.5 + s.delta / (vn * sys.dt);
}

}  // namespace demcheck::contact_pass
