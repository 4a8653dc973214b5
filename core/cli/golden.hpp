// SPDX-License-Identifier: MIT
#pragma once
#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace demcheck {

struct GoldenCommand {
  CLI::App *list = nullptr, *check = nullptr, *regen = nullptr;
  std::vector<std::string> regimes;
  std::string size = "ci", root, work = "out/golden", json;
};

// `demcheck golden list | check [REGIME...] | regen REGIME`.
CLI::App* add_golden_command(CLI::App& app, GoldenCommand& cmd);
int cmd_golden(GoldenCommand& cmd);

}  // namespace demcheck
