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

namespace demcheck::testing_lammps {

constexpr const char* kLmp = "/usr/bin/lmp";
inline bool have_lmp() { return std::filesystem::exists(kLmp); }

// A fresh folder under ::testing::TempDir(), removed when the test ends (kept when it fails).
class ScratchDir {
 public:
  ScratchDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::path(::testing::TempDir()) /
            ("demcheck_lammps_" + std::string(info->test_suite_name()) + "_" + info->name() + "_" +
             std::to_string(::getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() {
    if (::testing::Test::HasFailure()) return;  // keep the evidence
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  std::string str() const { return path_.string(); }
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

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
