// SPDX-License-Identifier: MIT
#include "core/forces/gravity.hpp"

#include "core/system/system.hpp"
#include "core/util/threads.hpp"

namespace demcheck {

void Gravity::apply(System& sys) {
  Particles& p = sys.particles;
  DEMCHECK_PARALLEL_FOR(p.size())
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.is_free(i)) p.f[i] += p.mass[i] * g_;
}

}  // namespace demcheck
