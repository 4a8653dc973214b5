// SPDX-License-Identifier: MIT
// `demcheck sweep`: run a family of scenes as parallel processes, skip the members already done
// with the same provenance, and collect them into one analysis (OUT/sweep.json).
#include "core/cli/sweep.hpp"

#include <fmt/format.h>

#include "core/sweep/sweep_collect.hpp"
#include "core/sweep/sweep_mpi.hpp"
#include "core/sweep/sweep_run.hpp"
#include "core/sweep/sweep_spec.hpp"

namespace demcheck {

CLI::App* add_sweep_command(CLI::App& app, SweepCommand& cmd) {
  auto* s = app.add_subcommand("sweep", "run a family of scenes in parallel and collect them into one analysis");
  s->add_option("sweep", cmd.sweep, "sweep YAML file, or embedded:NAME")->required();
  s->add_option("-o,--output", cmd.output, "output folder (default: out/sweep/<sweep name>)");
  s->add_option("-j,--jobs", cmd.jobs, "parallel processes (default: the file's jobs, else all cores)")
      ->check(CLI::PositiveNumber);
  s->add_flag("--force", cmd.force, "rerun members already done");
  s->add_flag("--list", cmd.list, "list the members and their keys without running them");
  return s;
}

int run_and_collect_sweep(const SweepCommand& cmd, nlohmann::json* collected) {
  const SweepSpec spec = load_sweep(cmd.sweep);
  if (cmd.list) {
    for (const SweepMember& m : spec.members) {
      std::string keys;
      for (const auto& [k, v] : m.set) {
        YAML::Emitter e;  // flow style, so that a map value ({law: none}) prints on the line
        e << YAML::Flow << v;
        keys += fmt::format("{}{} = {}", keys.empty() ? "" : ", ", k, e.c_str());
      }
      fmt::print("{:<32} {}\n", m.name, keys);
    }
    return 0;
  }
  SweepRunOptions o;
  o.out_dir = cmd.output.empty() ? "out/sweep/" + spec.name : cmd.output;
  o.jobs = cmd.jobs;
  o.force = cmd.force;
  o.log = [](const std::string& line) { fmt::print("sweep: {}\n", line); };
  std::vector<MemberRun> runs;
  if (sweep_mpi_launched()) {
    // Under mpirun: rank 0 hands the members out and collects; the other ranks only run members.
    MpiSweepResult m = run_sweep_mpi(spec, o);
    if (m.rank != 0) return 0;
    fmt::print("sweep {}: {} members of {}, into {}, over {} MPI ranks\n", spec.name, spec.members.size(),
               spec.base_name, o.out_dir, m.size);
    runs = std::move(m.runs);
  } else {
    fmt::print("sweep {}: {} members of {}, into {}\n", spec.name, spec.members.size(), spec.base_name, o.out_dir);
    runs = run_sweep(spec, o);
  }
  const nlohmann::json j = collect_sweep(spec, runs, o.out_dir, o.log);
  if (collected) *collected = j;
  const nlohmann::json& p = j["pooled"];
  auto show = [](const nlohmann::json& v) { return v.is_number() ? fmt::format("{:.4f}", v.get<double>()) : std::string("n/a"); };
  if (p.value("members_analysed", 0) > 0) {
    const auto& ci = p["c_mu_ci95"];
    const std::string mu_s =
        p["mu_s"].is_number()
            ? fmt::format("mu_s = {} +- {} (bulk mu = mu_s + b I over the dry members)", show(p["mu_s"]), show(p["mu_s_stderr"]))
            : fmt::format("mu_s not determined ({})", p["mu_s_note"].is_string() ? p["mu_s_note"].get<std::string>() : "no fit");
    fmt::print("pooled over {} members: c_mu = {} (95% interval [{}, {}]), {} closed cells; {}\n",
               p["members_analysed"].get<int>(), show(p["c_mu"]), show(ci[0]), show(ci[1]), p.value("n_closed", 0), mu_s);
  }
  fmt::print("wrote {}/sweep.json\n", o.out_dir);
  bool interrupted = false, failed = false;
  for (const MemberRun& r : runs) {
    interrupted = interrupted || r.status == MemberRun::Status::Interrupted;
    failed = failed || r.status == MemberRun::Status::Failed;
  }
  if (failed) fmt::print("some members failed: their run.log says why; rerun the sweep to retry only those\n");
  if (interrupted) fmt::print("interrupted: rerun the same command to run the members not done\n");
  return interrupted ? 130 : failed ? 1 : 0;
}

int cmd_sweep(const SweepCommand& cmd) { return run_and_collect_sweep(cmd, nullptr); }

}  // namespace demcheck
