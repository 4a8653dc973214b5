// SPDX-License-Identifier: MIT
#pragma once
#include <string>

namespace demcheck {
// `demcheck` with no arguments (and ci/demo): the CI-size sweep of the 2D dry shear over five
// shear rates, the same cell at four time steps, the analytic suite, its error against run time
// and the stability map, then the report in OUT (default reports/out/main). Members already run
// with the same provenance are reused, so a second call only re-analyses and re-renders.
int cmd_main_job(const std::string& out = "reports/out/main");
}  // namespace demcheck
