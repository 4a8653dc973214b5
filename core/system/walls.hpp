// SPDX-License-Identifier: MIT
// Flat walls: infinite planes that push particles towards the side their normal points to. A wall
// may translate with a prescribed velocity. Contacts use R_eff = R_i and m_eff = m_i (LIGGGHTS and
// LAMMPS fix wall/gran conventions).
#pragma once
#include <string>

#include "core/geometry/vec.hpp"

namespace demcheck {

struct Wall {
  std::string name;
  Vec3 normal = Vec3::UnitZ();  // unit normal into the domain
  Vec3 point = Vec3::Zero();    // a point on the plane
  Vec3 velocity = Vec3::Zero();
  Vec3 force = Vec3::Zero();    // force the particles exert on the wall, this step

  double distance(const Vec3& x) const { return (x - point).dot(normal); }
};

}  // namespace demcheck
