// SPDX-License-Identifier: MIT
// The pieces of the contact pass (core/forces/contacts.cpp) that do not depend on its contact
// laws: the deepest-contact record, a pair's constants, the history clearing, the sub-step
// event weight of the Consistent scheme.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>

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

// Clear the history of every listed pair k < np that is not in keep[0, nk) (ascending).
inline void clear_histories_outside(std::size_t np, const std::uint32_t* keep, std::size_t nk, Vec3* hist) {
  std::size_t t = 0;
  for (std::size_t k = 0; k < np; ++k) {
    while (t < nk && keep[t] < k) ++t;
    if ((t == nk || keep[t] != k) && (hist[k].array() != 0.0).any()) hist[k].setZero();  // exact test
  }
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
