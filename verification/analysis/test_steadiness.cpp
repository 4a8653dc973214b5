// SPDX-License-Identifier: MIT
// The analysis says when the averaged window is not a steady state (core/analysis/analyze.cpp):
// hand-made frames of one random pack, once unchanged and once compacting affinely by 1 % of the
// box edge per frame, written to H5MD and analysed.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/analysis/analyze.hpp"
#include "core/io/h5md_writer.hpp"
#include "verification/analysis/cg_test_util.hpp"

using namespace demcheck;

namespace {
// 20 frames of a 3D periodic pack of 300 grains in a 9 x 9 x 9 box; with `shrink` the box and the
// positions shrink by that fraction per frame, so phi grows by about 3 * shrink per frame.
AnalyzeResult frames(const std::string& path, double shrink) {
  test::SnapOptions o;
  o.length = Vec3(9, 9, 9);
  const Snapshot base = test::random_snapshot(o);
  H5mdMeta meta;
  meta.dimension = 3;
  {
    H5mdWriter w(path, meta);
    for (int k = 0; k < 20; ++k) {
      Snapshot s = base;
      const double f = 1.0 - shrink * k;
      s.box.length *= f;
      for (Vec3& x : s.position) x *= f;
      for (SnapshotContact& c : s.contacts) c.branch *= f;
      s.step = k;
      s.time = 0.5 * k;
      w.append(s);
    }
    w.close();
  }
  AnalyzeOptions a;
  a.inputs = {{path, ""}};
  a.axes = {false, false, false};  // one cell: the bulk
  a.blocks = 10;
  a.bootstrap.resamples = 20;
  return analyze(a);
}
bool warns_unsteady(const AnalyzeResult& r) {
  for (const std::string& w : r.warnings)
    if (w.find("not a steady state") != std::string::npos) return true;
  return false;
}
}  // namespace

// Unchanged frames: no drift at all (phi_drift 0, no warning). Compacting by 1 % of the edge per
// frame: phi grows by a factor 1/(1 - 0.01 k)^3, about 3 % a frame, so the two halves' means
// differ by about 0.3 phi: far past both the 0.005 floor and 4 standard errors.
TEST(Steadiness, ADriftingPackIsFlaggedAndASteadyOneIsNot) {
  const std::string dir = ::testing::TempDir();
  const AnalyzeResult steady = frames(dir + "/steady.h5", 0.0);
  EXPECT_NEAR(steady.phi_drift, 0.0, 1e-12);
  EXPECT_FALSE(warns_unsteady(steady));
  const AnalyzeResult drift = frames(dir + "/drift.h5", 0.01);
  EXPECT_GT(drift.phi_drift, 0.1 * steady.rheology.phi[0]);
  EXPECT_TRUE(warns_unsteady(drift)) << (drift.warnings.empty() ? "no warnings" : drift.warnings.front());
}
