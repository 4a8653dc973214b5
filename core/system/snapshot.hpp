// SPDX-License-Identifier: MIT
#pragma once
#include <functional>
#include <vector>

#include "core/io/snapshot.hpp"
#include "core/system/system.hpp"

namespace demcheck {
// The current state of a run as a Snapshot (contacts are filled in by the caller's force pass).
Snapshot take_snapshot(const System& sys);

// The same frame, with `contacts` (and the contact stress sampled since the last frame, if any), handed to `use` with the system's own per-particle arrays moved
// into it rather than copied, and moved back when `use` returns or throws. A frame of a large
// system then costs no second copy of its positions, velocities and spins (about 100 bytes a
// particle at the run's peak, docs/benchmarks.md). `use` must not touch the system meanwhile.
void with_snapshot(System& sys, std::vector<SnapshotContact> contacts, const std::function<void(const Snapshot&)>& use,
                   StressProfile contact_stress = {});
}  // namespace demcheck
