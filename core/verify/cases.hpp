// SPDX-License-Identifier: MIT
// Registration of the analytic cases, one function per family, and the closed forms they share.
#pragma once
#include <cmath>
#include <vector>

#include "core/scene/build.hpp"
#include "core/verify/analytic_suite.hpp"
#include "core/verify/impact.hpp"

namespace demcheck {

void add_normal_cases(std::vector<AnalyticCase>& c);      // linear law: e, t_c, clipping
void add_hertz_cases(std::vector<AnalyticCase>& c);       // Hertz: Chung & Ooi 1-3, e(v), energy
void add_tangential_cases(std::vector<AnalyticCase>& c);  // Chung & Ooi 4-8 (gross sliding, sign test)
void add_gravity_cases(std::vector<AnalyticCase>& c);     // free fall, slide-to-roll, incline, drop

namespace closed {
constexpr double pi = 3.14159265358979323846;
// Damping ratio of the linear oscillator that returns e (solved here, not taken from the core).
// Density that gives a sphere of radius 1/2 unit mass (the suite's unit spheres, m_eff = 1/2).
constexpr double unit_mass_density = 3.0 / (4.0 * pi * 0.125);
inline double zeta(double e) { return -std::log(e) / std::sqrt(pi * pi + std::log(e) * std::log(e)); }
// Linear contact duration pi / (omega_0 sqrt(1 - zeta^2)).
inline double linear_tc(double k, double m, double e) { return pi / (std::sqrt(k / m) * std::sqrt(1 - zeta(e) * zeta(e))); }
// Hertz elastic impact (verification.md §0): integral_0^1 (1 - x^{5/2})^{-1/2} dx by quadrature.
double hertz_tc(double y_eff, double r_eff, double m_eff, double v);
inline double hertz_dmax(double y, double r, double m, double v) { return std::pow(15 * m * v * v / (16 * y * std::sqrt(r)), 0.4); }
inline double hertz_fmax(double y, double r, double m, double v) { return 4.0 / 3.0 * y * std::sqrt(r) * std::pow(hertz_dmax(y, r, m, v), 1.5); }
// Effective restitution of the linear spring-dashpot when the attractive end is clipped: the
// contact ends where k x + gamma x' = 0, found on the exact solution by bisection.
double clipped_linear_e(double e);
}  // namespace closed

// Linear and Hertz contact models from the scene mapping (the code under test).
ContactModel linear_model(double k, double e, double mu = 0, bool clip = false, double kt_ratio = 2.0 / 7.0);
ContactModel hertz_model(double youngs, double nu, double e, double mu = 0);

}  // namespace demcheck
