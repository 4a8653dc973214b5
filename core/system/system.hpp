// SPDX-License-Identifier: MIT
// Everything that evolves in a run: box, particles, rigid groups, walls, the contact model and the
// neighbour list with its tangential histories, plus the list of non-contact force terms.
#pragma once
#include <memory>
#include <vector>

#include "core/forces/force_term.hpp"
#include "core/geometry/box.hpp"
#include "core/model/normal_hertz.hpp"
#include "core/model/normal_linear.hpp"
#include "core/model/tangential.hpp"
#include "core/neighbor/verlet_list.hpp"
#include "core/system/particles.hpp"
#include "core/system/walls.hpp"

namespace demcheck {

// The contact model a scene picks once at start; the force loop is instantiated for the pair
// (normal law, tangential law) so the inner loop has no per-contact branching on the law.
struct ContactModel {
  enum class Normal { Linear, Hertz };
  enum class Tangential { None, History };
  Normal normal = Normal::Linear;
  Tangential tangential = Tangential::None;
  NormalLinear linear;
  NormalHertz hertz;
  TangentialHistory history;
  double wall_y_eff = 0;  // Hertz: Y* of a particle-wall contact
};

// How contact forces are timed within the velocity Verlet step.
//  Lammps: the dashpots see the half-step velocity v(n+1/2), exactly as LAMMPS fix nve/sphere;
//    first order in dt for damped contacts (lammps.md, accuracy table).
//  Consistent: the dashpots see v(n+1/2) + dt/2 (2 a(n) - a(n-1)), an O(dt^3) estimate of
//    v(n+1) consistent with the final half kick, and a contact that opens or closes inside a step has its force
//    weighted by the part of the step it acts (sub-step event correction, see contacts.cpp).
//  In both, the tangential history grows with v(n+1/2) (midpoint rule).
enum class ContactScheme { Consistent, Lammps };

enum class NeighborMode { Verlet, BruteForce };

struct System {
  int dimension = 3;
  Box box;
  Particles particles;
  std::vector<RigidGroup> groups;
  // Constant mean shear rate between two glued walls (groups `bottom` and `top`): their x
  // velocities are -/+ rate * H / 2 with H = z_top - z_bottom, re-set every step as H changes.
  struct ShearDrive {
    double rate = 0.0;
    int bottom = -1, top = -1;
    bool active() const { return bottom >= 0 && top >= 0; }
  } drive;
  std::vector<Wall> walls;
  // Affine compression of a periodic box (domain.compress): the edges go linearly from `from` to
  // `to` over [0, duration], positions and the Lees-Edwards offset remapped with them; the edges
  // are a function of time alone, so a restart recomputes them.
  struct Compression {
    Vec3 from = Vec3::Zero(), to = Vec3::Zero();
    double duration = 0.0;
    bool active() const { return duration > 0; }
    Vec3 length_at(double t) const {
      const double u = t >= duration ? 1.0 : (t <= 0 ? 0.0 : t / duration);
      return from + u * (to - from);
    }
  } compress;
  ContactModel model;
  ContactScheme scheme = ContactScheme::Consistent;
  // > 0: overdamped dynamics of the eta_f -> infinity suspension (time.scheme: overdamped; see
  // core/integrate/overdamped.hpp): no particle inertia, the Stokes drag balances the forces.
  double overdamped_viscosity = 0.0;
  NeighborMode neighbor_mode = NeighborMode::Verlet;
  std::vector<std::unique_ptr<ForceTerm>> terms;

  double dt = 0;
  double time = 0;
  long step = 0;
  double time0 = 0;  // time and step at which the current dt took effect (time = time0 + (step - step0) dt)
  long step0 = 0;

  VerletList list{0.1};
  std::vector<Vec3> pair_history;               // aligned with list.pairs()
  std::vector<std::vector<Vec3>> wall_history;  // [wall][particle]

  // The deepest contact of the last force pass (delta / smaller radius), watched every step.
  struct Deepest {
    double ratio = 0;
    std::int64_t i = -1, j = -1;  // particle ids; j < 0: wall -1 - j
  } deepest;

  // Consistent scheme: the velocities the dashpots see this step, and the previous step's forces
  // and torques for the extrapolation (part of the state: a restart must restore them).
  std::vector<Vec3> v_force, omega_force;
  std::vector<Vec3> f_prev, t_prev;
};

}  // namespace demcheck
