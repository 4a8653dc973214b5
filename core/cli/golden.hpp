// SPDX-License-Identifier: MIT
#pragma once
#include <CLI/CLI.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace demcheck {

struct GoldenCommand {
  CLI::App *list = nullptr, *check = nullptr, *regen = nullptr;
  std::vector<std::string> regimes;
  std::string size = "ci", root, work = "out/golden", json;
  std::optional<std::uint64_t> seed;  // check: another sample than the size's first seed
  bool keep_runs = false;             // keep each run's H5MD file in `work`
};

// `demcheck golden list | check [REGIME...] | regen REGIME`.
CLI::App* add_golden_command(CLI::App& app, GoldenCommand& cmd);
int cmd_golden(GoldenCommand& cmd);

}  // namespace demcheck
