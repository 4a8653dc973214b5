// SPDX-License-Identifier: MIT
// Hertz: Chung & Ooi tests 1-3, restitution independent of impact speed, energy at e = 1.
#include <fmt/format.h>

#include "core/verify/cases.hpp"

namespace demcheck {

namespace {
struct Material { const char* name; double E, nu, rho; };

// One elastic Hertz impact against the closed forms: t_c, delta_max, F_max.
void elastic(std::vector<AnalyticCheck>& out, const char* test, const Material& m, double R, double v, bool wall) {
  ImpactSetup u;
  u.model = hertz_model(m.E, m.nu, 1.0);
  const double y_pair = m.E / (2 * (1 - m.nu * m.nu));
  const double y = wall ? m.E / (1 - m.nu * m.nu) : y_pair;  // rigid plane: E* = E / (1 - nu^2)
  if (wall) u.model.wall_y_eff = y;
  u.wall = wall;
  u.r1 = u.r2 = R;
  u.rho1 = u.rho2 = m.rho;
  u.normal_speed = v;
  const double mass = m.rho * 4.0 / 3.0 * closed::pi * R * R * R;
  const double m_eff = wall ? mass : mass / 2, r_eff = wall ? R : R / 2;
  const double tc = closed::hertz_tc(y, r_eff, m_eff, v);
  u.dt = tc / 200;
  const ImpactResult r = run_impact(u);
  const std::string why = "Chung & Ooi tolerance 0.5 % (verification.md §1); at t_c/200 the sampled peak misses by < 1e-4";
  out.push_back({fmt::format("{} {} t_c", test, m.name), tc, r.t_contact, 5e-3, true, why, r.wall_seconds});
  out.push_back({fmt::format("{} {} delta_max", test, m.name), closed::hertz_dmax(y, r_eff, m_eff, v), r.max_overlap, 5e-3, true, why, 0});
  out.push_back({fmt::format("{} {} F_max", test, m.name), closed::hertz_fmax(y, r_eff, m_eff, v), r.max_force, 5e-3, true, why, 0});
  out.push_back({fmt::format("{} {} e (elastic)", test, m.name), 1.0, normal_restitution(u, r), 1e-5, false,
                 "energy error of velocity Verlet at t_c/200 is ~1e-8 (verification.md §2.1)", 0});
}
}  // namespace

void add_hertz_cases(std::vector<AnalyticCase>& c) {
  c.push_back({"chung_ooi.1", "elastic normal impact of two identical spheres, v = +-10 m/s, R = 10 mm", [] {
    std::vector<AnalyticCheck> out;
    // Relative speed 20 m/s: each sphere moves at 10 m/s towards the other.
    elastic(out, "Chung-Ooi 1", {"glass", 4.8e10, 0.20, 2800}, 0.010, 20.0, false);
    elastic(out, "Chung-Ooi 1", {"limestone", 2.0e10, 0.25, 2500}, 0.010, 20.0, false);
    return out;
  }});
  c.push_back({"chung_ooi.2", "elastic normal impact of a sphere on a rigid plane, v = 0.2 m/s, R = 0.1 m", [] {
    std::vector<AnalyticCheck> out;
    elastic(out, "Chung-Ooi 2", {"Al alloy", 7.0e10, 0.30, 2699}, 0.10, 0.2, true);
    elastic(out, "Chung-Ooi 2", {"Mg alloy", 4.0e10, 0.35, 1800}, 0.10, 0.2, true);
    return out;
  }});
  c.push_back({"chung_ooi.3", "damped normal impact on a rigid plane: e_out = e_in (Al oxide, R = 2.5 mm, v = 3.9 m/s)", [] {
    std::vector<AnalyticCheck> out;
    for (double e : {0.1, 0.3, 0.5, 0.7, 0.9, 1.0}) {
      ImpactSetup u;
      u.model = hertz_model(3.8e11, 0.23, e);
      u.model.wall_y_eff = 3.8e11 / (1 - 0.23 * 0.23);
      u.wall = true;
      u.r1 = 2.5e-3;
      u.rho1 = 4000;
      u.normal_speed = 3.9;
      const double mass = 4000 * 4.0 / 3.0 * closed::pi * std::pow(2.5e-3, 3);
      u.dt = closed::hertz_tc(u.model.wall_y_eff, 2.5e-3, mass, 3.9) / 100;
      const ImpactResult r = run_impact(u);
      out.push_back({fmt::format("Chung-Ooi 3 e_in = {}", e), e, normal_restitution(u, r), 1e-3, false,
                     "Chrono's tolerance (verification.md §1); constant-e Hertz damping, no clipping", r.wall_seconds});
    }
    return out;
  }});
  c.push_back({"hertz.restitution_vs_speed", "LIGGGHTS Hertz damping: e independent of impact speed over four decades", [] {
    std::vector<AnalyticCheck> out;
    const double rho = closed::unit_mass_density;
    for (double e : {0.1, 0.3, 0.5, 0.7, 0.9})
      for (double v : {0.01, 0.1, 1.0, 10.0}) {
        ImpactSetup u;
        u.model = hertz_model(1e5, 0.3, e);
        u.rho1 = u.rho2 = rho;
        u.normal_speed = v;
        u.dt = closed::hertz_tc(u.model.hertz.y_eff, 0.25, 0.5, v) / 100;
        const ImpactResult r = run_impact(u);
        out.push_back({fmt::format("Hertz e = {} at v = {}", e, v), e, normal_restitution(u, r), 1e-3, false,
                       "issue acceptance: 1e-3 at every speed; the model itself returns e to ~1e-5", r.wall_seconds});
      }
    return out;
  }});
  c.push_back({"hertz.energy", "elastic Hertz (e = 1): energy conservation and its order of convergence", [] {
    std::vector<AnalyticCheck> out;
    const double rho = closed::unit_mass_density;
    double err[2] = {0, 0};
    const int n[2] = {25, 100};
    for (int k = 0; k < 2; ++k) {
      ImpactSetup u;
      u.model = hertz_model(1e5, 0.3, 1.0);
      u.rho1 = u.rho2 = rho;
      u.dt = closed::hertz_tc(u.model.hertz.y_eff, 0.25, 0.5, 1.0) / n[k];
      const ImpactResult r = run_impact(u);
      err[k] = std::fabs(1 - normal_restitution(u, r));
    }
    {
      ImpactSetup u;
      u.model = hertz_model(1e5, 0.3, 1.0);
      u.rho1 = u.rho2 = rho;
      u.dt = closed::hertz_tc(u.model.hertz.y_eff, 0.25, 0.5, 1.0) / 50;
      const ImpactResult r = run_impact(u);
      out.push_back({"Hertz e = 1 at t_c/50", 1.0, normal_restitution(u, r), 5e-5, false,
                     "verification.md §2.1 quotes 3.4e-6 for one onset phase; the delta^1.5 onset makes it phase-dependent (2.5e-5 here)",
                     r.wall_seconds});
    }
    // Observed order between t_c/25 and t_c/100; velocity Verlet: at least 2.
    const double order = std::log(err[0] / std::max(err[1], 1e-300)) / std::log(4.0);
    out.push_back({"Hertz e = 1 observed order", 2.0, std::min(order, 2.0), 0.0, false,
                   "velocity Verlet is at least second order (about 3.5 for this end-of-collision error)", 0});
    return out;
  }});
}

}  // namespace demcheck
