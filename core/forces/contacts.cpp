// SPDX-License-Identifier: MIT
#include "core/forces/contacts.hpp"

#include <cmath>
#include <unordered_map>

#include "core/system/system.hpp"

namespace demcheck {

namespace {

template <class Normal, class Tangential>
class ContactLoop final : public ContactForces {
 public:
  ContactLoop(const Normal& n, const Tangential& t, double wall_y) : normal_(n), tang_(t), wall_y_(wall_y) {}

  void compute(System& sys, std::vector<SnapshotContact>* collect) override {
    sys.deepest = System::Deepest{};
    const auto& pairs = sys.list.pairs();
    Vec3* hist = Tangential::kHasHistory ? sys.pair_history.data() : nullptr;
    for (std::size_t k = 0; k < pairs.size(); ++k) {
      Vec3 dummy = Vec3::Zero();
      pair(sys, pairs[k].first, pairs[k].second, hist ? hist[k] : dummy, collect);
    }
    walls(sys, collect);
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
        pair(sys, i, j, h, nullptr);
      }
    std::vector<std::vector<Vec3>> saved = sys.wall_history;
    walls(sys, nullptr);
    sys.wall_history.swap(saved);
    sum_groups(sys);
  }

 private:
  static std::uint64_t key(std::size_t i, std::size_t j) {
    return (static_cast<std::uint64_t>(i) << 32) | static_cast<std::uint64_t>(j);
  }

  // Velocities the dashpots see (v_force) and the ones that grow the history (v, half step).
  static const Vec3& vf(const System& s, std::size_t i) {
    return s.scheme == ContactScheme::Consistent ? s.v_force[i] : s.particles.v[i];
  }
  static const Vec3& wf(const System& s, std::size_t i) {
    return s.scheme == ContactScheme::Consistent ? s.omega_force[i] : s.particles.omega[i];
  }

  void pair(System& sys, std::size_t i, std::size_t j, Vec3& xi, std::vector<SnapshotContact>* collect) {
    Particles& p = sys.particles;
    int kz = 0;
    const Vec3 d = sys.box.separation(p.x[i], p.x[j], kz);
    const double rs = p.radius[i] + p.radius[j];
    const double r2 = d.squaredNorm();
    if (r2 >= rs * rs) {
      if (Tangential::kHasHistory) xi.setZero();
      return;
    }
    const bool fi = p.is_free(i), fj = p.is_free(j);
    if (!fi && !fj) return;  // two glued grains: internal to a rigid wall
    const double r = std::sqrt(r2);
    ContactState s;
    s.n = d / r;
    s.delta = rs - r;
    const double depth = s.delta / std::min(p.radius[i], p.radius[j]);
    if (depth > sys.deepest.ratio) sys.deepest = {depth, p.id[i], p.id[j]};
    s.dt = sys.dt;
    s.r_eff = p.radius[i] * p.radius[j] / rs;
    s.m_eff = (fi && fj) ? p.mass[i] * p.mass[j] / (p.mass[i] + p.mass[j]) : (fi ? p.mass[i] : p.mass[j]);
    const Vec3 image_v = Vec3(kz * sys.box.le_velocity(), 0.0, 0.0);
    const Vec3 spin_f = p.radius[i] * wf(sys, i) + p.radius[j] * wf(sys, j);
    s.v_force = vf(sys, i) - vf(sys, j) - image_v - spin_f.cross(s.n);
    const Vec3 spin_h = p.radius[i] * p.omega[i] + p.radius[j] * p.omega[j];
    s.v_incr = p.v[i] - p.v[j] - image_v - spin_h.cross(s.n);

    const NormalResult nr = normal_.eval(s);
    const Vec3 ft = tang_.eval(s, nr, xi);
    const Vec3 force = (nr.fn + (event_weight(sys, s) - 1.0) * nr.jump) * s.n + ft;
    p.f[i] += force;
    p.f[j] -= force;
    if (Tangential::kHasHistory) {
      const Vec3 nxf = s.n.cross(ft);
      p.torque[i] -= p.radius[i] * nxf;
      p.torque[j] -= p.radius[j] * nxf;
    }
    if (collect) collect->push_back({p.id[i], p.id[j], force, d, s.delta});
  }

  void walls(System& sys, std::vector<SnapshotContact>* collect) {
    Particles& p = sys.particles;
    for (std::size_t w = 0; w < sys.walls.size(); ++w) {
      PlaneWall& wall = sys.walls[w];
      wall.force.setZero();
      Vec3* hist = Tangential::kHasHistory ? sys.wall_history[w].data() : nullptr;
      for (std::size_t i = 0; i < p.size(); ++i) {
        if (!p.is_free(i)) continue;
        const double h = wall.distance(p.x[i]);
        if (h >= p.radius[i]) {
          if (hist) hist[i].setZero();
          continue;
        }
        ContactState s;
        s.n = wall.normal;
        s.delta = p.radius[i] - h;
        if (s.delta / p.radius[i] > sys.deepest.ratio)
          sys.deepest = {s.delta / p.radius[i], p.id[i], -1 - static_cast<std::int64_t>(w)};
        s.dt = sys.dt;
        s.r_eff = p.radius[i];
        s.m_eff = p.mass[i];
        s.v_force = vf(sys, i) - wall.velocity - (p.radius[i] * wf(sys, i)).cross(s.n);
        s.v_incr = p.v[i] - wall.velocity - (p.radius[i] * p.omega[i]).cross(s.n);
        Vec3 dummy = Vec3::Zero();
        const NormalResult nr = eval_wall(s);
        const Vec3 ft = tang_.eval(s, nr, hist ? hist[i] : dummy);
        const Vec3 force = (nr.fn + (event_weight(sys, s) - 1.0) * nr.jump) * s.n + ft;
        p.f[i] += force;
        wall.force -= force;
        if (Tangential::kHasHistory) p.torque[i] -= p.radius[i] * s.n.cross(ft);
        if (collect) collect->push_back({p.id[i], -1 - static_cast<std::int64_t>(w), force, h * s.n, s.delta});
      }
    }
  }

  // Sub-step event correction (Consistent scheme). Velocity Verlet applies the force of step n+1
  // over [t_{n+1} - dt/2, t_{n+1} + dt/2]. A contact force that switches on (or off) at the
  // geometric contact time t0 inside a step -- the dashpot force jumps there -- is then applied
  // for dt instead of dt/2 + tau, tau = |t0 - t_{n+1}| = delta / |v_n|: a first-order error per
  // contact. Weighting the jumping part of the force (NormalResult::jump) in that one step by
  // 1/2 + tau/dt removes it; the continuous part is left to the midpoint rule. The weight is 1 for
  // every step whose contact lasts longer than dt on the side in question.
  static double event_weight(const System& sys, const ContactState& s) {
    if (sys.scheme != ContactScheme::Consistent || sys.dt <= 0) return 1.0;
    const double vn = std::fabs(s.v_force.dot(s.n));
    if (vn * sys.dt <= s.delta) return 1.0;
    return 0.5 + s.delta / (vn * sys.dt);
  }

  NormalResult eval_wall(const ContactState& s) const {
    if constexpr (std::is_same_v<Normal, NormalHertz>) return normal_.eval(s, wall_y_);
    else return normal_.eval(s);
  }

  static void sum_groups(System& sys) {
    for (RigidGroup& g : sys.groups) g.force.setZero();
    const Particles& p = sys.particles;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (!p.is_free(i)) sys.groups[p.group[i]].force += p.f[i];
  }

  Normal normal_;
  Tangential tang_;
  double wall_y_;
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
