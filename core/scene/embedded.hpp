// SPDX-License-Identifier: MIT
// Inputs compiled into the binary, so `demcheck` runs with no files: the scenes of
// core/scene/embedded/*.yaml, the golden regimes' CI scenes (golden_<regime>_ci) and the sweeps of
// core/sweep/embedded/*.yaml, and the report renderer (core/CMakeLists.txt generates the lists).
#pragma once
#include <string>
#include <vector>

#include "core/util/input_error.hpp"

namespace demcheck {
struct EmbeddedScene {
  std::string name;  // file name without .yaml
  std::string text;  // the YAML text
};
const std::vector<EmbeddedScene>& embedded_scenes();
const std::vector<EmbeddedScene>& embedded_sweeps();
// reports/*.py, by file name (render_report.py, ...): the report renderer `demcheck report` runs.
const std::vector<EmbeddedScene>& embedded_report_scripts();
// The text of entry `name` of `list` (embedded_scenes() or embedded_sweeps()); InputError
// "embedded:NAME: no embedded WHAT of that name (known: ...)" when there is none.
inline const std::string& embedded_text(const std::vector<EmbeddedScene>& list, const std::string& name,
                                        const std::string& what) {
  std::string known;
  for (const EmbeddedScene& e : list) {
    if (e.name == name) return e.text;
    known += (known.empty() ? "" : ", ") + e.name;
  }
  throw InputError("embedded:" + name, 0, 0, "", "no embedded " + what + " of that name (known: " + known + ")");
}
// The text of the embedded scene `name`, "" when there is none.
inline std::string embedded_scene_text(const std::string& name) {
  for (const EmbeddedScene& e : embedded_scenes())
    if (e.name == name) return e.text;
  return "";
}
}  // namespace demcheck
