// SPDX-License-Identifier: MIT
#include "core/system/snapshot.hpp"

namespace demcheck {

namespace {
// Everything but the per-particle arrays, and the fixed flags (one byte a particle).
Snapshot frame_header(const System& sys) {
  Snapshot s;
  s.step = sys.step;
  s.time = sys.time;
  s.dimension = sys.dimension;
  s.box.lo = sys.box.lo;
  s.box.length = sys.box.length;
  for (int a = 0; a < 3; ++a) s.box.periodic[a] = sys.box.periodic[a];
  s.box.le_offset = sys.box.lees_edwards ? sys.box.le_offset : 0.0;
  s.box.le_velocity = sys.box.le_velocity();
  const Particles& p = sys.particles;
  s.fixed.resize(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) s.fixed[i] = p.is_free(i) ? 0 : 1;
  return s;
}

// Swaps the arrays a frame shares with the particles: once to lend them, once more to take them back.
void exchange(Particles& p, Snapshot& s) {
  p.id.swap(s.id);
  p.x.swap(s.position);
  p.v.swap(s.velocity);
  p.omega.swap(s.omega);
  p.radius.swap(s.radius);
  p.mass.swap(s.mass);
}
}  // namespace

Snapshot take_snapshot(const System& sys) {
  Snapshot s = frame_header(sys);
  const Particles& p = sys.particles;
  s.id = p.id;
  s.position = p.x;
  s.velocity = p.v;
  s.omega = p.omega;
  s.radius = p.radius;
  s.mass = p.mass;
  for (const auto& t : sys.terms) t->describe(s);
  return s;
}

void with_snapshot(System& sys, std::vector<SnapshotContact> contacts, const std::function<void(const Snapshot&)>& use,
                   StressProfile contact_stress) {
  Snapshot s = frame_header(sys);
  s.contacts = std::move(contacts);
  s.contact_stress = std::move(contact_stress);
  struct Lent {
    Particles& p;
    Snapshot& s;
    ~Lent() { exchange(p, s); }
  } lent{sys.particles, s};
  exchange(sys.particles, s);
  for (const auto& t : sys.terms) t->describe(s);
  use(s);
}

}  // namespace demcheck
