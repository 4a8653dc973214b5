// SPDX-License-Identifier: MIT
// Chung & Ooi tests 4-8 in the gross-sliding range (rigid-body closed forms, verification.md §1)
// and test 7 as the sign test of the relative contact velocity.
// Axes: the sphere moves along +x over the plane z = 0 (or towards sphere 2 along +x); with this
// convention a sliding impact spins it up with positive omega_y (Chung & Ooi plot -omega_y).
#include <fmt/format.h>

#include "core/verify/cases.hpp"

namespace demcheck {

namespace {
constexpr double kDeg = closed::pi / 180.0;

ImpactSetup wall_impact(double E, double nu, double rho, double R, double e, double mu, double vn) {
  ImpactSetup u;
  u.model = hertz_model(E, nu, e, mu);
  u.model.wall_y_eff = E / (1 - nu * nu);  // rigid plane
  u.wall = true;
  u.r1 = R;
  u.rho1 = rho;
  u.normal_speed = vn;
  const double mass = rho * 4.0 / 3.0 * closed::pi * R * R * R;
  u.dt = closed::hertz_tc(u.model.wall_y_eff, R, mass, vn) / 200;
  return u;
}
// The rigid-body forms assume F_t = mu F_n >= 0. With damping, the end of a Hertz contact pulls
// (F_n < 0) and the |F_n| cap of LAMMPS/LIGGGHTS keeps friction acting: 20 % more tangential
// impulse at e = 0.5. These cases therefore clip the attractive force and put the measured
// normal restitution e' into the closed form (x = 3.5 mu (1 + e') V_n / V_s).
const char* kClipped = "attractive end clipped, closed form with the measured e'";
const char* kRigid = "rigid-body gross-slip closed form; 1 % as in verification.md §1 (micro-slip at the start of contact shifts it by < 0.1 %)";
}  // namespace

void add_tangential_cases(std::vector<AnalyticCase>& c) {
  c.push_back({"chung_ooi.4", "oblique impact on a plane, |v| = 3.9 m/s, mu = 0.092, e = 0.98, gross sliding (theta > 32.5 deg)", [] {
    std::vector<AnalyticCheck> out;
    const double mu = 0.092, e = 0.98, v = 3.9, R = 2.5e-3;
    for (double th : {35.0, 40.0, 50.0, 60.0, 70.0, 85.0}) {
      ImpactSetup u = wall_impact(3.8e11, 0.23, 4000, R, e, mu, v * std::cos(th * kDeg));
      u.tangential_speed = v * std::sin(th * kDeg);
      const ImpactResult r = run_impact(u);
      const double et = 1 - mu * (1 + e) / std::tan(th * kDeg);
      const double w = 2.5 * mu * (1 + e) * v * std::cos(th * kDeg) / R;
      const double reb = std::atan((std::tan(th * kDeg) - 3.5 * mu * (1 + e)) / e) / kDeg;
      const double reb_m = std::atan((r.v1.x() - R * r.omega1.y()) / r.v1.z()) / kDeg;
      out.push_back({fmt::format("Chung-Ooi 4 e_t at {} deg", th), et, r.v1.x() / u.tangential_speed, 1e-2, true, kRigid, r.wall_seconds});
      out.push_back({fmt::format("Chung-Ooi 4 omega' at {} deg", th), w, r.omega1.y(), 1e-2, true, kRigid, 0});
      out.push_back({fmt::format("Chung-Ooi 4 rebound angle at {} deg [deg]", th), reb, reb_m, 0.5, false,
                     "0.5 degree, verification.md §1", 0});
    }
    return out;
  }});
  c.push_back({"chung_ooi.5", "oblique impact, V_n = 5 m/s, e = 1, mu = 0.3, steel R = 10 um: sliding plateau", [] {
    std::vector<AnalyticCheck> out;
    const double mu = 0.3, vn = 5, R = 1e-5;
    for (double x : {10.0, 14.0, 20.0}) {
      ImpactSetup u = wall_impact(2.08e11, 0.30, 7850, R, 1.0, mu, vn);
      u.tangential_speed = x * mu * vn;
      const ImpactResult r = run_impact(u);
      const double vs = r.v1.x() - R * r.omega1.y();
      out.push_back({fmt::format("Chung-Ooi 5 V's/(mu V'n) at Vt/(mu Vn) = {}", x), x - 7, vs / (mu * r.v1.z()), 1e-2, true, kRigid, r.wall_seconds});
      out.push_back({fmt::format("Chung-Ooi 5 R w'/(mu Vn) at Vt/(mu Vn) = {}", x), 5.0, R * r.omega1.y() / (mu * vn), 1e-2, true, kRigid, 0});
    }
    return out;
  }});
  c.push_back({"chung_ooi.6", "spinning sphere onto a plane, V_n = 0.2 m/s, e = 0.5, mu = 0.4: beta = x - 1 while sliding", [] {
    std::vector<AnalyticCheck> out;
    const double mu = 0.4, e = 0.5, vn = 0.2, R = 0.1;
    for (double x : {0.2, 0.5, 0.8}) {
      ImpactSetup u = wall_impact(7e10, 0.33, 2700, R, e, mu, vn);
      u.model.hertz.clip = true;  // see kClipped
      const double vs = 3.5 * mu * (1 + e) * vn / x;
      u.omega1 = Vec3(0, -vs / R, 0);  // contact-point slip v_x - R omega_y = +vs
      const ImpactResult r = run_impact(u);
      const double em = normal_restitution(u, r);
      const double beta = -(r.v1.x() - R * r.omega1.y()) / vs;
      out.push_back({fmt::format("Chung-Ooi 6 beta at x = {}", x), 3.5 * mu * (1 + em) * vn / vs - 1, beta, 1e-2, true,
                     kClipped, r.wall_seconds});
    }
    return out;
  }});
  c.push_back({"chung_ooi.7", "counter-spinning identical spheres: no slip at the contact (sign test of v_ij)", [] {
    std::vector<AnalyticCheck> out;
    const double vn = 0.2, R = 0.1;
    for (double th : {5.0, 45.0, 85.0}) {
      ImpactSetup u;
      u.model = hertz_model(7e10, 0.33, 0.5, 0.4);
      u.r1 = u.r2 = R;
      u.rho1 = u.rho2 = 2700;
      u.normal_speed = 2 * vn;
      const double w = vn / R * std::tan(th * kDeg);
      u.omega1 = Vec3(0, 0, w);
      u.omega2 = Vec3(0, 0, -w);
      const double mass = 2700 * 4.0 / 3.0 * closed::pi * R * R * R;
      u.dt = closed::hertz_tc(7e10 / (2 * (1 - 0.33 * 0.33)), R / 2, mass / 2, 2 * vn) / 200;
      const ImpactResult r = run_impact(u);
      out.push_back({fmt::format("Chung-Ooi 7 omega'/omega at {} deg", th), 1.0, r.omega1.z() / w, 1e-6, false,
                     "exact: zero slip means zero tangential force (verification.md §1)", r.wall_seconds});
      out.push_back({fmt::format("Chung-Ooi 7 v'_t / V_n at {} deg", th), 0.0, r.v1.y() / vn, 1e-9, false,
                     "exact: zero slip means zero tangential force", 0});
    }
    return out;
  }});
  c.push_back({"chung_ooi.8", "spinning sphere onto a resting sphere 5x larger and 1000x denser: beta = x - 1 while sliding", [] {
    std::vector<AnalyticCheck> out;
    const double mu = 0.4, e = 0.5, vn = 0.2, R1 = 0.1, R2 = 0.5;
    for (double x : {0.2, 0.5, 0.8}) {
      ImpactSetup u;
      u.model = hertz_model(7e10, 0.33, e, mu);
      u.model.hertz.clip = true;  // see kClipped
      u.r1 = R1;
      u.r2 = R2;
      u.rho1 = 2700;
      u.rho2 = 2700e3;
      u.normal_speed = vn;
      const double vs = 3.5 * mu * (1 + e) * vn / x;
      u.omega1 = Vec3(0, 0, vs / R1);  // slip along +y at the contact
      const double m1 = 2700 * 4.0 / 3.0 * closed::pi * R1 * R1 * R1, m2 = m1 * 125e3;
      u.dt = closed::hertz_tc(7e10 / (2 * (1 - 0.33 * 0.33)), R1 * R2 / (R1 + R2), m1 * m2 / (m1 + m2), vn) / 200;
      const ImpactResult r = run_impact(u);
      const double vs_after = (r.v1.y() - r.v2.y()) + R1 * r.omega1.z() + R2 * r.omega2.z();
      const double em = normal_restitution(u, r);
      out.push_back({fmt::format("Chung-Ooi 8 beta at x = {}", x), 3.5 * mu * (1 + em) * vn / vs - 1, -vs_after / vs, 1e-2, true,
                     "two solid spheres in gross slip: beta = x - 1 for any masses (impulse algebra); 1 %; " + std::string(kClipped),
                     r.wall_seconds});
    }
    return out;
  }});
}

}  // namespace demcheck
