// SPDX-License-Identifier: MIT
// `demcheck report`, part 1: gather the inputs (sweep collections, the analytic suite, the
// error-against-run-time and stability-map JSON, Google Benchmark JSON) into one report_data.json
// (schema: reports/report_data.md). Part 2, the rendering, is core/report/render.hpp.
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace demcheck {

struct ReportInputs {
  std::string name = "report", title;
  std::vector<std::string> sweeps;        // sweep output folders (each with sweep.json): one regime each
  std::vector<std::string> dt_sweeps;     // sweeps over time.dt_over_tc: the bulk-mu work-precision diagrams
  std::string verify_json, work_precision_json, stability_map_json, benchmark_json;
};

// Reads the inputs (IoError naming the file when one is missing or not JSON) and assembles the
// report data; the paper's values come from physics.md §6.1. Without a work-precision or a
// stability-map file it computes both (about 5 s), so that every report states them.
nlohmann::json gather_report_data(const ReportInputs& in);

// One regime's block from a sweep.json (the members, pooled numbers, points and paper values).
nlohmann::json regime_block(const nlohmann::json& sweep);
// The bulk-mu work-precision block from a sweep over dt/t_c: each member's bulk mu against the
// smallest dt/t_c's, with the statistical error, the wall time and the fitted order.
nlohmann::json bulk_work_precision_block(const nlohmann::json& sweep);
// Provenance of the report: the build's, plus LAMMPS version, machine, seeds and threads.
nlohmann::json report_provenance(const std::vector<nlohmann::json>& sweeps);

}  // namespace demcheck
