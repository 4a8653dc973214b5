// SPDX-License-Identifier: MIT
#include "core/integrate/verlet.hpp"

#include "core/integrate/overdamped.hpp"
#include "core/integrate/wall_drive.hpp"
#include "core/util/threads.hpp"

namespace demcheck {

VelocityVerlet::VelocityVerlet(System& sys) : sys_(sys), contacts_(make_contact_forces(sys)) {}

void VelocityVerlet::refresh_neighbors(bool force, bool estimated) {
  System& s = sys_;
  Particles& p = s.particles;
  const bool brute = s.neighbor_mode == NeighborMode::BruteForce;
  // A compression remaps the box besides its Lees-Edwards images: measure in the lab frame while
  // it runs, and rebuild at its end, so that the sheared frame's reference is never a compressed
  // state (decided from the clock, so a resumed run decides the same).
  const bool compressing = s.compress.active() && s.time < s.compress.duration;
  const bool compressed = s.compress.active() && !compressing && s.time - s.dt < s.compress.duration;
  const bool due = force || compressed || s.list.needs_rebuild(s.box, p.x, p.radius, !compressing);
  const bool hist = s.model.tangential == ContactModel::Tangential::History;
  if (!due && !brute) {
    s.list.refresh_near(s.box, p.x, p.radius, hist ? &s.pair_history : nullptr);
    return;
  }
  // Particles are wrapped only when the Verlet criterion says so, in both modes, so that the
  // brute-force reference sees bit-identical positions.
  if (due) {
    const double h = 0.5 * s.dt;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const double vx = p.v[i].x();
      s.box.wrap(p.x[i], p.v[i]);
      // The first pass's estimate from the shifted velocity, as a pass after the wrap gives it
      // (f still holds F(n), f_prev F(n-1)).
      if (estimated && !(p.v[i].x() == vx))
        s.v_force[i] = p.v[i] + h * p.inv_mass[i] * (2.0 * p.f[i] - s.f_prev[i]);
    }
  }
  s.list.build(s.box, p.x, p.radius, s.dimension, hist ? &s.pair_history : nullptr, brute, !due);
  s.list.refresh_near(s.box, p.x, p.radius, hist ? &s.pair_history : nullptr);
}

void VelocityVerlet::compute_forces(std::vector<SnapshotContact>* collect, bool zeroed) {
  Particles& p = sys_.particles;
  if (!zeroed)
    parallel_for(p.size(), [&](std::size_t i) {
      p.f[i].setZero();
      p.torque[i].setZero();
    });
  contacts_->compute(sys_, collect);
  for (auto& term : sys_.terms) term->apply(sys_);
}

void VelocityVerlet::setup(std::vector<SnapshotContact>* collect) {
  System& s = sys_;
  Particles& p = s.particles;
  if (s.model.tangential == ContactModel::Tangential::History)
    s.wall_history.assign(s.walls.size(), std::vector<Vec3>(p.size(), Vec3::Zero()));
  apply_shear_drive(s);
  sync_glued_velocities(s);
  refresh_neighbors(true);
  s.v_force = p.v;  // after the wrap, which may shift v_x under Lees-Edwards
  s.omega_force = p.omega;
  const double dt = s.dt;
  s.dt = 0;  // no history increment in the set-up force call
  compute_forces(collect);
  s.dt = dt;
  if (s.overdamped_viscosity > 0) overdamped_velocities(s);
  s.f_prev = p.f;  // no earlier force: the extrapolation starts from a constant force
  s.t_prev = p.torque;
}

void VelocityVerlet::complete_kick() {
  if (!kick_pending_) return;
  kick_pending_ = false;
  Particles& p = sys_.particles;
  const double h = 0.5 * sys_.dt;
  Vec3 *v = p.v.data(), *w = p.omega.data();
  const Vec3 *f = p.f.data(), *tq = p.torque.data();
  const double *im = p.inv_mass.data(), *ii = p.inv_inertia.data();
  const std::int32_t* group = p.group.data();
  parallel_for(p.size(), [=](std::size_t i) {
    if (group[i] >= 0) return;
    v[i] += h * im[i] * f[i];
    w[i] += h * ii[i] * tq[i];
  });
}

// The step's first pass over the particles: the half kick (with Fused, first the last step's
// second one: the same two additions of the same increment, so the same bits as two passes), the
// glued grains' velocities, the drift, and (Consistent) the dashpots' velocity estimate
//   v(n+1) ~ v(n+1/2) + dt/2 (2 F(n) - F(n-1)) / m,
// F(n) still in f. The arithmetic of separate passes, element by element, in one.
template <bool Fused, bool Consistent>
void VelocityVerlet::first_pass() {
  System& s = sys_;
  Particles& p = s.particles;
  const double dt = s.dt, h = 0.5 * dt;
  // Raw pointers: the loops are short, and the vectors' fields otherwise stay in memory.
  Vec3 *x = p.x.data(), *v = p.v.data(), *w = p.omega.data();
  Vec3 *f = p.f.data(), *tq = p.torque.data();
  const double *im = p.inv_mass.data(), *ii = p.inv_inertia.data();
  const std::int32_t* group = p.group.data();
  Vec3 *vf = s.v_force.data(), *wf = s.omega_force.data();
  const Vec3 *fp = s.f_prev.data(), *tp = s.t_prev.data();
  // By value: Eigen's packet stores may alias anything, so captured references would be
  // reloaded from the closure after every store. always_inline: GCC otherwise calls this body
  // once a particle (0.82x on shear3d_le). The new v and omega are formed in registers and stored
  // once: v += dv; v += dv through memory stored and reloaded each (the loop ran 1.38x longer in
  // isolation; docs/benchmarks.md). (v + dv) + dv is the same sum, so the same bits.
  parallel_for(p.size(), [=, &s](std::size_t i) __attribute__((always_inline)) {
    Vec3 vn, wn;
    if (group[i] < 0) {
      vn = v[i];
      wn = w[i];
      if (Fused) {
        const Vec3 dv = h * im[i] * f[i], dw = h * ii[i] * tq[i];
        vn = (vn + dv) + dv;
        wn = (wn + dw) + dw;
      } else {
        vn = vn + h * im[i] * f[i];
        wn = wn + h * ii[i] * tq[i];
      }
    } else {
      vn = s.groups[group[i]].velocity;
      wn.setZero();
    }
    v[i] = vn;
    w[i] = wn;
    if (Consistent) {
      vf[i] = vn + h * im[i] * (2.0 * f[i] - fp[i]);
      wf[i] = wn + h * ii[i] * (2.0 * tq[i] - tp[i]);
    }
    x[i] += dt * vn;
    if (!Consistent) {
      f[i].setZero();
      tq[i].setZero();
    }
  });
}

void VelocityVerlet::step(std::vector<SnapshotContact>* collect, bool defer_kick) {
  if (sys_.overdamped_viscosity > 0) {
    complete_kick();
    return step_overdamped(collect);
  }
  System& s = sys_;
  Particles& p = s.particles;
  const double dt = s.dt, h = 0.5 * dt;
  kick_walls(s, h);
  apply_shear_drive(s);
  const bool consistent = s.scheme == ContactScheme::Consistent;
  if (kick_pending_) {
    if (consistent) first_pass<true, true>();
    else first_pass<true, false>();
  } else {
    if (consistent) first_pass<false, true>();
    else first_pass<false, false>();
  }
  kick_pending_ = false;
  advance_boundaries(dt);

  // Wrapping under Lees-Edwards shifts v_x of a particle that crosses z, and the dashpot
  // velocities must see the shifted value (the image index kz changes with it): the wrap redoes
  // those particles' estimates.
  refresh_neighbors(false, consistent);
  if (consistent) {
    // F(n) becomes F(n-1); compute_forces zeroes f and torque before filling them, so a swap
    // replaces two copies.
    s.f_prev.swap(p.f);
    s.t_prev.swap(p.torque);
  }
  compute_forces(collect, !consistent);  // the lammps scheme's first pass zeroed f and torque
  kick_pending_ = true;
  if (!defer_kick) complete_kick();
  finish_step(h);
}

// Overdamped: drift with the velocities the forces of x(n) gave (core/integrate/overdamped.hpp),
// forces at x(n+1), then the velocities they give. The pressure wall keeps its half kicks.
void VelocityVerlet::step_overdamped(std::vector<SnapshotContact>* collect) {
  System& s = sys_;
  Particles& p = s.particles;
  const double dt = s.dt, h = 0.5 * dt;
  const std::size_t n = p.size();
  kick_walls(s, h);
  apply_shear_drive(s);
  parallel_for(n, [&](std::size_t i) {
    if (!p.is_free(i)) {
      p.v[i] = s.groups[p.group[i]].velocity;
      p.omega[i].setZero();
    }
    p.x[i] += dt * p.v[i];
  });
  advance_boundaries(dt);
  refresh_neighbors(false);
  compute_forces(collect);
  overdamped_velocities(s);
  finish_step(h);
}

// The walls' translation and drive, the Lees-Edwards offset, and the list's record of it.
void VelocityVerlet::advance_boundaries(double dt) {
  System& s = sys_;
  if (s.compress.active() && s.time < s.compress.duration) {
    // Affine remap about the box's lower corner to the edges of the step's end.
    const Vec3 l1 = s.compress.length_at(s.time + dt);
    const Vec3 f = l1.cwiseQuotient(s.box.length);
    Particles& p = s.particles;
    parallel_for(p.size(), [&](std::size_t i) { p.x[i] = s.box.lo + (p.x[i] - s.box.lo).cwiseProduct(f); });
    s.box.le_offset *= f.x();
    s.box.length = l1;
  }
  for (Wall& w : s.walls) w.point += dt * w.velocity;
  advance_walls(s, dt);
  s.box.advance(dt);
  s.list.advance_offset(s.box.le_velocity() * dt);
}

// The pressure walls' second half kick, the glued grains' velocities, the clock.
void VelocityVerlet::finish_step(double h) {
  System& s = sys_;
  kick_walls(s, h);
  sync_glued_velocities(s);
  ++s.step;
  s.time = s.time0 + static_cast<double>(s.step - s.step0) * s.dt;
}

void VelocityVerlet::reference_forces() {
  Particles& p = sys_.particles;
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.f[i].setZero();
    p.torque[i].setZero();
  }
  contacts_->compute_reference(sys_);
  for (auto& term : sys_.terms) term->apply(sys_);
}

}  // namespace demcheck
