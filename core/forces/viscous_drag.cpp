// SPDX-License-Identifier: MIT
#include "core/forces/viscous_drag.hpp"

#include <algorithm>
#include <cmath>

#include "core/system/system.hpp"
#include "core/util/threads.hpp"

namespace demcheck {

double imposed_shear_rate(const System& s) {
  if (s.drive.active()) return s.drive.rate;
  return s.box.lees_edwards ? s.box.le_rate : 0.0;
}

double affine_flow_x(const System& s, double z) {
  if (s.drive.active()) {
    const double z_mid = 0.5 * (s.groups[s.drive.bottom].z + s.groups[s.drive.top].z);
    return s.drive.rate * (z - z_mid);
  }
  if (s.box.lees_edwards) return s.box.le_rate * (z - (s.box.lo.z() + 0.5 * s.box.length.z()));
  return 0.0;
}

void ViscousDrag::apply(System& s) {
  if (s.time < from_) return;
  Particles& p = s.particles;
  const double omega_f = 0.5 * imposed_shear_rate(s);
  parallel_for(p.size(), [&](std::size_t i) {
    if (!p.is_free(i)) return;
    const double d = 2.0 * p.radius[i];
    const Vec3 u(affine_flow_x(s, p.x[i].z()), 0.0, 0.0);
    p.f[i] -= 3.0 * M_PI * eta_ * d * (p.v[i] - u);
    p.torque[i] -= M_PI * eta_ * d * d * d * (p.omega[i] - Vec3(0.0, omega_f, 0.0));
  });
}

double drag_rate_max(const System& s, double eta) {
  const Particles& p = s.particles;
  double g = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!p.is_free(i)) continue;
    const double d = 2.0 * p.radius[i];
    g = std::max(g, 3.0 * M_PI * eta * d / p.mass[i]);
    g = std::max(g, M_PI * eta * d * d * d * p.inv_inertia[i]);
  }
  return g;
}

}  // namespace demcheck
