// SPDX-License-Identifier: MIT
#pragma once
#include <cmath>

#include "core/model/contact_state.hpp"

namespace demcheck {

// Whether |v| > cap for |v|^2 = sq, with the verdict of sqrt(sq) > cap (what v.norm() > cap
// gives: Eigen's norm is the root of squaredNorm) but without the square root away from the
// boundary, where a margin of 1e-12 dwarfs the rounding of cap^2 (a sticking contact, the common
// case, then costs no root). Where cap^2 is not a normal number the root decides.
inline bool exceeds(double sq, double cap) {
  const double c2 = cap * cap;
  if (!(c2 >= 1e-290 && c2 <= 1e290)) return std::sqrt(sq) > cap;
  if (sq > c2 * (1.0 + 1e-12)) return true;
  if (sq < c2 * (1.0 - 1e-12)) return false;
  return std::sqrt(sq) > cap;
}

// Frictionless contacts: no tangential force and no history storage at all.
struct TangentialNone {
  static constexpr bool kHasHistory = false;
  Vec3 eval(const ContactState&, const NormalResult&, Vec3&) const { return Vec3::Zero(); }
};

// Cundall-Strack tangential spring with Coulomb cap and tangential dashpot (physics.md §1.3):
//   xi += v_t dt, then xi -= (xi . n) n   (projection onto the current tangent plane)
//   k_t = kt0 * scale,  gamma_t = c_sqrt sqrt(m_eff k_t) + c_mass m_eff scale
// LIGGGHTS (tangential_model_history.h): F_t = -k_t xi; if |F_t| > mu |F_n|: F_t scaled onto the
//   cone, xi = -F_t / k_t (no dashpot while sliding); else F_t -= gamma_t v_t. Only the spring is
//   capped, so spring + dashpot can exceed mu |F_n| for a step when a contact starts sliding.
// LAMMPS gran/*/history: F_t = -(k_t xi + gamma_t v_t); if |F_t| > mu |F_n|: F_t scaled onto the
//   cone and xi = ratio (xi + gamma_t v_t / k_t) - gamma_t v_t / k_t. Coulomb holds strictly, but
//   the dashpot is folded into xi: when k_t changes along the contact (Hertz, k_t ~ sqrt(delta)),
//   the stored xi then pushes the wrong way for a few steps after sliding starts.
// Coulomb (the core's default): trial F_t = -(k_t xi + gamma_t v_t); if |F_t| > mu |F_n|: F_t
//   scaled onto the cone and xi = -F_t / k_t (the spring alone carries the sliding force, the
//   dashpot is off while sliding). Coulomb holds strictly and xi stays a pure spring elongation.
// |F_n| includes the damping part. The history grows with v_incr (the half-step velocity, exact
// midpoint increment); the dashpot uses v_force.
struct TangentialHistory {
  static constexpr bool kHasHistory = true;
  enum class Convention { Coulomb, Liggghts, Lammps };
  double mu = 0;
  double kt0 = 0;
  double c_sqrt = 0;
  double c_mass = 0;
  Convention convention = Convention::Coulomb;

  // Inlined into the contact loops whatever GCC's budgets say: out of line, its ContactState and
  // history go through memory (the drum ran 0.89x as fast; docs/benchmarks.md).
  [[gnu::always_inline]] Vec3 eval(const ContactState& s, const NormalResult& nr, Vec3& xi) const {
    const Vec3 vti = s.v_incr - s.v_incr.dot(s.n) * s.n;
    const Vec3 vtf = s.same_velocity ? vti : Vec3(s.v_force - s.v_force.dot(s.n) * s.n);
    xi += vti * s.dt;
    xi -= xi.dot(s.n) * s.n;
    const double kt = kt0 * nr.scale;
    // (c_sqrt = 0, LAMMPS's gammat: 0 sqrt(x) is the +0 that skipping the root gives)
    const double gt = (c_sqrt != 0.0 ? c_sqrt * std::sqrt(s.m_eff * kt) : 0.0) + c_mass * s.m_eff * nr.scale;
    const double cap = mu * std::fabs(nr.fn);
    if (convention == Convention::Liggghts) {
      Vec3 ft = -kt * xi;
      const double sq = ft.squaredNorm();
      if (exceeds(sq, cap)) {
        ft *= cap / std::sqrt(sq);
        xi = -ft / kt;
        return ft;
      }
      return ft - gt * vtf;
    }
    Vec3 ft = -(kt * xi + gt * vtf);
    const double sq = ft.squaredNorm();
    if (convention == Convention::Coulomb) {
      if (exceeds(sq, cap)) {
        ft *= cap / std::sqrt(sq);
        xi = (kt > 0) ? Vec3(-ft / kt) : Vec3(Vec3::Zero());
      }
      return ft;
    }
    if (exceeds(sq, cap)) {
      const double ratio = cap / std::sqrt(sq);
      const Vec3 damp = (kt > 0) ? Vec3(gt * vtf / kt) : Vec3(Vec3::Zero());
      xi = ratio * (xi + damp) - damp;
      ft *= ratio;
    }
    return ft;
  }
};

}  // namespace demcheck
