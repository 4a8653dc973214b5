// SPDX-License-Identifier: MIT
// Inputs compiled into the binary, so `demcheck` runs with no files: the scenes of
// core/scene/embedded/*.yaml, the golden regimes' CI scenes (golden_<regime>_ci) and the sweeps of
// core/sweep/embedded/*.yaml, and the report renderer (core/CMakeLists.txt generates the lists).
#pragma once
#include <string>
#include <vector>

namespace demcheck {
struct EmbeddedScene {
  std::string name;  // file name without .yaml
  std::string text;  // the YAML text
};
const std::vector<EmbeddedScene>& embedded_scenes();
const std::vector<EmbeddedScene>& embedded_sweeps();
// reports/*.py, by file name (render_report.py, ...): the report renderer `demcheck report` runs.
const std::vector<EmbeddedScene>& embedded_report_scripts();
// The text of the embedded scene `name`, "" when there is none.
inline std::string embedded_scene_text(const std::string& name) {
  for (const EmbeddedScene& e : embedded_scenes())
    if (e.name == name) return e.text;
  return "";
}
}  // namespace demcheck
