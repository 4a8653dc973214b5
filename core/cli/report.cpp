// SPDX-License-Identifier: MIT
// `demcheck report`: analysis outputs, verification results and benchmark JSON -> a self-contained
// HTML report and a Markdown summary in reports/out/<name>/.
#include "core/cli/report.hpp"

#include <fmt/format.h>

#include "core/report/render.hpp"

namespace demcheck {
namespace {
std::string show(const nlohmann::json& v, const char* f = "{:.4f}") {
  return v.is_number() ? fmt::format(fmt::runtime(f), v.get<double>()) : std::string("n/a");
}
}  // namespace

CLI::App* add_report_command(CLI::App& app, ReportCommand& cmd) {
  auto* r = app.add_subcommand("report", "turn sweeps, verification and benchmark JSON into an HTML + Markdown report");
  r->add_option("--name", cmd.in.name, "report name: the folder under the output (default: report)");
  r->add_option("--title", cmd.in.title, "title line");
  r->add_option("-o,--output", cmd.output, "where report folders go (default: reports/out)");
  r->add_option("--sweep", cmd.in.sweeps, "a `demcheck sweep` output folder: one regime (repeatable)");
  r->add_option("--dt-sweep", cmd.in.dt_sweeps, "a sweep over time.dt_over_tc: bulk mu against run time (repeatable)");
  r->add_option("--verify", cmd.in.verify_json, "demcheck verify --json output");
  r->add_option("--work-precision", cmd.in.work_precision_json,
                "demcheck verify --work-precision --json output (default: computed, ~1 s)");
  r->add_option("--stability-map", cmd.in.stability_map_json,
                "demcheck verify --stability-map --json output (default: computed, ~4 s)");
  r->add_option("--benchmarks", cmd.in.benchmark_json, "Google Benchmark JSON (demcheck_bench --benchmark_format=json)");
  return r;
}

std::string report_headline(const nlohmann::json& d) {
  std::string out;
  for (const auto& r : d.value("regimes", nlohmann::json::array())) {
    const auto& ci = r["c_mu_ci95"];
    const std::string mu_s =
        r["mu_s"].is_number()
            ? fmt::format("mu_s = {} +- {} (paper {})", show(r["mu_s"]), show(r["mu_s_stderr"]), show(r["paper"]["mu_s"], "{:.3f}"))
            : fmt::format("mu_s not determined ({})",
                          r["mu_s_note"].is_string() ? r["mu_s_note"].get<std::string>() : std::string("no fit"));
    out += fmt::format("  {}: c_mu = {} (95% interval [{}, {}], {} closed cells); {}; mu_s* = {}\n",
                       r.value("label", r.value("name", "")), show(r["c_mu"]), show(ci[0]), show(ci[1]),
                       r.value("n_closed", 0), mu_s, show(r["mu_s_star"]));
  }
  if (d.contains("analytic")) {
    int pass = 0, fail = 0;
    std::string e_errors;
    for (const auto& c : d["analytic"]["checks"]) {
      (c.value("pass", false) ? pass : fail) += 1;
      const std::string name = c.value("check", "");
      if (name.rfind("linear e = ", 0) == 0)
        e_errors += fmt::format("{}{} {}", e_errors.empty() ? "" : ", ", name.substr(7), show(c["error"], "{:.2g}"));
    }
    out += fmt::format("  analytic suite: {} passed, {} failed; restitution errors at t_c/dt = 100: {}\n", pass, fail,
                       e_errors.empty() ? "n/a" : e_errors);
  }
  for (const auto& b : d.value("bulk_work_precision", nlohmann::json::array())) {
    std::string pts;
    for (const auto& p : b["points"])
      if (!p.value("reference", false))
        pts += fmt::format("{}dt/t_c {}: {}", pts.empty() ? "" : ", ", show(p["dt_over_tc"], "{:g}"), show(p["error"], "{:.2g}"));
    out += fmt::format("  bulk mu against dt/t_c (reference {}): {}; order {}\n", show(b["reference_dt_over_tc"], "{:g}"),
                       pts, show(b["order"], "{:.2f}"));
  }
  if (d.contains("stability_map")) {
    int st = 0, in = 0, un = 0;
    for (const auto& c : d["stability_map"]["cells"]) {
      const std::string s = c.value("status", "");
      (s == "stable" ? st : s == "inaccurate" ? in : un) += 1;
    }
    out += fmt::format("  stability map: {} stable, {} inaccurate, {} unstable cells\n", st, in, un);
  }
  return out;
}

bool make_report(const ReportCommand& cmd) {
  const nlohmann::json data = gather_report_data(cmd.in);
  const RenderResult r = render_report(data, cmd.output + "/" + cmd.in.name);
  fmt::print("report: {} (and {}), rendered in {:.1f} s\n{}", r.html, r.markdown, r.wall_seconds, report_headline(data));
  fmt::print("report check: {}{}\n", r.check_summary,
             r.check_passed ? "" : fmt::format(" (the problems: {}/check.log)", r.dir));
  return r.check_passed;
}

int cmd_report(const ReportCommand& cmd) { return make_report(cmd) ? 0 : 1; }

}  // namespace demcheck
