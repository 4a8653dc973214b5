// SPDX-License-Identifier: MIT
#pragma once
#include <CLI/CLI.hpp>

#include <string>

#include <nlohmann/json.hpp>

#include "core/report/report_data.hpp"

namespace demcheck {

struct ReportCommand {
  ReportInputs in;
  std::string output = "reports/out";  // the report goes to OUTPUT/NAME/
};

// `demcheck report --name NAME [--sweep DIR]... [--dt-sweep DIR]... [--verify F] [--work-precision F]
//  [--stability-map F] [--benchmarks F]`.
CLI::App* add_report_command(CLI::App& app, ReportCommand& cmd);
int cmd_report(const ReportCommand& cmd);
// Gathers, renders, prints where the report is, its headline numbers and the checker's verdict;
// returns whether the check passed.
bool make_report(const ReportCommand& cmd);
// The headline lines: c_mu with its interval and mu_s per regime, the analytic suite's verdict
// and its restitution errors.
std::string report_headline(const nlohmann::json& data);

}  // namespace demcheck
