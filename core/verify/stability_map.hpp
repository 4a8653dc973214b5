// SPDX-License-Identifier: MIT
// The stability map (issue "Reports", verification.md §5): a grid over dt/t_c, contact stiffness
// and restitution, each cell classified from two real runs of the core:
//   * accuracy: a binary head-on impact (linear law) at that dt/t_c, k and e; the relative errors
//     of e and t_c against the closed forms (no clipping);
//   * stability: a sheared 2D pack of 300 frictional disks (Lees-Edwards, gdot = 0.5 in units of
//     d and rho_p) stepped 4000 times at that dt. Its time step is set after the set-up, so the run
//     goes past the guard that `demcheck run` applies (dt * omega_max <= 0.5) and shows what the
//     guard protects against.
// A cell is `unstable` when the pack blows up (non-finite state, overlaps past 20 % of a radius,
// speeds past 100x the largest initial speed: check_stability) or the impact does not separate;
// `inaccurate` when it runs but an impact error is above the tolerance; else `stable`.
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace demcheck {

struct StabilityCell {
  double dt_over_tc = 0, stiffness = 0, restitution = 0;
  std::string status;            // stable | inaccurate | unstable
  double e_error = 0, tc_error = 0;  // relative, of the impact (NaN when it did not separate)
  double error = 0;              // max of the two: what the tolerance is compared with
  double dt_omega = 0;           // dt * sqrt(k / m_eff) of the pair: the guard's number
  long pack_steps = 0;           // steps the pack ran before it stopped (4000: the whole run)
  double wall_seconds = 0;
  std::string detail;            // why, in words
};

struct StabilityMap {
  std::vector<double> dt_over_tc, stiffness, restitution;
  double tolerance = 0.01;
  std::vector<StabilityCell> cells;
};

StabilityMap stability_map(const std::vector<double>& dt_over_tc, const std::vector<double>& stiffness,
                           const std::vector<double>& restitution, double tolerance = 0.01);
StabilityCell stability_cell(double dt_over_tc, double stiffness, double restitution, double tolerance);

// The default grid (`demcheck verify --stability-map` and every report): dt/t_c from well inside
// to past the undamped Verlet limit (dt omega = 2, dt/t_c ~ 0.64), stiffness over four decades,
// low to high restitution.
inline const std::vector<double> kStabilityMapDt = {0.005, 0.01, 0.02, 0.05, 0.1, 0.2, 0.35, 0.6};
inline const std::vector<double> kStabilityMapStiffness = {1e3, 1e5, 1e7};
inline const std::vector<double> kStabilityMapRestitution = {0.1, 0.5, 0.9};
// The map as report_data.json's stability_map block.
nlohmann::json stability_map_json(const StabilityMap& m);

}  // namespace demcheck
