// SPDX-License-Identifier: MIT
// `demcheck validate`: a run exported as LAMMPS dumps validates against its regime (exit 0, a
// JUnit file with no failure), the same run with its contact forces scaled by 1/4 (a dump written
// in the wrong stress units) fails naming the pressure, and bad input exits 2.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "core/io/h5md_reader.hpp"
#include "core/io/lammps_local.hpp"
#include "core/verify/golden.hpp"
#include "verification/golden/tiny_regime.hpp"

using namespace demcheck;
namespace fs = std::filesystem;

namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

int run(const std::string& args, const std::string& log) {
  return WEXITSTATUS(std::system((std::string(DEMCHECK_BINARY) + " " + args + " > " + log + " 2>&1").c_str()));
}

}  // namespace

TEST(Validate, LammpsExportPassesAndWrongUnitsFail) {
  const fs::path root = fs::path(::testing::TempDir()) / "validate_root";
  // 60 grains for 5 time units scatter by about 0.25 about the law; the regime says so.
  const fs::path dir = test::tiny_regime(root, "law_max_scatter: 0.5\n");
  const std::string work = (root / "work").string();
  regen_golden(load_golden(dir.string()), "ci", work, nullptr, /*keep_runs=*/true);  // the test reads a run

  // The seed-5 run as another code would deliver it: LAMMPS dump custom + dump local.
  std::vector<Snapshot> frames = read_h5md(work + "/tiny-ci-seed5.h5");
  ASSERT_GT(frames.size(), 10u);
  const std::string atoms = (root / "run.lammpstrj").string(), local = (root / "run.local").string();
  export_lammps(frames, atoms, local);
  const std::string out = (root / "out").string(), log = (root / "log.txt").string();
  const std::string common = "validate tiny --root " + root.string() + " --dimension 2 -o " + out;
  EXPECT_EQ(run(common + " " + atoms + " --contacts " + local + " --junit " + out + "/junit.xml", log), 0) << slurp(log);
  EXPECT_NE(slurp(out + "/junit.xml").find("failures=\"0\""), std::string::npos) << slurp(out + "/junit.xml");

  for (auto& s : frames)
    for (auto& c : s.contacts) c.force *= 0.25;
  export_lammps(frames, atoms, local);
  EXPECT_EQ(run(common + " " + atoms + " --contacts " + local + " --junit " + out + "/junit.xml", log), 1) << slurp(log);
  const std::string junit = slurp(out + "/junit.xml");
  // Forces a quarter of the regime's: the contact fit sees it directly (measured 0.25, tolerance 0.05).
  // The golden pzz_mean cannot at this size: 60 grains' frames scatter P_zz by 12 % from seed to seed,
  // so its prediction interval (1.04 about 1.23) holds the 0.3 a quarter of the forces give.
  EXPECT_NE(junit.find("name=\"contact_stiffness_ratio\"><failure message=\"contact_stiffness_ratio: measured 0.24"),
            std::string::npos)
      << junit;
  EXPECT_EQ(junit.find("name=\"phi_mean\"><failure"), std::string::npos) << junit;  // the grains are the same

  EXPECT_EQ(run(common + " /nonexistent.lammpstrj", log), 2) << slurp(log);
  EXPECT_EQ(run("validate no_such_regime --root " + root.string() + " " + atoms, log), 2) << slurp(log);
}

// A drum regime (analysis: {drum: scene}): validate takes the drum's geometry from the regime's own
// scene, so a run of the CI drum (the reference's seed 11, bit for bit with this binary) passes
// every check, the angle of repose and the flowing layer included.
TEST(Validate, TheCiDrumValidatesAgainstItsRegimeWithItsAngleOfRepose) {
  const fs::path root = fs::path(::testing::TempDir()) / "validate_drum";
  fs::create_directories(root);
  const std::string golden = std::string(DEMCHECK_SOURCE_DIR) + "/golden";
  const std::string h5 = (root / "drum.h5").string(), out = (root / "out").string(), log = (root / "log.txt").string();
  ASSERT_EQ(run("run " + golden + "/drum_3d_dry/scene_ci.yaml --no-progress -o " + h5, log), 0) << slurp(log);
  EXPECT_EQ(run("validate drum_3d_dry --root " + golden + " " + h5 + " -o " + out, log), 0) << slurp(log);
  const std::string text = slurp(log);
  EXPECT_NE(text.find("angle_of_repose"), std::string::npos) << text;
  EXPECT_NE(text.find("flowing_layer_depth"), std::string::npos) << text;
}
