// SPDX-License-Identifier: MIT
// A sweep file: a family of scenes made from one base scene by overriding keys, and the analysis
// that collects them. `demcheck sweep SWEEP.yaml` runs it (core/sweep/sweep_run.hpp).
//
//   sweep: dry-shear-rates            # name
//   label: 2D dry shear               # optional, for reports
//   scene: scene_ci.yaml              # base scene: a path relative to this file, embedded:NAME,
//                                     # or the scene itself as a map
//   vary:                             # the cartesian product of these keys' values ...
//     drive.mean_shear_rate: [0.05, 0.1]
//   members:                          # ... and/or members given one by one
//     - {name: slow, set: {drive.mean_shear_rate: 0.01, time.duration: 800}, analysis: {from: 100}}
//   seeds: [11, 12]                   # optional: every member once per particles.seed
//   analysis: {from: 50, axes: z, width: 1, blocks: 10, resamples: 200}
//   jobs: 2                           # parallel processes (default: the machine's cores)
//
// Keys are dotted paths into the scene ("walls.1.pressure": a number indexes a list); a key the
// scene does not know is refused when the member's scene is loaded, naming the member.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "core/analysis/analyze.hpp"

namespace demcheck {

struct SweepMember {
  std::string name;                                     // also its folder under the sweep's output
  std::vector<std::pair<std::string, YAML::Node>> set;  // dotted scene key -> value, in order
  AnalyzeOptions analysis;                              // the sweep's, with the member's overrides
};

struct SweepSpec {
  std::string name;
  std::string label;         // for reports (default: the name)
  std::string source;        // the sweep file's path, or embedded:NAME
  std::string base_name;     // where the base scene came from, for messages
  YAML::Node base;           // the base scene
  std::vector<SweepMember> members;
  AnalyzeOptions analysis;
  int jobs = 0;              // 0: the machine's cores
};

// InputError (file:line:col) on a bad sweep file; the members' scenes are checked by
// `member_scene_text` + load_scene_text, not here.
SweepSpec load_sweep_file(const std::string& path);
SweepSpec load_sweep_text(const std::string& text, const std::string& name, const std::string& dir = ".");
// `path` or embedded:NAME (core/sweep/embedded/NAME.yaml).
SweepSpec load_sweep(const std::string& path_or_embedded);

// The member's scene: the base with the overrides applied, as YAML text.
std::string member_scene_text(const SweepSpec& spec, const SweepMember& m);

}  // namespace demcheck
