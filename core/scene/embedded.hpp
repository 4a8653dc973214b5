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
// The text of the embedded scene `name`, "" when there is none.
inline std::string embedded_scene_text(const std::string& name) {
  for (const EmbeddedScene& e : embedded_scenes())
    if (e.name == name) return e.text;
  return "";
}
}  // namespace demcheck
