// SPDX-License-Identifier: MIT
#include "core/system/particles.hpp"

#include "core/model/damping.hpp"

namespace demcheck {

std::size_t add_particle(Particles& p, const Vec3& x, double radius, double density, Shape shape,
                         std::int32_t group, const Vec3& v, const Vec3& omega) {
  const std::size_t i = p.size();
  p.resize(i + 1);
  p.id[i] = static_cast<std::int64_t>(i);
  p.x[i] = x;
  p.v[i] = v;
  p.omega[i] = omega;
  p.radius[i] = radius;
  p.mass[i] = density * 4.0 / 3.0 * kPi * radius * radius * radius;
  const double inertia = (shape == Shape::Sphere ? 0.4 : 0.5) * p.mass[i] * radius * radius;
  p.group[i] = group;
  p.inv_mass[i] = group < 0 ? 1.0 / p.mass[i] : 0.0;
  p.inv_inertia[i] = group < 0 ? 1.0 / inertia : 0.0;
  return i;
}

}  // namespace demcheck
