// SPDX-License-Identifier: MIT
// Near-field lubrication between pairs of spheres (Ness & Sun 2015; the Kim & Karrila / Jeffrey &
// Onishi resistance functions as LAMMPS pair lubricate/poly writes them; physics.md §4.3), for the
// lubricated drums. For a pair with radii a_i <= a_j (beta = a_j / a_i >= 1 [CHOICE: the smaller
// grain is the reference, which makes the pair symmetric]), surface gap h, h~ = h / a_i,
// xi = 2 h~ / (1 + beta), L = ln(1 / xi):
//   A_sq = 6 pi eta a_i [beta^2 / ((1+beta)^2 h~) + beta (1 + 7 beta + beta^2) / (5 (1+beta)^3) L
//                        + (1 + 18 beta - 29 beta^2 + 18 beta^3 + beta^4) / (21 (1+beta)^4) h~ L]
//   A_sh = 6 pi eta a_i [4 beta (2 + beta + 2 beta^2) / (15 (1+beta)^3) L
//                        + 4 (16 - 45 beta + 58 beta^2 - 45 beta^3 + 16 beta^4) / (375 (1+beta)^4) h~ L]
//   A_pu = 8 pi eta a_i^3 [2 beta / (5 (1+beta)) L + 2 (8 + 6 beta + 33 beta^2) / (125 (1+beta)^2) h~ L]
//   F_i = -A_sq (v_ij . n) n - A_sh (v_ij - (v_ij . n) n),  F_j = -F_i
//   T_i = -a_i n x F_i - A_pu (w_i - w_j)_perp,  T_j = -a_j n x F_i - A_pu (w_j - w_i)_perp
// with n = (x_i - x_j) / r and v_ij the relative velocity of the surfaces (rotation included, as
// for the contacts). Regularised [physics.md marks it UNVERIFIED against Ness & Sun]: the gap is
// h_eff = max(h, h_min a_i) (also for touching pairs, which carry their contact force on top), and
// the pair is left out for h > h_max a_i. Particle-wall lubrication is left out [CHOICE,
// physics.md §4.3 allows it]. The term is explicit (velocities as the dashpots see them), so the
// build refuses dt * max(A_sq(h_min) / m_eff, A_sh(h_min) / m_eff, A_pu(h_min) / I) > 0.5.
// It runs on one thread.
#pragma once
#include "core/forces/force_term.hpp"

namespace demcheck {

struct LubricationParams {
  double viscosity = 0;  // eta_f
  double h_min = 1e-3;   // inner cut-off, in units of the smaller radius
  double h_max = 5e-2;   // outer cut-off, in units of the smaller radius
};

// The resistance coefficients of one pair at surface gap h (already regularised by the caller).
struct LubricationCoefficients {
  double squeeze = 0, shear = 0, pump = 0;
};
LubricationCoefficients lubrication_coefficients(double eta, double a_small, double a_large, double h);

class Lubrication final : public ForceTerm {
 public:
  explicit Lubrication(const LubricationParams& p) : p_(p) {}
  std::string name() const override { return "lubrication"; }
  void apply(System& sys) override;
  const LubricationParams& params() const { return p_; }

 private:
  LubricationParams p_;
};

// The largest relaxation rate the term can impose on a free grain (at h = h_min): what the time
// step is checked against.
double lubrication_rate_max(const System& sys, const LubricationParams& p);

}  // namespace demcheck
