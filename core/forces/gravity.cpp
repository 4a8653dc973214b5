// SPDX-License-Identifier: MIT
#include "core/forces/gravity.hpp"

#include "core/system/system.hpp"
#include "core/util/threads.hpp"

namespace demcheck {

void Gravity::apply(System& sys) {
  Particles& p = sys.particles;
  parallel_for(p.size(), [&](std::size_t i) {
    if (p.is_free(i)) p.f[i] += p.mass[i] * g_;
  });
}

}  // namespace demcheck
