// SPDX-License-Identifier: MIT
// Measurements of the cross-check: binary impacts and state differences (see compare.hpp).
#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "core/lammps/compare.hpp"

namespace demcheck {

namespace {

// Minimum-image a - b along the snapshot's periodic axes (Lees-Edwards shift for z crossings).
Vec3 min_image(const SnapshotBox& box, Vec3 d, int* kz_out = nullptr) {
  int kz = 0;
  if (box.periodic[2]) {
    const double k = std::nearbyint(d.z() / box.length.z());
    if (k != 0.0) {
      d.z() -= k * box.length.z();
      d.x() -= k * box.le_offset;
      kz = static_cast<int>(k);
    }
  }
  for (int a = 0; a < 2; ++a)
    if (box.periodic[a]) d[a] -= std::nearbyint(d[a] / box.length[a]) * box.length[a];
  if (kz_out) *kz_out = kz;
  return d;
}

struct Probe {
  double delta;   // overlap (> 0 in contact)
  Vec3 n;         // contact normal (from 2 to 1, or the wall's)
  Vec3 vrel;      // relative velocity of the centres
  Vec3 vt;        // contact-point tangential velocity
};

Probe probe(const Snapshot& s, const Vec3& wn, const Vec3& wp, const Vec3& wv) {
  Probe p;
  if (s.size() >= 2) {
    int kz = 0;
    const Vec3 d = min_image(s.box, s.position[0] - s.position[1], &kz);
    const double r = d.norm();
    p.n = d / r;
    p.delta = s.radius[0] + s.radius[1] - r;
    p.vrel = s.velocity[0] - s.velocity[1] - Vec3(kz * s.box.le_velocity, 0, 0);
    const Vec3 spin = s.radius[0] * s.omega[0] + s.radius[1] * s.omega[1];
    p.vt = p.vrel - p.vrel.dot(p.n) * p.n - spin.cross(p.n);
  } else {
    p.n = wn;
    p.delta = s.radius[0] - (s.position[0] - wp).dot(wn);
    p.vrel = s.velocity[0] - wv;
    p.vt = p.vrel - p.vrel.dot(p.n) * p.n - (s.radius[0] * s.omega[0]).cross(p.n);
  }
  return p;
}

// Time where the overlap crosses zero between frames a and b (linear interpolation).
double crossing(const Snapshot& a, const Snapshot& b, double da, double db) {
  return a.time + (b.time - a.time) * (0.0 - da) / (db - da);
}

}  // namespace

ImpactMeasure measure_impact(const std::vector<Snapshot>& frames, const Vec3& wn, const Vec3& wp, const Vec3& wv) {
  ImpactMeasure m;
  std::vector<Probe> pr;
  pr.reserve(frames.size());
  for (const Snapshot& s : frames) pr.push_back(probe(s, wn, wp, wv));
  std::size_t k1 = 0;
  while (k1 < pr.size() && !(pr[k1].delta > 0)) ++k1;
  if (k1 == pr.size() || k1 == 0) return m;  // no contact (or already in contact at the start)
  m.contact = true;
  std::size_t k2 = k1;
  while (k2 < pr.size() && pr[k2].delta > 0) ++k2;
  m.t_start = crossing(frames[k1 - 1], frames[k1], pr[k1 - 1].delta, pr[k1].delta);
  if (k2 == pr.size()) return m;
  m.separated = true;
  m.t_contact = crossing(frames[k2 - 1], frames[k2], pr[k2 - 1].delta, pr[k2].delta) - m.t_start;
  const Probe &before = pr[k1 - 1], &after = pr[k2];
  m.n = pr[k1].n;
  m.e = -after.vrel.dot(m.n) / before.vrel.dot(m.n);
  m.vt_before = before.vt.norm();
  m.vt_after = after.vt.norm();
  m.v_after = frames[k2].velocity;
  m.w_after = frames[k2].omega;
  m.w_before = frames[k1 - 1].omega;
  for (std::size_t k = 0; k + 1 < frames.size(); ++k) {
    const Snapshot &a = frames[k], &b = frames[k + 1];
    if (a.mass.empty() || b.velocity.empty() || !(b.time > a.time)) continue;
    m.force_n[a.step] = a.mass[0] * (b.velocity[0] - a.velocity[0]).dot(m.n) / (b.time - a.time);
  }
  return m;
}

StateDifference compare_states(const Snapshot& a, const Snapshot& b) {
  StateDifference d;
  std::unordered_map<std::int64_t, std::size_t> at;
  for (std::size_t k = 0; k < b.size(); ++k) at[b.id[k]] = k;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const auto it = at.find(a.id[i]);
    if (it == at.end()) {
      ++d.missing;
      continue;
    }
    const std::size_t j = it->second;
    int kz = 0;
    const Vec3 dx = min_image(a.box, b.position[j] - a.position[i], &kz);
    const Vec3 dv = b.velocity[j] - a.velocity[i] - Vec3(kz * a.box.le_velocity, 0, 0);
    const double dw = a.radius[i] * (b.omega[j] - a.omega[i]).norm();
    if (dx.norm() > d.dx || d.worst_x < 0) d.dx = std::max(d.dx, dx.norm()), d.worst_x = a.id[i];
    if (dv.norm() > d.dv || d.worst_v < 0) d.dv = std::max(d.dv, dv.norm()), d.worst_v = a.id[i];
    if (dw > d.dw || d.worst_w < 0) d.dw = std::max(d.dw, dw), d.worst_w = a.id[i];
  }
  return d;
}

}  // namespace demcheck
