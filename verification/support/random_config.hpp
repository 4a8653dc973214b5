// SPDX-License-Identifier: MIT
// Random polydisperse test configurations (overlaps allowed: the tests want many contacts).
#pragma once
#include <random>

#include "core/system/system.hpp"

namespace demcheck::test {

struct ConfigOptions {
  int dimension = 3;
  std::size_t n = 400;
  double phi = 0.5;           // nominal solid fraction (overlaps make the real one smaller)
  bool periodic_z = true;     // else two plane walls bound z
  bool lees_edwards = false;
  double le_offset = 0.0;
  bool friction = true;
  bool hertz = false;
  unsigned seed = 1;
};

inline System random_system(const ConfigOptions& o) {
  System s;
  s.dimension = o.dimension;
  std::mt19937_64 rng(o.seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double vol_each = 4.0 / 3.0 * 3.14159265358979 * 0.125;  // d = 1 mean
  const double slab = o.dimension == 2 ? 1.0 : 0.0;
  double L = o.dimension == 3 ? std::cbrt(o.n * vol_each / o.phi) : std::sqrt(o.n * vol_each / (o.phi * 1.0));
  s.box.length = Vec3(L, o.dimension == 3 ? L * 0.9 : slab, L * 1.1);
  s.box.periodic[0] = true;
  s.box.periodic[1] = o.dimension == 3;
  s.box.periodic[2] = o.periodic_z;
  s.box.lees_edwards = o.lees_edwards;
  s.box.le_rate = o.lees_edwards ? 0.1 : 0.0;
  s.box.le_offset = o.le_offset;
  for (std::size_t i = 0; i < o.n; ++i) {
    Vec3 x(u(rng) * s.box.length.x(), o.dimension == 3 ? u(rng) * s.box.length.y() : 0.0,
           u(rng) * s.box.length.z());
    Vec3 v(u(rng) - 0.5, o.dimension == 3 ? u(rng) - 0.5 : 0.0, u(rng) - 0.5);
    Vec3 w = o.dimension == 3 ? Vec3(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5) : Vec3(0, u(rng) - 0.5, 0);
    add_particle(s.particles, x, 0.5 * (0.8 + 0.4 * u(rng)), 1.0, o.dimension == 3 ? Shape::Sphere : Shape::Disk,
                 -1, v, w);
  }
  if (!o.periodic_z) {
    Wall lo, hi;
    lo.normal = Vec3::UnitZ();
    lo.point = Vec3(0, 0, 0.2);
    hi.normal = -Vec3::UnitZ();
    hi.point = Vec3(0, 0, s.box.length.z() - 0.2);
    hi.velocity = Vec3(0.3, 0, 0);
    s.walls = {lo, hi};
  }
  if (o.hertz) {
    s.model.normal = ContactModel::Normal::Hertz;
    s.model.hertz.y_eff = 5e4;
    s.model.hertz.c_sqrt = 0.3;
    s.model.wall_y_eff = 5e4;
  } else {
    s.model.linear.kn = 2000;
    s.model.linear.c_sqrt = 0.2;
  }
  if (o.friction) {
    s.model.tangential = ContactModel::Tangential::History;
    s.model.history.mu = 0.4;
    s.model.history.kt0 = o.hertz ? 4e4 : 1000;
    s.model.history.c_sqrt = 0.2;
  }
  s.dt = 1e-3;
  return s;
}

}  // namespace demcheck::test
