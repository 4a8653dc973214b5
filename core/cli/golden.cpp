// SPDX-License-Identifier: MIT
// `demcheck golden`: list the regimes under golden/, check a CI-size rerun against the reference
// data, or regenerate the reference (offline for the paper size).
#include "core/cli/golden.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <iostream>

#include <nlohmann/json.hpp>

#include "core/util/atomic_file.hpp"
#include "core/util/provenance.hpp"
#include "core/verify/golden.hpp"

namespace demcheck {
namespace {

// golden/ of the source tree the binary was built from, unless --root says otherwise.
std::string default_root() {
#ifdef DEMCHECK_GOLDEN_DIR
  if (std::filesystem::exists(DEMCHECK_GOLDEN_DIR)) return DEMCHECK_GOLDEN_DIR;
#endif
  return "golden";
}

std::vector<std::string> all_regimes(const std::string& root) {
  std::vector<std::string> out;
  if (!std::filesystem::is_directory(root)) return out;
  for (const auto& e : std::filesystem::directory_iterator(root))
    if (std::filesystem::exists(e.path() / "golden.yaml")) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

void say(const std::string& line) { fmt::print("{}\n", line); }

}  // namespace

CLI::App* add_golden_command(CLI::App& app, GoldenCommand& c) {
  auto* g = app.add_subcommand("golden", "golden datasets per regime: list, check against the reference, regenerate");
  g->require_subcommand(1);
  g->add_option("--root", c.root, "folder holding the regimes (default: the source tree's golden/)");
  g->add_option("--work", c.work, "where the runs' H5MD files go while they are analysed")->capture_default_str();
  g->add_flag("--keep-runs", c.keep_runs, "keep each run's H5MD file in --work (by default removed once analysed)");
  c.list = g->add_subcommand("list", "the regimes and their sizes");
  c.check = g->add_subcommand("check", "rerun each regime's size and compare with reference.json (exit 1 on a miss)");
  c.check->add_option("regimes", c.regimes, "regimes (default: all)");
  c.check->add_option("--size", c.size, "ci or paper")->capture_default_str()->check(CLI::IsMember({"ci", "paper"}));
  c.check->add_option("--json", c.json, "also write the comparison as JSON");
  c.check->add_option("--seed", c.seed,
                      "start from this seed instead of the size's first (a size checking k seeds runs k from here): "
                      "another sample, which the tolerances are made for");
  c.regen = g->add_subcommand("regen", "rerun every seed of a size and rewrite reference.json");
  c.regen->add_option("regimes", c.regimes, "regimes")->required();
  c.regen->add_option("--size", c.size, "ci or paper")->capture_default_str()->check(CLI::IsMember({"ci", "paper"}));
  for (CLI::App* sub : {c.list, c.check, c.regen}) sub->fallthrough();  // --root/--work after the verb too
  return g;
}

int cmd_golden(GoldenCommand& c) {
  const std::string root = c.root.empty() ? default_root() : c.root;
  if (*c.list) {
    for (const std::string& r : all_regimes(root)) {
      const GoldenRegime g = load_golden(root + "/" + r);
      std::string sizes;
      for (const auto& [k, s] : g.sizes) sizes += fmt::format(" {}: {} ({} seeds, check runs {})", k, s.scene, s.seeds.size(), s.check);
      fmt::print("{}:{}\n  {}\n", r, sizes, g.description);
    }
    return 0;
  }
  std::vector<std::string> regimes = c.regimes.empty() ? all_regimes(root) : c.regimes;
  if (regimes.empty()) throw std::invalid_argument("no regimes under " + root);
  if (*c.regen) {
    for (const std::string& r : regimes) regen_golden(load_golden(root + "/" + r), c.size, c.work, say, c.keep_runs);
    return 0;
  }
  bool all = true;
  nlohmann::json out = nlohmann::json::array();
  for (const std::string& r : regimes) {
    const GoldenCheck k = check_golden(load_golden(root + "/" + r), c.size, c.work, say, c.seed, c.keep_runs);
    fmt::print("{:<12} {:>14} {:>14} {:>11} {:>11} {:>7}\n", "metric", "reference", "measured", "difference",
               "tolerance", "verdict");
    nlohmann::json rows = nlohmann::json::array();
    for (const GoldenRow& row : k.rows) {
      fmt::print("{:<12} {:>14.6g} {:>14.6g} {:>11.3g} {:>11.3g} {:>7}\n", row.metric, row.reference, row.measured,
                 row.measured - row.reference, row.tolerance, row.pass ? "pass" : "FAIL");
      rows.push_back({{"metric", row.metric}, {"reference", row.reference}, {"measured", row.measured},
                      {"tolerance", row.tolerance}, {"pass", row.pass}, {"reason", row.reason}});
    }
    fmt::print("{} ({}): {} in {:.1f} s of run time, {} {}\n\n", k.regime, k.size, k.pass() ? "PASS" : "FAIL",
               k.run_seconds, k.seeds.size() > 1 ? "the mean of seeds" : "seed", fmt::join(k.seeds, ", "));
    out.push_back({{"regime", k.regime}, {"size", k.size}, {"pass", k.pass()}, {"run_seconds", k.run_seconds},
                   {"seeds", k.seeds}, {"rows", rows}});
    all = all && k.pass();
  }
  if (!c.json.empty()) write_file_atomically(c.json, nlohmann::json{{"golden", out}, {"provenance", provenance()}}.dump(2) + "\n");
  return all ? 0 : 1;
}

}  // namespace demcheck
