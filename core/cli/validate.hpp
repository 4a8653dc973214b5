// SPDX-License-Identifier: MIT
#pragma once
#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "core/analysis/analyze.hpp"

namespace demcheck {

struct ValidateCommand {
  std::string regime, size = "ci", root, output = "validation", junit;
  std::vector<std::string> inputs, contacts;
  double t_from = std::numeric_limits<double>::quiet_NaN();
  int dimension = 0;
  bool plane_xy = false;
  double le_shear_rate = std::numeric_limits<double>::quiet_NaN();
  double max_scatter = std::numeric_limits<double>::quiet_NaN();  // NaN: the regime's
};

// `demcheck validate REGIME INPUT...`: an external code's run against the regime's golden data and
// the paper's scaling. Exit 0 pass, 1 fail, 2 bad input.
CLI::App* add_validate_command(CLI::App& app, ValidateCommand& cmd);
int cmd_validate(ValidateCommand& cmd);

}  // namespace demcheck
