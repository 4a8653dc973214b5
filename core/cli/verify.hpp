// SPDX-License-Identifier: MIT
#pragma once
#include <string>

namespace demcheck {
int cmd_verify(const std::string& filter, const std::string& json_path, bool list_only);
// The error-against-run-time table for both laws and both schemes, beside LAMMPS's figures.
int cmd_work_precision(const std::string& json_path);

// The map as a table (and JSON): each cell from a real impact and a real sheared pack.
int cmd_stability_map(const std::string& json_path);
}  // namespace demcheck
