// SPDX-License-Identifier: MIT
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/verify/stability_map.hpp"

namespace demcheck {
int cmd_verify(const std::string& filter, const std::string& json_path, bool list_only);
// The error-against-run-time table for both laws and both schemes, beside LAMMPS's figures.
int cmd_work_precision(const std::string& json_path);

// The default stability-map grid: dt/t_c from well inside to past the undamped Verlet limit
// (dt omega = 2, dt/t_c ~ 0.64), stiffness over four decades, low to high restitution.
inline const std::vector<double> kStabilityMapDt = {0.005, 0.01, 0.02, 0.05, 0.1, 0.2, 0.35, 0.6};
inline const std::vector<double> kStabilityMapStiffness = {1e3, 1e5, 1e7};
inline const std::vector<double> kStabilityMapRestitution = {0.1, 0.5, 0.9};
nlohmann::json stability_map_json(const StabilityMap& m);
// The map as a table (and JSON): each cell from a real impact and a real sheared pack.
int cmd_stability_map(const std::string& json_path);
}  // namespace demcheck
