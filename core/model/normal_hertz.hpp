// SPDX-License-Identifier: MIT
#pragma once
#include <cmath>

#include "core/model/contact_state.hpp"

namespace demcheck {

// Hertz with viscous damping (physics.md §1.4), force on i along n, a = sqrt(R_eff delta):
//   F_n = (4/3) Y* a delta - gamma_n v_n,  gamma_n = c_sqrt sqrt(m_eff Y* a) + c_mass m_eff a.
// LIGGGHTS constant-restitution form (Di Renzo & Di Maio 2004; LIGGGHTS normal_model_hertz.h):
//   gamma_n = -2 sqrt(5/6) beta sqrt(S_n m_eff), S_n = 2 Y* a, beta = ln e / sqrt(ln^2 e + pi^2)
//   => c_sqrt = 2 sqrt(5/3) zeta(e), c_mass = 0; e is then independent of impact speed.
// LAMMPS gran/hertz/history (lammps.md §4): kn = (4/3) Y*, c_sqrt = 0, c_mass = gamman.
// LAMMPS granular tsuji (lammps.md §5): c_sqrt = alpha(e) sqrt(4/3), c_mass = 0.
struct NormalHertz {
  double y_eff = 0;    // Y* of a particle pair; wall contacts use the wall's Y* (see Walls)
  double c_sqrt = 0;
  double c_mass = 0;
  bool clip = false;

  NormalResult eval(const ContactState& s, double y) const {
    const double a = std::sqrt(s.r_eff * s.delta);
    const double vn = s.v_force.dot(s.n);
    // (c_sqrt = 0, LAMMPS's gamman: 0 sqrt(x) is the +0 that skipping the root gives)
    const double gamma = (c_sqrt != 0.0 ? c_sqrt * std::sqrt(s.m_eff * y * a) : 0.0) + c_mass * s.m_eff * a;
    double fn = (4.0 / 3.0) * y * a * s.delta - gamma * vn;
    if (clip && fn < 0) fn = 0;
    return {fn, a, 0.0};  // both parts vanish with delta: no jump
  }
  NormalResult eval(const ContactState& s) const { return eval(s, y_eff); }
  double stiffness(double r_eff, double delta) const { return 2.0 * y_eff * std::sqrt(r_eff * delta); }
};

}  // namespace demcheck
