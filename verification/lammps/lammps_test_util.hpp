// SPDX-License-Identifier: MIT
// Helpers of the LAMMPS suite: scratch folders, the lmp binary, scenes written inline.
#pragma once
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "core/scene/scene.hpp"

#include "core/lammps/compare.hpp"

#include "verification/support/scratch_dir.hpp"

namespace demcheck::testing_lammps {

constexpr const char* kLmp = "/usr/bin/lmp";
inline bool have_lmp() { return std::filesystem::exists(kLmp); }

using demcheck::test::ScratchDir;  // verification/support/scratch_dir.hpp

inline std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline Scene scene(const std::string& yaml) { return load_scene_text(yaml, "test.yaml"); }

// The report row whose quantity starts with `prefix` (a test failure when there is none).
inline const CrosscheckRow& find_row(const CrosscheckReport& r, const std::string& prefix) {
  for (const CrosscheckRow& row : r.rows)
    if (row.quantity.rfind(prefix, 0) == 0) return row;
  ADD_FAILURE() << "no row " << prefix << "\n" << r.table();
  static CrosscheckRow none;
  return none;
}

}  // namespace demcheck::testing_lammps
