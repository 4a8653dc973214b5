// SPDX-License-Identifier: MIT
#pragma once
#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "core/analysis/analyze.hpp"

namespace demcheck {

struct AnalyzeCommand {
  std::vector<std::string> inputs, contacts;
  std::string output = "analysis", axes = "z";
  bool exclude_fixed = false, no_progress = false;
  std::vector<double> drum;  // --drum CX CZ R
  AnalyzeOptions opt;
};

// Adds `demcheck analyze` and its options to `app`.
CLI::App* add_analyze_command(CLI::App& app, AnalyzeCommand& cmd);
// Runs it: writes DIR/fields.h5 and DIR/summary.json and prints the headline numbers.
int cmd_analyze(AnalyzeCommand& cmd);

}  // namespace demcheck
