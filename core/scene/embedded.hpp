// SPDX-License-Identifier: MIT
// Scenes compiled into the binary (core/scene/embedded/*.yaml), so `demcheck` runs with no files.
#pragma once
#include <string>
#include <vector>

namespace demcheck {
struct EmbeddedScene {
  std::string name;  // file name without .yaml
  std::string text;  // the YAML text
};
const std::vector<EmbeddedScene>& embedded_scenes();
}  // namespace demcheck
