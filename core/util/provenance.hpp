// SPDX-License-Identifier: MIT
// Provenance recorded in every output: version, git revision, compiler and flags, host, threads.
#pragma once
#include <map>
#include <string>

namespace demcheck {
std::map<std::string, std::string> provenance();
}  // namespace demcheck
