// SPDX-License-Identifier: MIT
// `demcheck crosscheck lammps SCENE.yaml [-o DIR] [--steps N]`: the reference core and LAMMPS on the
// same scene, compared at particle and bulk level (core/lammps/compare.hpp). Exit codes: 0 all rows
// pass, 1 a row fails (or LAMMPS or the core stopped), 2 bad input or a refused translation.
#pragma once
#include <CLI/CLI.hpp>

#include <string>

#include "core/lammps/compare.hpp"

namespace demcheck {

struct CrosscheckCommand {
  std::string peer = "lammps";
  std::string scene;
  CrosscheckOptions opt;
  bool translate_only = false;  // write DIR/lammps/{in.lammps,data.lammps,masses.txt} and stop
  std::string resume;           // with translate_only: translate this checkpoint's state instead
};

// Adds `demcheck crosscheck` and its options to `app`.
CLI::App* add_crosscheck_command(CLI::App& app, CrosscheckCommand& cmd);
// Runs it: prints the side-by-side table, writes DIR/crosscheck.json.
int cmd_crosscheck(CrosscheckCommand& cmd);

}  // namespace demcheck
