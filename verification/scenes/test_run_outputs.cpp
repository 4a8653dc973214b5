// SPDX-License-Identifier: MIT
// A run's three outputs agree: the H5MD file, its XDMF sidecar and the optional LAMMPS dump hold
// the same frames; the dump round-trips positions to the last bit (17 significant digits).
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "core/integrate/run.hpp"
#include "core/io/h5md_reader.hpp"
#include "core/io/lammps_dump.hpp"
#include "core/scene/embedded.hpp"

using namespace demcheck;

TEST(RunOutputs, H5mdXdmfAndLammpsDumpHoldTheSameFrames) {
  std::string text;
  for (const auto& e : embedded_scenes())
    if (e.name == "binary_impact") text = e.text;
  ASSERT_FALSE(text.empty());
  const std::string dir = ::testing::TempDir();
  Scene sc = load_scene_text(text, "embedded:binary_impact");
  sc.lammps_dump = dir + "/impact.lammpstrj";
  RunOptions o;
  o.progress = false;
  o.output_file = dir + "/impact.h5";
  const RunResult r = run_scene(sc, o);
  const auto h5 = read_h5md(dir + "/impact.h5");
  const auto dump = read_lammps_dump(sc.lammps_dump);
  ASSERT_EQ(h5.size(), r.frames);
  ASSERT_EQ(dump.size(), h5.size());
  for (std::size_t k = 0; k < h5.size(); ++k) {
    EXPECT_EQ(dump[k].step, h5[k].step);
    for (std::size_t i = 0; i < h5[k].size(); ++i) EXPECT_EQ(dump[k].position[i], h5[k].position[i]) << "frame " << k;
  }
  // The two spheres met: some frame carries their contact with a repulsive force on 0 along -x.
  bool touched = false;
  for (const auto& s : h5)
    for (const auto& c : s.contacts) touched = touched || (c.i == 0 && c.j == 1 && c.force.x() < 0 && c.overlap > 0);
  EXPECT_TRUE(touched);
  std::ifstream xmf(dir + "/impact.xmf");
  std::stringstream ss;
  ss << xmf.rdbuf();
  EXPECT_NE(ss.str().find("impact.h5:/particles/all/position/value"), std::string::npos);
}
