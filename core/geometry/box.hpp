// SPDX-License-Identifier: MIT
// The simulation box: an axis-aligned cuboid, periodic or not per axis, with optional Lees-Edwards
// images (flow along x, gradient along z: the image above z = hi is shifted by +offset in x and moves
// with +le_velocity in x). Minimum image for pairs, wrapping of particles back into the box.
#pragma once
#include <cmath>

#include "core/geometry/vec.hpp"

namespace demcheck {

struct Box {
  Vec3 lo = Vec3::Zero();
  Vec3 length = Vec3::Ones();
  bool periodic[3] = {false, false, false};
  bool lees_edwards = false;   // needs periodic x and z
  double le_rate = 0.0;        // imposed shear rate gdot: le_velocity = gdot * Lz
  double le_offset = 0.0;      // current x shift of the upper image, kept in [0, Lx)

  double le_velocity() const { return lees_edwards ? le_rate * length.z() : 0.0; }

  // Advance the Lees-Edwards offset by one step.
  void advance(double dt) {
    if (!lees_edwards) return;
    le_offset = std::fmod(le_offset + le_velocity() * dt, length.x());
    if (le_offset < 0) le_offset += length.x();
  }

  // Minimum-image separation a - b. `kz` receives the z image index crossed (b seen through image
  // kz: a - (b + kz*Lz e_z + kz*offset e_x)); the relative velocity of that image is
  // v_a - v_b - kz * le_velocity() e_x.
  //
  // Most pairs of a neighbour list are near in every axis: |d_a| <= L_a / 2 implies
  // fl(d_a / L_a) <= 1/2 (rounding is monotonic and 1/2 is exact), so nearbyint gives +-0 and the
  // correction changes nothing. The tests skip the division and libm's nearbyint (an out-of-line
  // call on baseline x86-64) for those pairs; the result is the same bits (but for the sign of a
  // zero component that only -0 - -0 would have flipped).
  Vec3 separation(const Vec3& a, const Vec3& b, int& kz) const {
    Vec3 d = a - b;
    kz = 0;
    if (periodic[2] && std::fabs(d.z()) > 0.5 * length.z()) {
      const double k = std::nearbyint(d.z() / length.z());
      if (k != 0.0 && std::isfinite(k)) {
        d.z() -= k * length.z();
        if (lees_edwards) d.x() -= k * le_offset;
        kz = static_cast<int>(k);
      }
    }
    if (periodic[0] && std::fabs(d.x()) > 0.5 * length.x()) d.x() -= std::nearbyint(d.x() / length.x()) * length.x();
    if (periodic[1] && std::fabs(d.y()) > 0.5 * length.y()) d.y() -= std::nearbyint(d.y() / length.y()) * length.y();
    return d;
  }
  Vec3 separation(const Vec3& a, const Vec3& b) const {
    int kz;
    return separation(a, b, kz);
  }

  // Half the period along each periodic axis, infinity along the others: what squared_separation
  // takes, computed once per loop.
  Vec3 half_periods() const {
    return Vec3(periodic[0] ? 0.5 * length.x() : INFINITY, periodic[1] ? 0.5 * length.y() : INFINITY,
                periodic[2] ? 0.5 * length.z() : INFINITY);
  }
  // separation(a, b).squaredNorm() for the pair loops, the same bits: the plain difference unless
  // an axis exceeds its half period, and only then the image correction (most listed pairs are
  // near, and the branch is then predictable).
  double squared_separation(const Vec3& a, const Vec3& b, const Vec3& half) const {
    double dx = a.x() - b.x(), dy = a.y() - b.y(), dz = a.z() - b.z();
    if (std::fabs(dz) > half.z() || std::fabs(dx) > half.x() || std::fabs(dy) > half.y()) {
      const Vec3 d = separation(a, b);
      dx = d.x();
      dy = d.y();
      dz = d.z();
    }
    return (dx * dx + dy * dy) + dz * dz;
  }

  // Wrap a particle into the box along periodic axes; crossing z under Lees-Edwards also shifts x
  // and the x velocity (LAMMPS `remap v`).
  void wrap(Vec3& x, Vec3& v) const {
    if (periodic[2]) {
      const double k = std::floor((x.z() - lo.z()) / length.z());
      if (k != 0.0 && std::isfinite(k)) {
        x.z() -= k * length.z();
        if (lees_edwards) {
          x.x() -= k * le_offset;
          v.x() -= k * le_velocity();
        }
      }
    }
    for (int a = 0; a < 2; ++a) {
      if (!periodic[a]) continue;
      const double k = std::floor((x[a] - lo[a]) / length[a]);
      if (k != 0.0) x[a] -= k * length[a];
    }
    // Rounding can leave x == hi (e.g. z = lo - tiny wrapped up by Lz): keep it strictly inside
    // [lo, hi) without moving it to the other side, which under Lees-Edwards would need the
    // shift undone.
    for (int a = 0; a < 3; ++a)
      if (periodic[a] && x[a] >= lo[a] + length[a]) x[a] = std::nextafter(lo[a] + length[a], lo[a]);
  }

  double volume() const { return length.x() * length.y() * length.z(); }
};

}  // namespace demcheck
