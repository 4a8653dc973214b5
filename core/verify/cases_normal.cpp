// SPDX-License-Identifier: MIT
// Linear spring-dashpot: restitution, contact duration, attractive-force clipping.
#include <fmt/format.h>

#include "core/verify/cases.hpp"

namespace demcheck {

namespace closed {
double hertz_tc(double y, double r, double m, double v) {
  const double dmax = hertz_dmax(y, r, m, v);
  // t_c = 2 (dmax / v) * integral_0^1 (1 - x^{5/2})^{-1/2} dx, the integral = (2/5) B(2/5, 1/2).
  const double integral = 0.4 * std::tgamma(0.4) * std::tgamma(0.5) / std::tgamma(0.9);
  return 2.0 * dmax / v * integral;
}

double clipped_linear_e(double e) {
  const double z = zeta(e), w0 = 1.0, wd = std::sqrt(1 - z * z);
  auto x = [&](double t) { return std::exp(-z * w0 * t) * std::sin(wd * t) / wd; };
  auto xd = [&](double t) { return std::exp(-z * w0 * t) * (std::cos(wd * t) - z * w0 / wd * std::sin(wd * t)); };
  auto f = [&](double t) { return w0 * w0 * x(t) + 2 * z * w0 * xd(t); };  // force / m, v0 = 1
  // f > 0 at t = 0+ and f < 0 at the unclipped end t = pi / wd: bisect between the peak and the end.
  double lo = 0.5 * pi / wd, hi = pi / wd;
  if (f(lo) < 0) lo = 1e-9;
  for (int k = 0; k < 200; ++k) {
    const double mid = 0.5 * (lo + hi);
    (f(mid) > 0 ? lo : hi) = mid;
  }
  return -xd(0.5 * (lo + hi));
}
}  // namespace closed

ContactModel linear_model(double k, double e, double mu, bool clip, double kt_ratio) {
  NormalSpec n;
  n.law = "linear";
  n.stiffness = k;
  n.damping = e < 1 ? "restitution" : "none";
  n.restitution = e;
  n.clip_attractive = clip;
  TangentialSpec t;
  if (mu > 0) {
    t.law = "history";
    t.friction = mu;
    t.stiffness_ratio = kt_ratio;
  }
  return make_contact_model(n, t, 1.0);
}

ContactModel hertz_model(double youngs, double nu, double e, double mu) {
  NormalSpec n;
  n.law = "hertz";
  n.youngs_modulus = youngs;
  n.poisson_ratio = nu;
  n.damping = e < 1 ? "restitution" : "none";
  n.restitution = e;
  TangentialSpec t;
  if (mu > 0) {
    t.law = "history";
    t.friction = mu;
  }
  return make_contact_model(n, t, 1.0);
}

void add_normal_cases(std::vector<AnalyticCase>& c) {
  // Two unit spheres (m = 1 each, m_eff = 1/2), k = 1e4: t_c = O(0.02).
  const double rho = closed::unit_mass_density;
  c.push_back({"linear.restitution", "binary head-on impact, e = 0.9, 0.5, 0.1 at dt = t_c/100, no clipping", [=] {
    std::vector<AnalyticCheck> out;
    for (double e : {0.9, 0.5, 0.1}) {
      ImpactSetup u;
      u.model = linear_model(1e4, e);
      u.rho1 = u.rho2 = rho;
      u.dt = closed::linear_tc(1e4, 0.5, e) / 100;
      const ImpactResult r = run_impact(u);
      out.push_back({fmt::format("linear e = {}", e), e, normal_restitution(u, r), 1e-4, false,
                     "issue acceptance; the predicted-velocity Verlet is second order, ~1e-5 here", r.wall_seconds});
    }
    return out;
  }});
  c.push_back({"linear.contact_time", "contact duration pi/(omega_0 sqrt(1-zeta^2)), ends interpolated, dt = t_c/100", [=] {
    std::vector<AnalyticCheck> out;
    for (double e : {0.9, 0.1}) {
      ImpactSetup u;
      u.model = linear_model(1e4, e);
      u.rho1 = u.rho2 = rho;
      const double tc = closed::linear_tc(1e4, 0.5, e);
      u.dt = tc / 100;
      const ImpactResult r = run_impact(u);
      out.push_back({fmt::format("linear t_c e = {}", e), tc, r.t_contact, 1e-3, true,
                     "linear interpolation of delta = 0 at both ends is O(dt^2) = 1e-4 of t_c", r.wall_seconds});
    }
    return out;
  }});
  c.push_back({"linear.clipped", "attractive dashpot force clipped (F_n >= 0): effective e from the exact solution", [=] {
    std::vector<AnalyticCheck> out;
    for (double e : {0.9, 0.5, 0.1}) {
      ImpactSetup u;
      u.model = linear_model(1e4, e, 0, true);
      u.rho1 = u.rho2 = rho;
      u.dt = closed::linear_tc(1e4, 0.5, e) / 200;
      const ImpactResult r = run_impact(u);
      out.push_back({fmt::format("clipped linear e_eff (nominal {})", e), closed::clipped_linear_e(e),
                     normal_restitution(u, r), 1e-3, false,
                     "the clipped end is a kink the step cannot resolve: O(dt) = 5e-3 t_c, times the small force there",
                     r.wall_seconds});
    }
    return out;
  }});
}

}  // namespace demcheck
