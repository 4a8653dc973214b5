// SPDX-License-Identifier: MIT
#include "core/integrate/overdamped.hpp"

#include <algorithm>
#include <cmath>

#include "core/forces/viscous_drag.hpp"
#include "core/system/system.hpp"
#include "core/util/threads.hpp"

namespace demcheck {

void overdamped_velocities(System& s) {
  Particles& p = s.particles;
  const double eta = s.overdamped_viscosity;
  const Vec3 omega_f(0.0, 0.5 * imposed_shear_rate(s), 0.0);
  parallel_for(p.size(), [&](std::size_t i) {
    if (!p.is_free(i)) return;
    const double d = 2.0 * p.radius[i];
    p.v[i] = Vec3(affine_flow_x(s, p.x[i].z()), 0.0, 0.0) + p.f[i] / (3.0 * M_PI * eta * d);
    p.omega[i] = omega_f + p.torque[i] / (M_PI * eta * d * d * d);
  });
}

double overdamped_rate_max(const System& s, double kn, double kt) {
  double dmin = 0;
  for (std::size_t i = 0; i < s.particles.size(); ++i)
    if (s.particles.is_free(i) && (dmin == 0 || s.particles.radius[i] < 0.5 * dmin)) dmin = 2.0 * s.particles.radius[i];
  if (dmin == 0) return 0;
  const double drag = 3.0 * M_PI * s.overdamped_viscosity * dmin;
  // Normal: both grains move, 2 k_n / drag. Tangential: the spring slides both surfaces through
  // translation (2 k_t / drag) and spin (2 k_t R^2 / (pi eta d^3) = (3/2) k_t / drag): (7/2) k_t / drag.
  return std::max(2.0 * kn, 3.5 * kt) / drag;
}

}  // namespace demcheck
