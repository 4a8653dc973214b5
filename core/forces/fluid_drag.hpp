// SPDX-License-Identifier: MIT
// A Newtonian fluid at rest around the grains (physics.md §2.3, the gravity flows in air of the
// paper's scene S2): buoyancy and the drag of the Durán-type models,
//   u_r  = u_f - v_i                      (u_f = 0: the fluid at rest)
//   Re_p = |u_r| d_i / nu,   C_d = (sqrt(Re_c / Re_p) + sqrt(C_inf))^2,   Re_c = 24, C_inf = 0.5
//   F_D  = (pi d_i^2 / 8) rho_f C_d |u_r| u_r,   F_b = -rho_f V_i g   (V_i = pi d_i^3 / 6)
// The drag law is physics.md's reading of Durán et al. 2011/2012 and Pähtz & Durán 2017/2018
// (Camenen's form, m = 2) and is marked UNVERIFIED there: it is the law the paper's cited model is
// believed to use, implemented as written. Written as C_d |u_r| = (sqrt(Re_c nu / d) +
// sqrt(C_inf |u_r|))^2, it is smooth at u_r = 0, where it is Stokes's 3 pi eta_f d u_r. No fluid
// torque [CHOICE: the model has none]. The term is explicit (the half-step velocity, as the
// viscous drag); the build refuses dt gamma > 0.5 with gamma the drag's relaxation rate
// (dF/du) / m at ten times the largest grain's terminal settling speed.
// Terminal speed in still fluid, v_s / sqrt((s - 1) g d) = x^2 with
//   sqrt(C_inf) x^2 + sqrt(Re_c / Ga) x - sqrt(4/3) = 0,   Ga = sqrt((s - 1) g d) d / nu:
// 0.0521 (Ga = 1), 0.345 (10), 0.956 (100), tested against a falling grain.
#pragma once
#include "core/forces/force_term.hpp"
#include "core/geometry/vec.hpp"

namespace demcheck {

struct FluidParams {
  double density = 0.0;    // rho_f
  double viscosity = 0.0;  // dynamic, eta_f = rho_f nu
  double re_c = 24.0;      // Stokes-limit constant of C_d
  double c_inf = 0.5;      // C_d at large Re_p
  double nu() const { return viscosity / density; }
};

// The drag on a sphere of diameter d moving at -u_r relative to the fluid (u_r = u_f - v).
Vec3 fluid_drag(const Vec3& u_r, double d, const FluidParams& f);
// d|F_D| / d|u_r| at relative speed u (the drag's stiffness, for the time-step guard).
double fluid_drag_slope(double u, double d, const FluidParams& f);
// Terminal settling speed of a sphere of diameter d and density rho_p under gravity g in the fluid.
double terminal_speed(double d, double rho_p, double g, const FluidParams& f);

class FluidDrag final : public ForceTerm {
 public:
  // `gravity`: the scene's gravity vector (buoyancy is -rho_f V g); zero: drag only.
  FluidDrag(const FluidParams& fluid, const Vec3& gravity) : fluid_(fluid), g_(gravity) {}
  std::string name() const override { return "fluid"; }
  void apply(System& sys) override;
  const FluidParams& fluid() const { return fluid_; }

 private:
  FluidParams fluid_;
  Vec3 g_;
};

// The largest relaxation rate (dF/du) / m of the drag over the free grains, at ten times the
// largest terminal settling speed among them (the speed scale of grains falling through the fluid).
double fluid_drag_rate_max(const System& sys, const FluidParams& fluid, double g);

}  // namespace demcheck
