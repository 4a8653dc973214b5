// SPDX-License-Identifier: MIT
#pragma once
#include <cmath>

#include "core/model/contact_state.hpp"

namespace demcheck {

// Linear spring-dashpot (Cundall & Strack 1979), force on i along n:
//   F_n = k_n delta - gamma_n v_n,  v_n = v_ij . n  (negative on approach),
//   gamma_n = c_sqrt sqrt(m_eff k_n) + c_mass m_eff.
// Restitution-mapped damping (physics.md §1.2): c_sqrt = 2 zeta(e), c_mass = 0.
// LAMMPS gran/hooke/history (lammps.md §3): c_sqrt = 0, c_mass = gamman [1/time].
// With `clip` the attractive end of the dashpot is cut (F_n >= 0, LIGGGHTS limitForce).
struct NormalLinear {
  double kn = 0;
  double c_sqrt = 0;
  double c_mass = 0;
  bool clip = false;

  NormalResult eval(const ContactState& s) const {
    const double vn = s.v_force.dot(s.n);
    // (c_sqrt = 0, LAMMPS's gamman: 0 sqrt(x) is the +0 that skipping the root gives)
    const double gamma = (c_sqrt != 0.0 ? c_sqrt * std::sqrt(s.m_eff * kn) : 0.0) + c_mass * s.m_eff;
    const double elastic = kn * s.delta;
    double fn = elastic - gamma * vn;
    if (clip && fn < 0) fn = 0;
    return {fn, 1.0, fn - elastic};
  }
  // Stiffness seen by a contact (for the time-step limit): dF/d delta.
  double stiffness(double /*r_eff*/, double /*delta*/) const { return kn; }
};

}  // namespace demcheck
