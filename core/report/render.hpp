// SPDX-License-Identifier: MIT
// `demcheck report`, part 2: write report_data.json into the report folder and run the renderer
// (reports/render_report.py, compiled into the binary and written out beside the data) with
// Debian's /usr/bin/python3 (matplotlib), or $DEMCHECK_PYTHON. It writes report.html (self-
// contained), report.md and plots/*.png, then checks the result with reports/check_report.py.
#pragma once
#include <string>

#include <nlohmann/json.hpp>

namespace demcheck {

struct RenderResult {
  std::string dir, html, markdown;
  double wall_seconds = 0;
  // reports/check_report.py on the result (every plot a non-blank PNG, every numeric cell a
  // number): its verdict and its output's last line (the problems are in DIR/check.log).
  bool check_passed = false;
  std::string check_summary;
};

// IoError when the renderer cannot run or fails (its output is in DIR/render.log).
RenderResult render_report(const nlohmann::json& data, const std::string& dir);

}  // namespace demcheck
