// SPDX-License-Identifier: MIT
#include "core/verify/impact.hpp"

#include <chrono>
#include <cmath>

#include "core/forces/gravity.hpp"
#include "core/integrate/verlet.hpp"

namespace demcheck {

namespace {
double overlap(const System& s, const ImpactSetup& u) {
  const Particles& p = s.particles;
  if (u.wall) return p.radius[0] - p.x[0].z();
  return p.radius[0] + p.radius[1] - (p.x[0] - p.x[1]).norm();
}
double normal_force(const System& s, const ImpactSetup& u) {
  const Particles& p = s.particles;
  if (u.wall) return p.f[0].z() - p.mass[0] * u.gravity.z();
  const Vec3 n = (p.x[0] - p.x[1]).normalized();
  return (p.f[0] - p.mass[0] * u.gravity).dot(n);
}
}  // namespace

ImpactResult run_impact(const ImpactSetup& u) {
  System s;
  s.dimension = 3;
  s.box.lo = Vec3(-1e3, -1e3, -1e3) * (u.r1 + u.r2);
  s.box.length = Vec3::Constant(2e3 * (u.r1 + u.r2));
  s.model = u.model;
  s.scheme = u.scheme;
  s.dt = u.dt;
  s.list = VerletList(0.5 * u.r1);
  // Start the gap so that contact begins `phase` of a step after a step boundary, 4 steps in.
  const double gap = u.normal_speed * u.dt * (4.0 + u.phase);
  if (u.wall) {
    add_particle(s.particles, Vec3(0, 0, u.r1 + gap), u.r1, u.rho1, u.shape, -1,
                 Vec3(u.tangential_speed, 0, -u.normal_speed), u.omega1);
    Wall w;
    w.name = "floor";
    s.walls.push_back(w);
  } else {
    const double half = 0.5 * (u.r1 + u.r2 + gap);
    // Momentum zero along x: v1 = V m2/(m1+m2), v2 = -V m1/(m1+m2).
    const double m1 = u.rho1 * u.r1 * u.r1 * u.r1, m2 = u.rho2 * u.r2 * u.r2 * u.r2;
    add_particle(s.particles, Vec3(-half, 0, 0), u.r1, u.rho1, u.shape, -1,
                 Vec3(u.normal_speed * m2 / (m1 + m2), u.tangential_speed, 0), u.omega1);
    add_particle(s.particles, Vec3(half, 0, 0), u.r2, u.rho2, u.shape, -1,
                 Vec3(-u.normal_speed * m1 / (m1 + m2), 0, 0), u.omega2);
  }
  if (u.gravity.squaredNorm() > 0) s.terms.push_back(std::make_unique<Gravity>(u.gravity));

  ImpactResult r;
  r.n = u.wall ? Vec3::UnitZ() : Vec3(-1, 0, 0);
  VelocityVerlet vv(s);
  const auto t0 = std::chrono::steady_clock::now();
  vv.setup();
  double prev = overlap(s, u);
  bool started = false;
  double t_start = 0;
  // Long enough for any contact the suite uses: 200 contact-free steps plus 1e5 in contact.
  for (long k = 0; k < 100000; ++k) {
    vv.step();
    const double d = overlap(s, u);
    if (!started && d > 0) {
      started = true;
      t_start = s.time - s.dt * d / (d - prev);  // linear interpolation of the crossing
    }
    if (started) {
      r.max_overlap = std::max(r.max_overlap, d);
      r.max_force = std::max(r.max_force, normal_force(s, u));
      if (u.keep_curve) r.curve.push_back({s.time - t_start, d, normal_force(s, u)});
      if (d <= 0) {
        r.t_contact = (s.time - s.dt * d / (d - prev)) - t_start;
        r.separated = true;
        r.steps = k + 1;
        break;
      }
    }
    prev = d;
  }
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.v1 = s.particles.v[0];
  r.omega1 = s.particles.omega[0];
  if (!u.wall) {
    r.v2 = s.particles.v[1];
    r.omega2 = s.particles.omega[1];
  }
  return r;
}

double normal_restitution(const ImpactSetup& u, const ImpactResult& r) {
  const Vec3 rel = u.wall ? r.v1 : Vec3(r.v1 - r.v2);
  return rel.dot(r.n) / u.normal_speed;
}

}  // namespace demcheck
