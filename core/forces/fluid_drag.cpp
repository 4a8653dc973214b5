// SPDX-License-Identifier: MIT
#include "core/forces/fluid_drag.hpp"

#include <algorithm>
#include <cmath>

#include "core/system/system.hpp"
#include "core/util/threads.hpp"

namespace demcheck {

namespace {

// F_D = A (b + c sqrt|u|)^2 u_r with A = pi d^2 rho_f / 8, b = sqrt(Re_c nu / d), c = sqrt(C_inf).
struct DragShape {
  double a, b, c;
  DragShape(double d, const FluidParams& f)
      : a(M_PI * d * d * f.density / 8.0), b(std::sqrt(f.re_c * f.nu() / d)), c(std::sqrt(f.c_inf)) {}
};

}  // namespace

Vec3 fluid_drag(const Vec3& u_r, double d, const FluidParams& f) {
  const DragShape k(d, f);
  const double s = k.b + k.c * std::sqrt(u_r.norm());
  return k.a * s * s * u_r;
}

double fluid_drag_slope(double u, double d, const FluidParams& f) {
  const DragShape k(d, f);
  const double r = std::sqrt(std::max(0.0, u));
  return k.a * (k.b + k.c * r) * (k.b + 2.0 * k.c * r);
}

double terminal_speed(double d, double rho_p, double g, const FluidParams& f) {
  // (b + c y)^2 y^2 = R with y = sqrt(v), R = (4/3) (rho_p / rho_f - 1) g d: c y^2 + b y - sqrt(R) = 0,
  // y = 2 sqrt(R) / (b + sqrt(b^2 + 4 c sqrt(R))) (the root without cancellation).
  const DragShape k(d, f);
  const double R = 4.0 / 3.0 * (rho_p / f.density - 1.0) * g * d;
  if (!(R > 0)) return 0.0;
  const double q = std::sqrt(R), y = 2.0 * q / (k.b + std::sqrt(k.b * k.b + 4.0 * k.c * q));
  return y * y;
}

void FluidDrag::apply(System& s) {
  Particles& p = s.particles;
  DEMCHECK_PARALLEL_FOR(p.size())
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!p.is_free(i)) continue;
    const double d = 2.0 * p.radius[i];
    const double volume = M_PI * d * d * d / 6.0;
    p.f[i] += fluid_drag(-p.v[i], d, fluid_) - fluid_.density * volume * g_;
  }
}

double fluid_drag_rate_max(const System& s, const FluidParams& f, double g) {
  const Particles& p = s.particles;
  double rate = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!p.is_free(i)) continue;
    const double d = 2.0 * p.radius[i];
    const double rho_p = p.mass[i] / (M_PI * d * d * d / 6.0);
    const double u = 10.0 * std::max(terminal_speed(d, rho_p, g, f), std::sqrt(g * d));
    rate = std::max(rate, fluid_drag_slope(u, d, f) / p.mass[i]);
  }
  return rate;
}

}  // namespace demcheck
