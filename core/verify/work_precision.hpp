// SPDX-License-Identifier: MIT
// Error against run time (verification.md §6): a binary head-on impact at t_c/dt = 10 ... 500 for
// the linear and the Hertz law, in the Consistent and the LAMMPS-compatible scheme, with the
// restitution and contact-duration errors, the wall time and the observed order.
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/system/system.hpp"

namespace demcheck {

struct WorkPrecisionPoint {
  double steps_per_contact = 0;  // t_c / dt
  double e = 0, e_error = 0;     // |e_measured - e_reference|
  double tc_error = 0;           // |t_c measured - reference| / reference
  double wall_seconds = 0;       // min over repeats of one impact
  double order_e = 0, order_tc = 0;  // observed order from the previous point (0 for the first)
};

struct WorkPrecisionSeries {
  std::string law;     // linear | hertz
  std::string scheme;  // consistent | lammps
  double e_nominal = 0, e_reference = 0, tc_reference = 0;
  std::string reference;  // how the reference values were obtained
  std::vector<WorkPrecisionPoint> points;
};

WorkPrecisionSeries work_precision(const std::string& law, ContactScheme scheme, double e,
                                   const std::vector<double>& steps_per_contact, int repeats = 3);

// The t_c/dt of `demcheck verify --work-precision` and of every report.
inline const std::vector<double> kWorkPrecisionSteps = {10, 20, 50, 100, 200, 500};
void to_json(nlohmann::json& j, const WorkPrecisionSeries& s);

}  // namespace demcheck
