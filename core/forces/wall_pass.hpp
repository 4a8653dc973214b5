// SPDX-License-Identifier: MIT
// The particle-wall part of the contact pass (core/forces/contacts.cpp), for one (normal,
// tangential) law pair: each wall's contacts with the particles that can reach it
// (core/forces/wall_candidates.hpp), their forces on the particles and on the wall.
#pragma once
#include <cstdint>
#include <type_traits>
#include <vector>

#include "core/forces/contact_pass_parts.hpp"
#include "core/forces/wall_candidates.hpp"
#include "core/io/snapshot.hpp"
#include "core/model/normal_hertz.hpp"
#include "core/system/system.hpp"
#include "core/util/threads.hpp"

namespace demcheck::contact_pass {

template <class Normal, class Tangential>
class WallPass {
 public:
  WallPass(const Normal& n, const Tangential& t, double wall_y) : normal_(n), tang_(t), wall_y_(wall_y) {}

  // Particle-wall contacts, wall by wall, over the particles that can touch it (WallCandidates;
  // all of them when it says so). Each particle's force is evaluated (in parallel when the loop
  // is split: a particle and its wall history are its own) into buf_, then added to the
  // particle and summed onto the wall in particle order, as one thread would.
  // `every`: evaluate every particle, candidates untouched (the reference path, which must not
  // lean on the optimisation it checks).
  void compute(System& sys, std::vector<SnapshotContact>* collect, Deepest& deepest, bool every = false) {
    Particles& p = sys.particles;
    const std::size_t n = p.size(), base = sys.list.pairs().size();
    if (sys.walls.empty()) return;  // no scratch of 89 bytes a particle for nothing
    buf_.resize(n);
    live_.resize(n);
    for (std::size_t w = 0; w < sys.walls.size(); ++w) {
      Wall& wall = sys.walls[w];
      wall.force.setZero();
      Vec3* hist = Tangential::kHasHistory ? sys.wall_history[w].data() : nullptr;
      const std::vector<std::uint32_t>* some = every ? nullptr : candidates_.get(sys, w);
      const std::uint32_t* member = some ? some->data() : nullptr;
      const std::size_t count = some ? some->size() : n;
      const auto eval = [&](std::size_t e, Deepest& best) {
        const std::size_t i = member ? member[e] : e;
        live_[i] = p.is_free(i) && eval_wall_contact(sys, wall, i, hist, buf_[i]);
        if (live_[i]) best.offer(buf_[i].depth, base + w * n + i);
      };
      if (collect || !split_loop(count)) {
        // A plain loop: an OpenMP region whose if() is false still calls its body out of line.
        for (std::size_t e = 0; e < count; ++e) eval(e, deepest);
      } else {
#ifdef _OPENMP
#pragma omp parallel
#endif
        {
          Deepest mine;
#ifdef _OPENMP
#pragma omp for schedule(static) nowait
#endif
          for (std::size_t e = 0; e < count; ++e) eval(e, mine);
#ifdef _OPENMP
#pragma omp critical(demcheck_deepest)
#endif
          deepest.merge(mine);
        }
      }
      for (std::size_t e = 0; e < count; ++e) {
        const std::size_t i = member ? member[e] : e;
        if (!live_[i]) continue;
        const PairForce& c = buf_[i];
        p.f[i] += c.force;
        wall.force -= c.force;
        if (Tangential::kHasHistory) p.torque[i] -= p.radius[i] * c.nxf;
        if (collect) collect->push_back({p.id[i], -1 - static_cast<std::int64_t>(w), c.force, c.d, c.delta});
      }
    }
  }


 private:
  bool eval_wall_contact(const System& sys, const Wall& wall, std::size_t i, Vec3* hist, PairForce& out) const {
    const Particles& p = sys.particles;
    ContactState s;
    if (wall.surely_apart(p.x[i], p.radius[i])) {
      if (hist) hist[i].setZero();
      return false;
    }
    const double h = wall.distance(p.x[i], s.n);
    if (h >= p.radius[i]) {
      if (hist) hist[i].setZero();
      return false;
    }
    s.delta = p.radius[i] - h;
    s.dt = sys.dt;
    s.r_eff = p.radius[i];
    s.m_eff = p.mass[i];
    // The wall's material velocity at the surface point under the grain (a turning wall slides).
    const Vec3 vw = wall.rotates() ? wall.surface_velocity(p.x[i] - h * s.n) : wall.velocity;
    s.v_incr = p.v[i] - vw - (p.radius[i] * p.omega[i]).cross(s.n);
    s.same_velocity = sys.scheme != ContactScheme::Consistent;
    s.v_force = s.same_velocity ? s.v_incr : Vec3(vf(sys, i) - vw - (p.radius[i] * wf(sys, i)).cross(s.n));
    Vec3 dummy = Vec3::Zero();
    const NormalResult nr = eval_wall(s);
    const Vec3 ft = tang_.eval(s, nr, hist ? hist[i] : dummy);
    out.force = (nr.fn + (event_weight(sys, s) - 1.0) * nr.jump) * s.n + ft;
    if (Tangential::kHasHistory) out.nxf = s.n.cross(ft);
    out.d = h * s.n;
    out.delta = s.delta;
    out.depth = s.delta / p.radius[i];
    return true;
  }

  NormalResult eval_wall(const ContactState& s) const {
    if constexpr (std::is_same_v<Normal, NormalHertz>) return normal_.eval(s, wall_y_);
    else return normal_.eval(s);
  }

  Normal normal_;
  Tangential tang_;
  double wall_y_;
  WallCandidates candidates_;
  // Scratch (kept between steps to avoid reallocating).
  std::vector<PairForce> buf_;
  std::vector<std::uint8_t> live_;
};

}  // namespace demcheck::contact_pass
