// SPDX-License-Identifier: MIT
#pragma once
#include "core/io/snapshot.hpp"
#include "core/system/system.hpp"

namespace demcheck {
// The current state of a run as a Snapshot (contacts are filled in by the caller's force pass).
Snapshot take_snapshot(const System& sys);
}  // namespace demcheck
