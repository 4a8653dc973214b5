// SPDX-License-Identifier: MIT
#include "core/integrate/wall_drive.hpp"

namespace demcheck {

void kick_walls(System& s, double half_dt) {
  for (RigidGroup& g : s.groups)
    if (g.pressure > 0)
      g.velocity.z() += half_dt * (g.force.z() - g.side * g.pressure * g.area - g.damping * g.velocity.z()) / g.mass;
}

void apply_shear_drive(System& s) {
  if (!s.drive.active()) return;
  const double v = 0.5 * s.drive.rate * drive_gap(s);
  s.groups[s.drive.bottom].velocity.x() = -v;
  s.groups[s.drive.top].velocity.x() = v;
}

void advance_walls(System& s, double dt) {
  for (RigidGroup& g : s.groups) g.z += dt * g.velocity.z();
}

void sync_glued_velocities(System& s) {
  bool moving = s.drive.active();
  for (const RigidGroup& g : s.groups) moving = moving || g.pressure > 0;
  if (!moving) return;
  Particles& p = s.particles;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!p.is_free(i)) p.v[i] = s.groups[p.group[i]].velocity;
}

double drive_gap(const System& s) {
  return s.drive.active() ? s.groups[s.drive.top].z - s.groups[s.drive.bottom].z : 0.0;
}

}  // namespace demcheck
