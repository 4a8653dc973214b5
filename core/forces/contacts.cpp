// SPDX-License-Identifier: MIT
#include "core/forces/contacts.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <unordered_map>

#include "core/forces/contact_pass_parts.hpp"
#include "core/forces/wall_pass.hpp"
#include "core/system/system.hpp"
#include "core/util/threads.hpp"

namespace demcheck {

namespace {

using contact_pass::Deepest;
using contact_pass::Lane;
using contact_pass::Lanes;
using contact_pass::PairConst;
using contact_pass::PairForce;
using contact_pass::clear_histories_outside;
using contact_pass::event_weight;
using contact_pass::pair_const;
using contact_pass::WallPass;
using contact_pass::vf;
using contact_pass::wf;

template <class Normal, class Tangential>
class ContactLoop final : public ContactForces {
 public:
  ContactLoop(const Normal& n, const Tangential& t, double wall_y) : normal_(n), tang_(t), walls_(n, t, wall_y) {}

  // The pair pass in lanes (contact_pass::Lanes): lane t owns a range of particles and the near
  // pairs whose first particle it owns (the list is sorted by pair, so both are contiguous). A
  // particle's contributions are added in ascending pair order, as one loop over the list adds
  // them, whatever the lane count: with more than one lane, the touching pairs whose second
  // particle a later lane owns ("cross" pairs) are evaluated first, all lanes in parallel; after a
  // barrier each lane adds the cross forces of the earlier lanes to its particles (they precede
  // all of its own pairs), then walks its own pairs, taking its cross pairs' forces from the
  // buffer. So 1, 2 or N threads give the same bits. A step that collects contacts is one lane.
  void compute(System& sys, std::vector<SnapshotContact>* collect) override {
    // A caller that built the list itself (not through VelocityVerlet) has not refiltered it.
    if (!sys.list.near_current())
      sys.list.refresh_near(sys.box, sys.particles.x, sys.particles.radius,
                            Tangential::kHasHistory ? &sys.pair_history : nullptr);
    Vec3* hist = Tangential::kHasHistory ? sys.pair_history.data() : nullptr;
    cache_near(sys);
    const std::size_t count = (collect || !split_loop(sys.particles.size())) ? 1 : static_cast<std::size_t>(threads());
    const bool same_lanes = lanes_.assign(sys.list, sys.particles.size(), count);
    const bool prev_valid = same_lanes && touch_version_ == sys.list.version();
    if (count == 1) {
      Lane& l = lanes_.lane(0);
      touching(sys, l, hist, prev_valid);
      own_pairs<false>(sys, l, hist, collect);
    } else {
#ifdef _OPENMP
#pragma omp parallel num_threads(static_cast<int>(count))
#endif
      {
        // The team may be smaller than asked (OMP_THREAD_LIMIT, OMP_DYNAMIC, a nested region):
        // each thread takes lanes in strides, so every lane runs whatever the team's size.
        const TeamPlace me = team_place();
        const std::size_t first = me.index, stride = me.size;
        for (std::size_t t = first; t < count; t += stride) {
          Lane& l = lanes_.lane(t);
          touching(sys, l, hist, prev_valid);
          cross_pairs(sys, l, hist);
        }
#ifdef _OPENMP
#pragma omp barrier
#endif
        for (std::size_t t = first; t < count; t += stride) {
          Lane& l = lanes_.lane(t);
          for (std::size_t u = 0; u < t; ++u) add_cross(sys, lanes_.lane(u), l);
          own_pairs<true>(sys, l, hist, nullptr);
        }
      }
    }
    touch_version_ = sys.list.version();
    Deepest deepest;
    for (std::size_t t = 0; t < count; ++t) deepest.merge(lanes_.lane(t).deepest);
    walls_.compute(sys, collect, deepest);
    sys.deepest = deepest.resolve(sys);
    sum_groups(sys);
  }

  void compute_reference(System& sys) override {
    std::unordered_map<std::uint64_t, Vec3> known;
    const auto& pairs = sys.list.pairs();
    if (Tangential::kHasHistory)
      for (std::size_t k = 0; k < pairs.size() && k < sys.pair_history.size(); ++k)
        known[key(pairs[k].first, pairs[k].second)] = sys.pair_history[k];
    Particles& p = sys.particles;
    for (std::size_t i = 0; i < p.size(); ++i)
      for (std::size_t j = i + 1; j < p.size(); ++j) {
        auto it = known.find(key(i, j));
        Vec3 h = it == known.end() ? Vec3(Vec3::Zero()) : it->second;
        pair(sys, i, j, h);
      }
    std::vector<std::vector<Vec3>> saved = sys.wall_history;
    Deepest ignored;
    walls_.compute(sys, nullptr, ignored, /*every=*/true);
    sys.wall_history.swap(saved);
    sum_groups(sys);
  }

 private:
  static std::uint64_t key(std::size_t i, std::size_t j) {
    return (static_cast<std::uint64_t>(i) << 32) | static_cast<std::uint64_t>(j);
  }

  // Each near pair's particles and sum of radii (what the overlap test reads, in one sequential
  // array) and its PairConst, rebuilt whenever near() changes: a refilter every few tens of steps.
  struct NearPair {
    std::uint32_t i, j;
    double rs;
  };
  void cache_near(const System& sys) {
    if (near_cache_version_ == sys.list.near_version() && near_pairs_.size() == sys.list.near().size()) return;
    const auto& pairs = sys.list.pairs();
    const auto& near = sys.list.near();
    near_pairs_.resize(near.size());
    near_const_.resize(near.size());
    for (std::size_t t = 0; t < near.size(); ++t) {
      const std::size_t i = static_cast<std::size_t>(pairs[near[t]].first), j = static_cast<std::size_t>(pairs[near[t]].second);
      near_const_[t] = pair_const(sys.particles, i, j);
      near_pairs_[t] = {static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j), near_const_[t].rs};
    }
    near_cache_version_ = sys.list.near_version();
  }

  // The lane's near pairs (VerletList::near: all that can touch) that overlap, in ascending order,
  // into l.touch[0, m); the histories of its pairs that stopped touching are cleared. Most near
  // pairs do not touch and which do is not predictable, so the test is a branch-free compaction.
  // It is the arithmetic of eval_pair, so the same verdict: the separation is x_i - x_j unless an
  // axis needs its periodic image (then Box::separation, whose shortcut gives those same bits
  // otherwise), and a NaN distance counts as touching and fails later, as there.
  void touching(const System& sys, Lane& l, Vec3* hist, bool prev_valid) {
    const auto& near = sys.list.near();
    const Box& box = sys.box;
    const Vec3* x = sys.particles.x.data();
    const Vec3 half = box.half_periods();
    l.prev.swap(l.touch);
    l.prev_m = l.m;
    l.cross.clear();
    l.deepest = Deepest{};
    if (l.touch.size() < l.slot1 - l.slot0) l.touch.resize(l.slot1 - l.slot0);  // grown only: no zero fill each step
    if (l.slot.size() < l.slot1 - l.slot0) l.slot.resize(l.slot1 - l.slot0);     // (touch and prev swap, slot does not)
    std::uint32_t* out = l.touch.data();
    std::uint32_t* slot = l.slot.data();
    const NearPair* q = near_pairs_.data();
    std::size_t m = 0;
    for (std::size_t t = l.slot0; t < l.slot1; ++t) {
      const std::size_t i = q[t].i, j = q[t].j;
      const double d2 = box.squared_separation(x[i], x[j], half);
      const double rs = q[t].rs;
      out[m] = near[t];
      slot[m] = static_cast<std::uint32_t>(t);
      m += d2 >= rs * rs ? 0 : 1;
    }
    l.m = m;
    if (Tangential::kHasHistory) {
      // Only a pair that touched last step can hold a history: clear those no longer touching
      // (both lists ascending). After a rebuild (new pair indices, histories carried over), or
      // when the lanes moved, look at every listed pair of the lane instead.
      if (prev_valid) {
        std::size_t t = 0;
        for (std::size_t e = 0; e < l.prev_m; ++e) {
          const std::uint32_t k = l.prev[e];
          while (t < m && out[t] < k) ++t;
          if (t == m || out[t] != k) hist[k].setZero();
        }
      } else {
        clear_histories_outside(l.k0, l.k1, out, m, hist);
      }
    }
  }

  // Phase 1 of a lane among several: its touching pairs whose second particle a later lane owns,
  // evaluated into l.cross in pair order.
  void cross_pairs(const System& sys, Lane& l, Vec3* hist) {
    for (std::size_t e = 0; e < l.m; ++e) {
      const std::uint32_t slot = l.slot[e];
      const NearPair& q = near_pairs_[slot];
      const PairConst& pc = near_const_[slot];
      if (pc.glued || q.j < l.p1) continue;
      Vec3 dummy = Vec3::Zero();
      int kz = 0;
      const Vec3 d = sys.box.separation(sys.particles.x[q.i], sys.particles.x[q.j], kz);
      Lane::Cross c;
      c.j = q.j;
      c.c.nxf.setZero();  // (left alone without a tangential law)
      c.c.depth = 0;      // (not read: the watch takes delta)
      eval_touching(sys, q.i, q.j, d, kz, pc, hist ? hist[l.touch[e]] : dummy, c.c);
      l.deepest.offer_overlap(c.c.delta, pc.r_min, l.touch[e]);
      l.cross.push_back(c);
    }
  }

  // Phase 2's start: the cross forces of an earlier lane `from` on the particles `to` owns.
  static void add_cross(System& sys, const Lane& from, const Lane& to) {
    Particles& p = sys.particles;
    for (const Lane::Cross& c : from.cross) {
      if (c.j < to.p0 || c.j >= to.p1) continue;
      p.f[c.j] -= c.c.force;
      if (Tangential::kHasHistory) p.torque[c.j] -= p.radius[c.j] * c.c.nxf;
    }
  }

  // A lane's own touching pairs, in blocks: first each pair's geometry and velocities, then its
  // laws and its sums. One pair's whole evaluation is a chain of loads, a root and divisions
  // longer than the core's window of instructions, so pairs evaluated one after the other barely
  // overlap; each short pass over a block does. A cross pair (evaluated in phase 1) adds its
  // buffered force to its first particle at its place in the order.
  // (Split: one lane of several; a lone lane has no cross pairs and skips their test.)
  template <bool Split>
  void own_pairs(System& sys, Lane& l, Vec3* hist, std::vector<SnapshotContact>* collect) {
    Particles& p = sys.particles;
    const Box& box = sys.box;
    // Locals: every force store may alias the lane's fields, which would then be reloaded.
    const std::uint32_t* touch = l.touch.data();
    const std::uint32_t* slots = l.slot.data();
    const NearPair* pairs = near_pairs_.data();
    const PairConst* consts = near_const_.data();
    const Lane::Cross* cross = l.cross.data();
    Lane::Staged* stage = l.stage.data();
    const std::size_t m = l.m, p1 = l.p1;
    Deepest deepest = l.deepest;
    std::size_t next_cross = 0;
    for (std::size_t t0 = 0; t0 < m; t0 += Lane::kBlock) {
      const std::size_t t1 = std::min(m, t0 + Lane::kBlock);
      std::size_t nb = 0;
      for (std::size_t t = t0; t < t1; ++t) {
        const NearPair& q = pairs[slots[t]];
        const PairConst& pc = consts[slots[t]];
        if (pc.glued) continue;  // two glued grains: internal to a rigid wall
        Lane::Staged& g = stage[nb++];
        g.t = static_cast<std::uint32_t>(t);
        if (Split && q.j >= p1) {
          g.cross = static_cast<std::int32_t>(next_cross++);
          continue;
        }
        g.cross = -1;
        int kz = 0;
        const Vec3 d = box.separation(p.x[q.i], p.x[q.j], kz);  // a register copy, not g.d: no reload
        prepare_touching(sys, q.i, q.j, d, kz, pc, g.s);
        g.d = d;
      }
      for (std::size_t b = 0; b < nb; ++b) {
        Lane::Staged& g = stage[b];
        const std::size_t k = touch[g.t];
        const NearPair& q = pairs[slots[g.t]];
        const std::size_t i = q.i, j = q.j;
        if (Split && g.cross >= 0) {
          const PairForce& c = cross[g.cross].c;
          p.f[i] += c.force;
          if (Tangential::kHasHistory) p.torque[i] -= p.radius[i] * c.nxf;
          continue;
        }
        Vec3 dummy = Vec3::Zero();
        PairForce c;
        finish_touching(sys, g.s, g.d, hist ? hist[k] : dummy, c);
        deepest.offer_overlap(c.delta, consts[slots[g.t]].r_min, k);
        p.f[i] += c.force;
        p.f[j] -= c.force;
        if (Tangential::kHasHistory) {
          p.torque[i] -= p.radius[i] * c.nxf;
          p.torque[j] -= p.radius[j] * c.nxf;
        }
        if (collect) collect->push_back({p.id[i], p.id[j], c.force, c.d, c.delta});
      }
    }
    l.deepest = deepest;
  }

  // The pair (i, j) with tangential history xi: false (and xi cleared) when the particles do not
  // touch or are both glued, else its contribution in `out`. `cached`: the pair's constants if
  // known (a near pair's), else they are computed, only for a pair that touches.
  bool eval_pair(const System& sys, std::size_t i, std::size_t j, const PairConst* cached, Vec3& xi,
                 PairForce& out) const {
    const Particles& p = sys.particles;
    int kz = 0;
    const Vec3 d = sys.box.separation(p.x[i], p.x[j], kz);
    const double rs = cached ? cached->rs : p.radius[i] + p.radius[j];
    if (d.squaredNorm() >= rs * rs) {
      if (Tangential::kHasHistory) xi.setZero();
      return false;
    }
    const PairConst pc = cached ? *cached : pair_const(p, i, j);
    if (pc.glued) return false;
    eval_touching(sys, i, j, d, kz, pc, xi, out);
    out.depth = out.delta / pc.r_min;
    return true;
  }

  // The same for a pair known to overlap, not both glued: d its separation i - j, kz the z image
  // crossed. Fills all of `out` but its depth.
  void eval_touching(const System& sys, std::size_t i, std::size_t j, const Vec3& d, int kz, const PairConst& pc,
                     Vec3& xi, PairForce& out) const {
    ContactState s;
    prepare_touching(sys, i, j, d, kz, pc, s);
    finish_touching(sys, s, d, xi, out);
  }
  // Its first part: the normal, the overlap and the relative velocities, into s.
  static void prepare_touching(const System& sys, std::size_t i, std::size_t j, const Vec3& d, int kz,
                               const PairConst& pc, ContactState& s) {
    const Particles& p = sys.particles;
    const double r2 = d.squaredNorm();
    const double r = std::sqrt(r2);
    const Vec3 n = d / r;
    s.n = n;
    s.delta = pc.rs - r;
    s.dt = sys.dt;
    s.r_eff = pc.r_eff;
    s.m_eff = pc.m_eff;
    // The image's velocity kz u e_x is taken from x alone (y - 0 and z - 0 are y and z: the same
    // bits), and each velocity is built in registers before it is stored: a Vec3 assembled in
    // memory from 8-byte stores and read back by 16-byte loads stalls the store forwarding.
    const double image_u = kz * sys.box.le_velocity();
    const Vec3 spin_h = p.radius[i] * p.omega[i] + p.radius[j] * p.omega[j];
    const Vec3 v_incr = relative(p.v[i], p.v[j], image_u, spin_h.cross(n));
    s.v_incr = v_incr;
    s.same_velocity = sys.scheme != ContactScheme::Consistent;  // then vf, wf are v, omega: the same sum
    if (s.same_velocity) {
      s.v_force = v_incr;
    } else {
      const Vec3 spin_f = p.radius[i] * wf(sys, i) + p.radius[j] * wf(sys, j);
      s.v_force = relative(vf(sys, i), vf(sys, j), image_u, spin_f.cross(n));
    }
  }
  // v_i - v_j - u e_x - c, component by component: ((v_i - v_j) - u) - c along x, (v_i - v_j) - c
  // along y and z (a - b - 0 is a - b, bit for bit, even for a zero), built in registers.
  static Vec3 relative(const Vec3& vi, const Vec3& vj, double u, const Vec3& c) {
    return Vec3(((vi.x() - vj.x()) - u) - c.x(), (vi.y() - vj.y()) - c.y(), (vi.z() - vj.z()) - c.z());
  }
  // Its second part: the laws and the history.
  void finish_touching(const System& sys, const ContactState& s, const Vec3& d, Vec3& xi, PairForce& out) const {
    const NormalResult nr = normal_.eval(s);
    const Vec3 ft = tang_.eval(s, nr, xi);
    const double fn = sys.scheme == ContactScheme::Consistent ? nr.fn + (event_weight(sys, s) - 1.0) * nr.jump : nr.fn;
    out.force = fn * s.n + ft;
    if (Tangential::kHasHistory) out.nxf = s.n.cross(ft);
    out.d = d;
    out.delta = s.delta;
  }

  // The reference path's pair: evaluated and applied at once.
  void pair(System& sys, std::size_t i, std::size_t j, Vec3& xi) {
    PairForce c;
    if (!eval_pair(sys, i, j, nullptr, xi, c)) return;
    Particles& p = sys.particles;
    p.f[i] += c.force;
    p.f[j] -= c.force;
    if (Tangential::kHasHistory) {
      p.torque[i] -= p.radius[i] * c.nxf;
      p.torque[j] -= p.radius[j] * c.nxf;
    }
  }

  static void sum_groups(System& sys) {
    for (RigidGroup& g : sys.groups) g.force.setZero();
    const Particles& p = sys.particles;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (!p.is_free(i)) sys.groups[p.group[i]].force += p.f[i];
  }

  Normal normal_;
  Tangential tang_;
  WallPass<Normal, Tangential> walls_;
  Lanes lanes_;  // the pair pass's lanes, each with its scratch
  std::uint64_t touch_version_ = ~std::uint64_t{0};  // list version the lanes' touch lists index
  std::vector<NearPair> near_pairs_;  // cache_near
  std::vector<PairConst> near_const_;
  std::uint64_t near_cache_version_ = ~std::uint64_t{0};
};

template <class Normal>
std::unique_ptr<ContactForces> with_tangential(const System& sys, const Normal& n) {
  if (sys.model.tangential == ContactModel::Tangential::History)
    return std::make_unique<ContactLoop<Normal, TangentialHistory>>(n, sys.model.history, sys.model.wall_y_eff);
  return std::make_unique<ContactLoop<Normal, TangentialNone>>(n, TangentialNone{}, sys.model.wall_y_eff);
}

}  // namespace

std::unique_ptr<ContactForces> make_contact_forces(const System& sys) {
  if (sys.model.normal == ContactModel::Normal::Hertz) return with_tangential(sys, sys.model.hertz);
  return with_tangential(sys, sys.model.linear);
}

}  // namespace demcheck
