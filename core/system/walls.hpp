// SPDX-License-Identifier: MIT
// Rigid walls: infinite planes that push particles towards the side their normal points to, and
// cylinders that hold particles inside (a drum). A wall translates with a prescribed velocity, or
// turns rigidly about its axis at a prescribed angular velocity (a plane about an axis along its
// normal, a cylinder about its own): the surface then slides under the grains while its shape
// stays where it is. Contacts use R_eff = R_i and m_eff = m_i (LIGGGHTS and LAMMPS fix wall/gran
// conventions; the cylinder's curvature is not added to R_eff, as in LIGGGHTS mesh walls).
#pragma once
#include <cmath>
#include <string>

#include "core/geometry/vec.hpp"

namespace demcheck {

struct Wall {
  enum class Shape { Plane, Cylinder };
  std::string name;
  Shape shape = Shape::Plane;
  Vec3 normal = Vec3::UnitZ();  // plane: unit normal into the domain; cylinder: unit axis direction
  Vec3 point = Vec3::Zero();    // plane: a point on the plane; cylinder: a point on the axis
  double radius = 0.0;          // cylinder: the grains are inside, closer to the axis than this
  Vec3 velocity = Vec3::Zero(); // translation
  Vec3 omega = Vec3::Zero();    // rotation, parallel to `normal`, about the axis through `center`
  Vec3 center = Vec3::Zero();   // a point on the rotation axis (cylinder: `point`)
  Vec3 force = Vec3::Zero();    // force the particles exert on the wall, this step

  // Signed distance from x to the surface (positive on the grains' side) and the unit normal at
  // the point of the surface nearest x, pointing towards x's side.
  double distance(const Vec3& x, Vec3& n) const {
    if (shape == Shape::Plane) {
      n = normal;
      return (x - point).dot(normal);
    }
    const Vec3 r = x - point;
    const Vec3 perp = r - r.dot(normal) * normal;
    const double rho = perp.norm();
    n = rho > 0 ? Vec3(-perp / rho) : Vec3(normal.unitOrthogonal());
    return radius - rho;
  }
  double distance(const Vec3& x) const {
    Vec3 n;
    return distance(x, n);
  }
  // True only if a sphere of radius r at x cannot touch the wall, i.e. distance(x) >= r, decided
  // without distance()'s root and division where the answer is clear: a cylinder's grain that is
  // closer to the axis than radius - r by a relative margin of 1e-9, far beyond the rounding of
  // distance() (a few ulp of radius) wherever radius - r > 1e-3 radius. False means "evaluate".
  bool surely_apart(const Vec3& x, double r) const {
    if (shape == Shape::Plane) return false;  // distance() is one dot product: nothing to save
    const double c = radius - r;
    if (!(c > 1e-3 * radius)) return false;
    const Vec3 d = x - point;
    const Vec3 perp = d - d.dot(normal) * normal;
    return perp.squaredNorm() * (1.0 + 1e-9) < c * c;
  }
  // Velocity of the wall's material at a point on its surface.
  Vec3 surface_velocity(const Vec3& at) const { return velocity + omega.cross(at - center); }
  bool rotates() const { return omega.squaredNorm() > 0; }
};

}  // namespace demcheck
