// SPDX-License-Identifier: MIT
// What a contact evaluator sees and returns. Evaluators are pure: no particle arrays, no lists.
#pragma once
#include "core/geometry/vec.hpp"

namespace demcheck {

struct ContactState {
  double delta = 0;         // overlap R_i + R_j - |x_i - x_j| > 0 (walls: R_i - distance)
  Vec3 n = Vec3::UnitZ();   // unit normal from j to i (walls: from the wall into the domain)
  Vec3 v_force = Vec3::Zero();  // relative contact velocity v_ij used by velocity-dependent forces
  Vec3 v_incr = Vec3::Zero();   // relative contact velocity that grows the tangential history
  bool same_velocity = false;   // v_force == v_incr by construction (an evaluator may reuse its work)
  double m_eff = 1;         // m_i m_j / (m_i + m_j) (walls: m_i)
  double r_eff = 1;         // R_i R_j / (R_i + R_j) (walls: R_i)
  double dt = 0;            // time step (the history increment is v_incr * dt)
};

// Normal part of the force on i: fn * n (fn > 0 repulsive). `scale` is the factor the law applies
// to tangential stiffness and damping (1 for linear, sqrt(R_eff delta) for Hertz).
// `jump` is the part of fn that does not vanish as delta -> 0 (the linear dashpot): the force
// switches on and off with it at the contact's start and end (see the Consistent scheme).
struct NormalResult {
  double fn = 0;
  double scale = 1;
  double jump = 0;
};

}  // namespace demcheck
