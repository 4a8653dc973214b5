// SPDX-License-Identifier: MIT
// Restitution <-> damping maps and contact durations (closed forms; see physics.md §1.2, §1.4).
#pragma once
#include <cmath>
#include <stdexcept>

namespace demcheck {

constexpr double kPi = 3.14159265358979323846;

// Damping ratio of the linear spring-dashpot m x'' + gamma x' + k x = 0 that returns e:
//   e = exp(-pi zeta / sqrt(1 - zeta^2))  <=>  zeta = -ln e / sqrt(pi^2 + ln^2 e).
inline double zeta_from_restitution(double e) {
  if (!(e > 0.0 && e <= 1.0)) throw std::invalid_argument("restitution must lie in (0, 1]");
  const double l = std::log(e);
  return -l / std::sqrt(kPi * kPi + l * l);
}
inline double restitution_from_zeta(double zeta) {
  if (!(zeta >= 0.0 && zeta < 1.0)) throw std::invalid_argument("damping ratio must lie in [0, 1)");
  return std::exp(-kPi * zeta / std::sqrt(1.0 - zeta * zeta));
}

// Linear law: contact duration t_c = pi / (omega_0 sqrt(1 - zeta^2)), omega_0 = sqrt(k / m_eff).
inline double linear_contact_time(double k, double m_eff, double zeta) {
  return kPi / (std::sqrt(k / m_eff) * std::sqrt(1.0 - zeta * zeta));
}
// Stiffness that gives contact duration t_c at damping ratio zeta (the inverse map).
inline double linear_stiffness_from_contact_time(double t_c, double m_eff, double zeta) {
  const double w = kPi / (t_c * std::sqrt(1.0 - zeta * zeta));
  return m_eff * w * w;
}

// Elastic Hertz impact at approach speed v, F = (4/3) Y* sqrt(R*) delta^{3/2} (verification.md §0):
//   delta_max = (15 m* v^2 / (16 Y* sqrt(R*)))^{2/5},  t_c = 2.86827 (m*^2 / (R* Y*^2 v))^{1/5}.
// The constant is 2 (15/16)^{2/5} * (2/5) B(2/5, 1/2); computed here rather than copied.
inline double hertz_tc_constant() {
  const double b = std::tgamma(0.4) * std::tgamma(0.5) / std::tgamma(0.9);
  return 2.0 * std::pow(15.0 / 16.0, 0.4) * 0.4 * b;
}
inline double hertz_max_overlap(double y_eff, double r_eff, double m_eff, double v) {
  return std::pow(15.0 * m_eff * v * v / (16.0 * y_eff * std::sqrt(r_eff)), 0.4);
}
inline double hertz_max_force(double y_eff, double r_eff, double m_eff, double v) {
  const double d = hertz_max_overlap(y_eff, r_eff, m_eff, v);
  return 4.0 / 3.0 * y_eff * std::sqrt(r_eff) * std::pow(d, 1.5);
}
inline double hertz_contact_time(double y_eff, double r_eff, double m_eff, double v) {
  return hertz_tc_constant() * std::pow(m_eff * m_eff / (r_eff * y_eff * y_eff * v), 0.2);
}

// Rayleigh wave time of a sphere, the LIGGGHTS form T_R = pi R sqrt(rho/G) / (0.1631 nu + 0.8766).
inline double rayleigh_time(double radius, double density, double youngs, double poisson) {
  const double g = youngs / (2.0 * (1.0 + poisson));
  return kPi * radius * std::sqrt(density / g) / (0.1631 * poisson + 0.8766);
}

}  // namespace demcheck
