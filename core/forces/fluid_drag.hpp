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
//
// With `flow`, the fluid is not at rest but the 1D RANS flow of core/fluid/rans1d.hpp driven by the
// Shields number at its top (the sediment-transport regimes, physics.md §2.4): u_f = u(z_i) e_x at
// each grain, and every `every` DEM steps the grains' drag is handed back to the fluid per node of
// its grid (linear-hat weights, the same that interpolate u(z_i), so the two sides exchange the same
// momentum; volume per node L_x L_y h, L_y the slab thickness in 2D) [CHOICE: the kernel]. Glued bed
// grains take part in the forcing (at their prescribed velocity): their drag is how the bed holds the
// fluid. Before `from` the fluid is at rest (the bed settles under buoyancy and drag); at the first
// coupling after it the fluid is relaxed to its steady profile over the grains as they are
// [CHOICE: a developed flow from the start, rather than a spin-up from rest].
#pragma once
#include <cstddef>
#include <optional>
#include <string>

#include "core/fluid/rans1d.hpp"
#include "core/forces/force_term.hpp"
#include "core/geometry/vec.hpp"

namespace demcheck {

struct FluidFlowParams {
  double shields = 0.0;       // Theta: tau_top = Theta (rho_p - rho_f) |g| d, d the mean diameter
  std::string mixing_length = "van_driest";  // rans1d.hpp
  double kappa = 0.4;
  double bottom = 0.0, top = 0.0;  // the fluid grid's z range (u = 0 at the bottom, inside the bed)
  std::size_t cells = 0;      // grid intervals
  int every = 20;             // DEM steps per fluid step
  double from = 0.0;          // the flow starts at this time (before it the fluid is at rest: the bed settles)
  // How it starts: from the steady profile over the bed as it is then (the clear-water profile of a
  // bed at rest), or from rest (`start: rest`), the imposed stress accelerating it from the top down
  // while the grains it sets moving feed back on it as it builds up.
  bool start_from_rest = false;
};

struct FluidParams {
  double density = 0.0;    // rho_f
  double viscosity = 0.0;  // dynamic, eta_f = rho_f nu
  double re_c = 24.0;      // Stokes-limit constant of C_d
  double c_inf = 0.5;      // C_d at large Re_p
  std::optional<FluidFlowParams> flow;  // none: the fluid is at rest
  double nu() const { return viscosity / density; }
};

// The drag on a sphere of diameter d moving at -u_r relative to the fluid (u_r = u_f - v).
Vec3 fluid_drag(const Vec3& u_r, double d, const FluidParams& f);
// Its coefficient c(|u_r|) = F_D / u_r (the secant: F_D = c u_r).
double fluid_drag_coefficient(double u, double d, const FluidParams& f);
// d|F_D| / d|u_r| at relative speed u (the drag's stiffness, for the time-step guard).
double fluid_drag_slope(double u, double d, const FluidParams& f);
// Terminal settling speed of a sphere of diameter d and density rho_p under gravity g in the fluid.
double terminal_speed(double d, double rho_p, double g, const FluidParams& f);

class FluidDrag final : public ForceTerm {
 public:
  // `gravity`: the scene's gravity vector (buoyancy is -rho_f V g); zero: drag only. With
  // fluid.flow, `top_stress` is the flow's imposed stress (from the Shields number).
  FluidDrag(const FluidParams& fluid, const Vec3& gravity, double top_stress = 0.0);
  std::string name() const override { return "fluid"; }
  void apply(System& sys) override;
  std::vector<double> state() const override;
  void restore(const std::vector<double>& state) override;
  void describe(Snapshot& frame) const override;  // the flow's profile (Snapshot::fluid)
  const FluidParams& fluid() const { return fluid_; }
  // The flowing fluid (nullptr for a fluid at rest).
  const Rans1d* flow() const { return flow_ ? &*flow_ : nullptr; }
  // Hands the grains' drag to the fluid and advances it by dt_fluid (0: relaxes it to steady).
  void couple(const System& sys, double dt_fluid);

 private:
  FluidParams fluid_;
  Vec3 g_;
  std::optional<Rans1d> flow_;
  bool started_ = false;
};

// The largest relaxation rate (dF/du) / m of the drag over the free grains, at ten times the
// largest terminal settling speed among them (the speed scale of grains falling through the fluid),
// or at `flow_speed` (the fastest the fluid flows) if that is higher.
double fluid_drag_rate_max(const System& sys, const FluidParams& fluid, double g, double flow_speed = 0.0);

}  // namespace demcheck
