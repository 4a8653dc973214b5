// SPDX-License-Identifier: MIT
#include "core/verify/work_precision.hpp"

#include <algorithm>
#include <cmath>

#include "core/verify/cases.hpp"

namespace demcheck {

WorkPrecisionSeries work_precision(const std::string& law, ContactScheme scheme, double e,
                                   const std::vector<double>& steps_per_contact, int repeats) {
  WorkPrecisionSeries out;
  out.law = law;
  out.scheme = scheme == ContactScheme::Consistent ? "consistent" : "lammps";
  out.e_nominal = e;
  const double rho = closed::unit_mass_density;
  ImpactSetup u;
  u.rho1 = u.rho2 = rho;
  u.scheme = scheme;
  double tc0;
  if (law == "linear") {
    u.model = linear_model(1e4, e);
    tc0 = closed::linear_tc(1e4, 0.5, e);
    out.e_reference = e;
    out.tc_reference = tc0;
    out.reference = "closed form (exact solution of the damped oscillator)";
  } else {
    u.model = hertz_model(1e5, 0.3, e);
    tc0 = closed::hertz_tc(u.model.hertz.y_eff, 0.25, 0.5, 1.0);
    // The damped Hertz law has no closed-form t_c (and e only to ~1e-5): the reference is the same
    // impact at t_c/20000 in the Consistent scheme (a dt -> 0 limit, verification.md §6).
    ImpactSetup ref = u;
    ref.scheme = ContactScheme::Consistent;
    ref.dt = tc0 / 20000;
    const ImpactResult r = run_impact(ref);
    out.e_reference = normal_restitution(ref, r);
    out.tc_reference = r.t_contact;
    out.reference = "the same impact at t_c/20000 (dt -> 0 reference)";
  }
  for (double n : steps_per_contact) {
    WorkPrecisionPoint p;
    p.steps_per_contact = n;
    u.dt = tc0 / n;
    double best = INFINITY;
    ImpactResult r;
    for (int k = 0; k < std::max(1, repeats); ++k) {
      r = run_impact(u);
      best = std::min(best, r.wall_seconds);
    }
    p.e = normal_restitution(u, r);
    p.e_error = std::fabs(p.e - out.e_reference);
    p.tc_error = std::fabs(r.t_contact - out.tc_reference) / out.tc_reference;
    p.wall_seconds = best;
    if (!out.points.empty()) {
      const WorkPrecisionPoint& q = out.points.back();
      const double l = std::log(n / q.steps_per_contact);
      p.order_e = std::log(q.e_error / p.e_error) / l;
      p.order_tc = std::log(q.tc_error / p.tc_error) / l;
    }
    out.points.push_back(p);
  }
  return out;
}

void to_json(nlohmann::json& j, const WorkPrecisionSeries& s) {
  j = {{"law", s.law}, {"scheme", s.scheme}, {"e_nominal", s.e_nominal}, {"e_reference", s.e_reference},
       {"tc_reference", s.tc_reference}, {"reference", s.reference}, {"points", nlohmann::json::array()}};
  for (const auto& p : s.points)
    j["points"].push_back({{"steps_per_contact", p.steps_per_contact}, {"e", p.e}, {"e_error", p.e_error},
                           {"tc_error", p.tc_error}, {"wall_seconds", p.wall_seconds}, {"order_e", p.order_e},
                           {"order_tc", p.order_tc}});
}

}  // namespace demcheck
