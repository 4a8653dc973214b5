// SPDX-License-Identifier: MIT
// Centre-of-mass height of a glued group, from its grains (independent of RigidGroup::z), for
// tests of the wall drive and of the affine flow it defines.
#pragma once
#include "core/system/system.hpp"

namespace demcheck::test {

inline double group_com_z(const System& s, int g) {
  double m = 0, mz = 0;
  for (std::size_t i = 0; i < s.particles.size(); ++i)
    if (s.particles.group[i] == g) m += s.particles.mass[i], mz += s.particles.mass[i] * s.particles.x[i].z();
  return mz / m;
}

}  // namespace demcheck::test
