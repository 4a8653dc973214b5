// SPDX-License-Identifier: MIT
// `demcheck report`, part 2: write report_data.json into the report folder and run the renderer
// (reports/render_report.py, compiled into the binary and written out beside the data) with
// Debian's /usr/bin/python3 (matplotlib), or $DEMCHECK_PYTHON. It writes report.html (self-
// contained), report.md and plots/*.png.
#pragma once
#include <string>

#include <nlohmann/json.hpp>

namespace demcheck {

struct RenderResult {
  std::string dir, html, markdown;
  double wall_seconds = 0;
};

// IoError when the renderer cannot run or fails (its output is in DIR/render.log).
RenderResult render_report(const nlohmann::json& data, const std::string& dir);

}  // namespace demcheck
