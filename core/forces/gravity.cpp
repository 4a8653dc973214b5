// SPDX-License-Identifier: MIT
#include "core/forces/gravity.hpp"

#include "core/system/system.hpp"

namespace demcheck {

void Gravity::apply(System& sys) {
  Particles& p = sys.particles;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.is_free(i)) p.f[i] += p.mass[i] * g_;
}

}  // namespace demcheck
