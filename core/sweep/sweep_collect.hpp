// SPDX-License-Identifier: MIT
// Collects a sweep's members into one analysis: each member's trajectory is analysed on its own
// (OUT/members/NAME/summary.json and fields.h5, as `demcheck analyze` writes them), then every
// member's cells are pooled into one c_mu fit with a bootstrap interval, the yield metrics and the
// collapse scatters across members, and mu_s from the dry members' bulk mu against I. Written to
// OUT/sweep.json; the keys are in docs/sweep.md.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/sweep/sweep_run.hpp"

namespace demcheck {

// Straight line mu = mu_s + slope I through the members' bulk (I, mu), least squares; NaN unless
// the members' I span at least a factor 2.
struct MuIFit {
  double mu_s = kFitNaN, slope = kFitNaN, mu_s_stderr = kFitNaN;  // stderr needs >= 3 members
  std::size_t n = 0;
};
MuIFit fit_mu_of_i(const std::vector<double>& i, const std::vector<double>& mu);

// Members that did not finish are listed with their status and left out of the pooled numbers.
nlohmann::json collect_sweep(const SweepSpec& spec, const std::vector<MemberRun>& runs, const std::string& out_dir,
                             const std::function<void(const std::string&)>& log);

}  // namespace demcheck
