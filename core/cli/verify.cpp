// SPDX-License-Identifier: MIT
// `demcheck verify`: the analytic suite as a table; exit 0 only if every check passes.
#include "core/cli/verify.hpp"

#include <fmt/format.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "core/util/atomic_file.hpp"
#include "core/util/provenance.hpp"
#include "core/verify/analytic_suite.hpp"

namespace demcheck {

int cmd_verify(const std::string& filter, const std::string& json_path, bool list_only) {
  nlohmann::json j;
  j["provenance"] = provenance();
  j["checks"] = nlohmann::json::array();
  int failed = 0, total = 0;
  fmt::print("{:<52} {:>14} {:>14} {:>10} {:>9} {:>7}\n", "check", "expected", "measured", "error", "tolerance", "verdict");
  for (const AnalyticCase& c : analytic_cases()) {
    if (!filter.empty() && c.name.find(filter) == std::string::npos) continue;
    if (list_only) {
      fmt::print("{:<24} {}\n", c.name, c.what);
      continue;
    }
    for (const AnalyticCheck& k : c.run()) {
      ++total;
      const bool ok = k.pass();
      failed += !ok;
      fmt::print("{:<52} {:>14.8g} {:>14.8g} {:>10.3g} {:>9.3g}{} {:>7}\n", k.name, k.expected, k.measured, k.error(),
                 k.tolerance, k.relative ? "r" : " ", ok ? "pass" : "FAIL");
      j["checks"].push_back({{"case", c.name}, {"check", k.name}, {"expected", k.expected}, {"measured", k.measured},
                             {"error", k.error()}, {"tolerance", k.tolerance}, {"relative", k.relative},
                             {"why", k.why}, {"wall_seconds", k.wall_seconds}, {"pass", ok}});
    }
  }
  if (list_only) return 0;
  fmt::print("(r: relative error)\n{} passed, {} failed\n", total - failed, failed);
  if (!json_path.empty()) write_file_atomically(json_path, j.dump(2) + "\n");
  return failed == 0 ? 0 : 1;
}

}  // namespace demcheck
