// SPDX-License-Identifier: MIT
// Hand-made Snapshots for the coarse-graining tests: random polydisperse grains (unit material
// density, sphere-equivalent masses) in a box that may be periodic or Lees-Edwards, and random
// contacts between grains closer than a cut, with minimum-image branches computed here, not by
// the code under test.
#pragma once
#include <cmath>
#include <random>

#include "core/analysis/fields.hpp"
#include "core/io/snapshot.hpp"

namespace demcheck::test {

struct SnapOptions {
  int dimension = 3;
  std::size_t n = 300;
  Vec3 length = Vec3(8, 7, 9);   // in 2D the y edge is the slab thickness
  bool periodic[3] = {true, true, true};
  double le_offset = 0.0, le_velocity = 0.0;
  double contact_cut = 1.2;      // grains closer than this get a random contact force
  unsigned seed = 1;
};

inline Vec3 min_image(const Vec3& a, const Vec3& b, const SnapOptions& o) {
  Vec3 d = a - b;
  if (o.periodic[2]) {
    const double k = std::round(d.z() / o.length.z());
    d.z() -= k * o.length.z();
    d.x() -= k * o.le_offset;
  }
  for (int ax = 0; ax < 2; ++ax)
    if (o.periodic[ax]) d[ax] -= std::round(d[ax] / o.length[ax]) * o.length[ax];
  return d;
}

inline Snapshot random_snapshot(const SnapOptions& o) {
  std::mt19937_64 rng(o.seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Snapshot s;
  s.dimension = o.dimension;
  s.box.length = o.length;
  for (int a = 0; a < 3; ++a) s.box.periodic[a] = o.periodic[a];
  s.box.le_offset = o.le_offset;
  s.box.le_velocity = o.le_velocity;
  for (std::size_t i = 0; i < o.n; ++i) {
    const double r = 0.5 * (0.8 + 0.4 * u(rng));
    Vec3 x(u(rng) * o.length.x(), o.dimension == 3 ? u(rng) * o.length.y() : 0.0, u(rng) * o.length.z());
    s.id.push_back(std::int64_t(i));
    s.position.push_back(x);
    s.velocity.push_back(Vec3(u(rng) - 0.5, o.dimension == 3 ? u(rng) - 0.5 : 0.0, u(rng) - 0.5));
    s.omega.push_back(Vec3::Zero());
    s.radius.push_back(r);
    s.mass.push_back(4.0 / 3.0 * M_PI * r * r * r);
    s.fixed.push_back(0);
  }
  for (std::size_t i = 0; i < o.n; ++i)
    for (std::size_t j = i + 1; j < o.n; ++j) {
      const Vec3 b = min_image(s.position[i], s.position[j], o);
      if (b.norm() > o.contact_cut) continue;
      SnapshotContact c;
      c.i = std::int64_t(i);
      c.j = std::int64_t(j);
      c.branch = b;
      c.force = Vec3(u(rng) - 0.5, o.dimension == 3 ? u(rng) - 0.5 : 0.0, u(rng) - 0.5) + 2.0 * b.normalized();
      c.overlap = 0.01;
      s.contacts.push_back(c);
    }
  return s;
}

// Grid over the whole box along the chosen axes, with about `spacing` per cell.
inline GridSpec full_grid(const Snapshot& s, std::array<bool, 3> axes, double width, double spacing) {
  GridSpec g;
  g.gridded = axes;
  g.lo = s.box.lo;
  g.hi = s.box.lo + s.box.length;
  for (int a = 0; a < 3; ++a) {
    g.cells[a] = axes[a] ? std::max(1, int(std::round(s.box.length[a] / spacing))) : 1;
    g.width[a] = width;
  }
  return g;
}

inline double cell_volume(const GridSpec& g, const SnapshotBox& b) {
  double v = 1.0;
  for (int a = 0; a < 3; ++a) v *= g.gridded[a] ? g.spacing(a) : b.length[a];
  return v;
}

}  // namespace demcheck::test
