// SPDX-License-Identifier: MIT
#pragma once
#include <CLI/CLI.hpp>

#include <string>

#include <nlohmann/json.hpp>

namespace demcheck {

struct SweepCommand {
  std::string sweep, output;
  int jobs = 0;
  bool force = false, list = false;
};

// `demcheck sweep SWEEP.yaml [-o DIR] [-j N] [--force] [--list]`.
CLI::App* add_sweep_command(CLI::App& app, SweepCommand& cmd);
int cmd_sweep(const SweepCommand& cmd);
// Runs and collects; `collected` gets sweep.json's content. Exit code as cmd_sweep.
int run_and_collect_sweep(const SweepCommand& cmd, nlohmann::json* collected);

}  // namespace demcheck
