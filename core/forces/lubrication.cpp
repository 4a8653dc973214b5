// SPDX-License-Identifier: MIT
#include "core/forces/lubrication.hpp"

#include <algorithm>
#include <cmath>

#include "core/system/system.hpp"

namespace demcheck {

LubricationCoefficients lubrication_coefficients(double eta, double a, double a_large, double h) {
  const double b = a_large / a, b1 = 1.0 + b;
  const double ht = h / a, L = std::log(b1 / (2.0 * ht));  // ln(1 / xi), xi = 2 h~ / (1 + beta)
  LubricationCoefficients c;
  c.squeeze = 6.0 * M_PI * eta * a *
              (b * b / (b1 * b1 * ht) + b * (1.0 + 7.0 * b + b * b) / (5.0 * b1 * b1 * b1) * L +
               (1.0 + 18.0 * b - 29.0 * b * b + 18.0 * b * b * b + b * b * b * b) / (21.0 * std::pow(b1, 4)) * ht * L);
  c.shear = 6.0 * M_PI * eta * a *
            (4.0 * b * (2.0 + b + 2.0 * b * b) / (15.0 * b1 * b1 * b1) * L +
             4.0 * (16.0 - 45.0 * b + 58.0 * b * b - 45.0 * b * b * b + 16.0 * b * b * b * b) / (375.0 * std::pow(b1, 4)) *
                 ht * L);
  c.pump = 8.0 * M_PI * eta * a * a * a *
           (2.0 * b / (5.0 * b1) * L + 2.0 * (8.0 + 6.0 * b + 33.0 * b * b) / (125.0 * b1 * b1) * ht * L);
  return c;
}

void Lubrication::apply(System& s) {
  Particles& p = s.particles;
  const bool consistent = s.scheme == ContactScheme::Consistent;
  const std::vector<Vec3>& v = consistent ? s.v_force : p.v;
  const std::vector<Vec3>& w = consistent ? s.omega_force : p.omega;
  for (const Pair& q : s.list.pairs()) {
    const std::size_t i = q.first, j = q.second;
    if (!p.is_free(i) && !p.is_free(j)) continue;
    int kz = 0;
    const Vec3 d = s.box.separation(p.x[i], p.x[j], kz);
    const double r = d.norm();
    const double a = std::min(p.radius[i], p.radius[j]), al = std::max(p.radius[i], p.radius[j]);
    const double h = r - p.radius[i] - p.radius[j];
    if (h > p_.h_max * a || !(r > 0)) continue;
    const LubricationCoefficients c = lubrication_coefficients(p_.viscosity, a, al, std::max(h, p_.h_min * a));
    const Vec3 n = d / r;
    const Vec3 image_v(kz * s.box.le_velocity(), 0.0, 0.0);
    const Vec3 vij = v[i] - v[j] - image_v - (p.radius[i] * w[i] + p.radius[j] * w[j]).cross(n);
    const double vn = vij.dot(n);
    const Vec3 f = -c.squeeze * vn * n - c.shear * (vij - vn * n);
    Vec3 dw = w[i] - w[j];
    dw -= dw.dot(n) * n;
    const Vec3 nxf = n.cross(f);
    p.f[i] += f;
    p.f[j] -= f;
    p.torque[i] -= p.radius[i] * nxf + c.pump * dw;
    p.torque[j] -= p.radius[j] * nxf - c.pump * dw;
  }
}

double lubrication_rate_max(const System& s, const LubricationParams& lp) {
  const Particles& p = s.particles;
  double rmin = 0, rmax = 0, mmin = 0, imin = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!p.is_free(i)) continue;
    if (mmin == 0 || p.mass[i] < mmin) mmin = p.mass[i], rmin = p.radius[i];
    rmax = std::max(rmax, p.radius[i]);
    const double inertia = 1.0 / p.inv_inertia[i];
    if (imin == 0 || inertia < imin) imin = inertia;
  }
  if (mmin == 0) return 0;
  // The smallest grain against the largest: the largest coefficients per unit mass of the small one.
  const LubricationCoefficients c = lubrication_coefficients(lp.viscosity, rmin, rmax, lp.h_min * rmin);
  const double m_eff = 0.5 * mmin;  // two of the lightest grains squeezing: the lightest pair
  // Squeeze: the gap closes at F (1/m_i + 1/m_j). Shear: the surfaces' relative velocity changes
  // through translation and rotation, F (2/m + 2 a^2 / I). Pump: the relative spin, 2 A_pu / I.
  return std::max({c.squeeze / m_eff, c.shear * (1.0 / m_eff + 2.0 * rmin * rmin / imin), 2.0 * c.pump / imin});
}

}  // namespace demcheck
