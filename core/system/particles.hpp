// SPDX-License-Identifier: MIT
// Particles as a structure of arrays: one contiguous array per field. Fixed ("glued") particles
// belong to a rigid group whose motion is prescribed; they take part in contacts but are not
// integrated by Newton's law.
#pragma once
#include <cstdint>
#include <vector>

#include "core/geometry/vec.hpp"

namespace demcheck {

struct Particles {
  std::vector<std::int64_t> id;
  std::vector<Vec3> x, v, omega;   // position, velocity, angular velocity
  std::vector<Vec3> f, torque;     // force and torque of the current step
  std::vector<double> radius, mass, inv_mass, inv_inertia;
  std::vector<std::int32_t> group; // -1: free; >= 0: index of the rigid group that moves it

  std::size_t size() const { return x.size(); }

  void resize(std::size_t n) {
    id.resize(n);
    x.resize(n, Vec3::Zero());
    v.resize(n, Vec3::Zero());
    omega.resize(n, Vec3::Zero());
    f.resize(n, Vec3::Zero());
    torque.resize(n, Vec3::Zero());
    radius.resize(n, 0.0);
    mass.resize(n, 0.0);
    inv_mass.resize(n, 0.0);
    inv_inertia.resize(n, 0.0);
    group.resize(n, -1);
  }

  // Capacity down to the size: a system grown one particle at a time holds up to twice its arrays.
  void shrink_to_fit() {
    id.shrink_to_fit();
    x.shrink_to_fit();
    v.shrink_to_fit();
    omega.shrink_to_fit();
    f.shrink_to_fit();
    torque.shrink_to_fit();
    radius.shrink_to_fit();
    mass.shrink_to_fit();
    inv_mass.shrink_to_fit();
    inv_inertia.shrink_to_fit();
    group.shrink_to_fit();
  }

  bool is_free(std::size_t i) const { return group[i] < 0; }
  double max_radius() const {
    double r = 0;
    for (double ri : radius) r = ri > r ? ri : r;
    return r;
  }
  double min_radius() const {
    double r = radius.empty() ? 0 : radius[0];
    for (double ri : radius) r = ri < r ? ri : r;
    return r;
  }
};

// A rigid group of glued particles (a rough wall): moves with a prescribed velocity; the contact
// force on it is summed every step so a controller can use it (core/integrate/wall_drive.hpp):
// with a target `pressure` its z velocity follows
//   mass dv_z/dt = F_z - side * pressure * area - damping * v_z,
// the confining stress pushing it towards the grains (side +1: a top wall, -1: a bottom wall) and
// an optional viscous damping that caps the speed at which it can land: pressure * area / damping.
struct RigidGroup {
  Vec3 velocity = Vec3::Zero();
  Vec3 force = Vec3::Zero();       // sum of contact forces on its particles, this step
  double pressure = 0.0;           // > 0: z is pressure-controlled; 0: prescribed velocity
  double mass = 0.0;               // inertia of the controlled z motion
  double damping = 0.0;            // viscous damping of the controlled z motion [force / velocity]
  double area = 0.0;               // area the pressure acts on (Lx Ly; 2D: Lx times the slab)
  int side = 0;                    // +1 top, -1 bottom, 0 neither
  double z = 0.0;                  // reference height (centre of mass of its grains), advanced with v_z
};

}  // namespace demcheck

namespace demcheck {

// Shape fixes the moment of inertia: sphere I = 2/5 m R^2; disk I = 1/2 m R^2. The mass is always
// the sphere's, rho 4/3 pi R^3: the sphere-equivalent convention of the paper's 2D scenes
// (physics.md §3.5), under which phi = 2/3 of the disk area fraction.
enum class Shape { Sphere, Disk };

// Append one particle; a negative `group` glues it to that rigid group.
std::size_t add_particle(Particles& p, const Vec3& x, double radius, double density, Shape shape,
                         std::int32_t group = -1, const Vec3& v = Vec3::Zero(),
                         const Vec3& omega = Vec3::Zero());

}  // namespace demcheck
