// SPDX-License-Identifier: MIT
// Provenance recorded in every output: version, git revision, compiler and flags, host, threads.
#pragma once
#include <map>
#include <string>

namespace demcheck {
std::map<std::string, std::string> provenance();
// The current time in UTC as ISO 8601, to the second ("2026-12-22T08:06:25Z"): when an output was made.
std::string utc_now_iso();
}  // namespace demcheck
