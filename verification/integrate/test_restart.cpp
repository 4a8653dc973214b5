// SPDX-License-Identifier: MIT
// Checkpoint and restart: 2N steps in one run equal N steps + checkpoint + N resumed steps, bit for
// bit in every particle array, for scenes that exercise every piece of state: Lees-Edwards with
// friction (pair histories, image offset, the Consistent scheme's previous forces), and the shear
// cell (glued groups, a pressure-controlled wall, the drive), a box being compressed, and grains in
// a flowing fluid (the fluid's profile, a force term's own state, stepped every 7 steps so that the
// split falls between two fluid steps).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "core/integrate/run.hpp"
#include "core/io/checkpoint.hpp"
#include "core/io/hdf5_handle.hpp"
#include "core/scene/build.hpp"
#include "core/scene/embedded.hpp"
#include "core/scene/scene.hpp"

using namespace demcheck;

namespace {

const char* kCell = R"(
scene: restart-cell
dimension: 2
domain: {size: [16, 24], periodic: [x]}
particles: {shape: disk, count: 120, diameter: {mean: 1.0, spread: 0.2}, seed: 4}
contact:
  normal: {law: linear, stiffness: 2000, restitution: 0.1}
  tangential: {law: history, friction: 0.4}
walls:
  - {type: glued, side: bottom, thickness: 2.0}
  - {type: glued, side: top, thickness: 2.0, pressure: 1.0}
  - {type: plane, name: floor, normal: [0, 1], point: [0, -0.5]}
drive: {mean_shear_rate: 0.2}
time: {dt_over_tc: 0.02, steps: 10}
)";

const char* kFlow = R"(
scene: restart-flow
dimension: 2
domain: {size: [16, 30], periodic: [x]}
particles: {shape: sphere, count: 12, diameter: {mean: 1.0, spread: 0.2}, seed: 3, packing: {region: {lo: [0, 5.5], hi: [16, 7.5]}}}
contact:
  normal: {law: linear, stiffness: 5000, restitution: 0.9}
  tangential: {law: history, friction: 0.5}
walls: [{type: glued, side: bottom, thickness: 6.0}]
forces: [{gravity: [0, -1]}, {fluid: {density: 0.5, viscosity: 0.05, flow: {shields: 0.3, spacing: 0.1, every: 7}}}]
time: {dt_over_tc: 0.02, steps: 10}
)";

// The last frame of a run of `steps` steps (optionally resumed from / checkpointing to `ckpt`).
Snapshot run_to(const std::string& text, std::int64_t steps, const std::string& resume, const std::string& ckpt) {
  Scene sc = load_scene_text(text, "restart");
  sc.steps = steps;
  sc.duration = 0;
  sc.output_every = 0;
  // No files in the working directory: ctest runs the tests in parallel there, and two tests
  // writing the embedded default's default.h5 at once collide on HDF5's file lock.
  sc.output_file.clear();
  sc.lammps_dump.clear();
  Snapshot last;
  RunOptions o;
  o.progress = false;
  o.on_frame = [&](const Snapshot& s) { last = s; };
  o.resume_from = resume;
  o.checkpoint_file = ckpt;
  run_scene(sc, o);
  return last;
}

void expect_bit_identical(const Snapshot& a, const Snapshot& b, const char* what) {
  ASSERT_EQ(a.step, b.step) << what;
  EXPECT_EQ(a.time, b.time) << what;
  ASSERT_EQ(a.size(), b.size()) << what;
  std::size_t differ = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    differ += a.position[i] != b.position[i] || a.velocity[i] != b.velocity[i] || a.omega[i] != b.omega[i];
  EXPECT_EQ(differ, 0u) << what << ": particles whose x, v or omega differ";
  EXPECT_EQ(a.box.le_offset, b.box.le_offset) << what;
  ASSERT_EQ(a.contacts.size(), b.contacts.size()) << what;
  for (std::size_t c = 0; c < a.contacts.size(); ++c) EXPECT_EQ(a.contacts[c].force, b.contacts[c].force) << what;
}

}  // namespace

TEST(Restart, SplitRunIsBitIdenticalToOneRun) {
  const std::string dir = ::testing::TempDir();
  struct Case {
    const char* name;
    std::string text;
    std::int64_t n;
  };
  // The Lees-Edwards golden cell with its compression shortened to 2 time units: both halves of
  // 2 x 1500 steps (dt ~ 5e-4) fall inside the compression, so the resumed run must recompute the
  // box edges from the time.
  std::string compressing = embedded_scene_text("golden_dry_shear_2d_le_ci");
  compressing.replace(compressing.find("duration: 20}"), 13, "duration: 2}");
  for (const Case& c : {Case{"Lees-Edwards shear", embedded_scene_text("default"), 1500}, Case{"shear cell", kCell, 1500},
                        Case{"compressing Lees-Edwards box", compressing, 1500},
                        Case{"grains in a flowing fluid", kFlow, 3000}}) {
    // Unique per process: another build's suite may run at the same time in the same /tmp.
    const std::string ckpt = dir + "/restart_" + std::to_string(getpid()) + ".ckpt.h5";
    const Snapshot whole = run_to(c.text, 2 * c.n, "", "");
    const Snapshot half = run_to(c.text, c.n, "", ckpt);
    ASSERT_EQ(half.step, c.n);
    const Snapshot resumed = run_to(c.text, 2 * c.n, ckpt, "");
    ASSERT_FALSE(whole.contacts.empty()) << c.name;
    expect_bit_identical(whole, resumed, c.name);
    // And the test can fail: the half-way state is not the end state.
    std::size_t moved = 0;
    for (std::size_t i = 0; i < half.size(); ++i) moved += half.position[i] != whole.position[i];
    EXPECT_GT(moved, 0u) << c.name;
  }
}

TEST(Restart, CheckpointOfAnotherSceneIsRefused) {
  const std::string ckpt = ::testing::TempDir() + "/other_" + std::to_string(getpid()) + ".ckpt.h5";
  run_to(kCell, 20, "", ckpt);
  EXPECT_THROW(run_to(embedded_scene_text("default"), 40, ckpt, ""), SceneError);
}

// A checkpoint at (or past) the run's end leaves nothing to run: refused with the steps named,
// before the output file is opened, so that an existing output is left as it was.
TEST(Restart, ACheckpointAtTheRunsEndIsRefusedAndTheOutputKept) {
  const std::string dir = ::testing::TempDir(), tag = std::to_string(getpid());
  const std::string ckpt = dir + "/end_" + tag + ".ckpt.h5", out = dir + "/end_" + tag + ".h5";
  run_to(kCell, 20, "", ckpt);
  { std::ofstream(out) << "an earlier run's output\n"; }
  for (std::int64_t steps : {20, 10}) {
    Scene sc = load_scene_text(kCell, "restart");
    sc.steps = steps;
    sc.duration = 0;
    sc.output_file = out;
    RunOptions o;
    o.progress = false;
    o.resume_from = ckpt;
    try {
      run_scene(sc, o);
      ADD_FAILURE() << "a resume at step 20 to step " << steps << " ran";
    } catch (const SceneError& e) {
      EXPECT_NE(std::string(e.what()).find("at step 20"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("ends at step " + std::to_string(steps)), std::string::npos) << e.what();
    }
    std::ifstream in(out);
    std::string line;
    std::getline(in, line);
    EXPECT_EQ(line, "an earlier run's output") << "the output file was opened";
  }
  Scene sc = load_scene_text(kCell, "restart");  // and one step more runs
  sc.steps = 21;
  sc.duration = 0;
  sc.output_file.clear();
  RunOptions o;
  o.progress = false;
  o.resume_from = ckpt;
  EXPECT_EQ(run_scene(sc, o).steps, 21);
  std::remove(out.c_str());
}

// Checkpoints store the pairs as 32-bit integers; older ones (version 3 and before) as doubles.
// Both must resume the same run: rewrite a fresh checkpoint's pairs as doubles and resume from it.
TEST(Restart, PairsStoredAsDoublesStillResume) {
  const std::string ckpt = ::testing::TempDir() + "/pairs_" + std::to_string(getpid()) + ".ckpt.h5";
  const std::string text = embedded_scene_text("default");
  const Snapshot whole = run_to(text, 600, "", "");
  run_to(text, 300, "", ckpt);
  {
    h5::File f = h5::open_file(ckpt, true);
    std::vector<hsize_t> dims;
    const std::vector<double> pairs = h5::read_array(f.id(), "pairs", &dims);
    ASSERT_EQ(dims.size(), 2u);
    ASSERT_GT(dims[0], 100u);
    ASSERT_EQ(H5Ldelete(f.id(), "pairs", H5P_DEFAULT), 0);
    h5::write_array(f.id(), "pairs", dims, pairs.data());
  }
  expect_bit_identical(whole, run_to(text, 600, ckpt, ""), "pairs as doubles");
}

// The contact stress a run samples between frames (output.contact_stress) is part of the state: a
// checkpoint written between two frames holds the samples since the last frame, so the resumed
// run's next frame averages the same samples, bit for bit. The whole run has frames at 0, N + 1 and
// 2N and checkpoints every N steps; at the frame N + 1 the checkpoint of step N is copied aside
// (the run's end overwrites the file), and the run resumed from it must give both later frames.
TEST(Restart, TheContactStressSampledBetweenFramesSurvivesACheckpoint) {
  const std::string dir = ::testing::TempDir(), tag = std::to_string(getpid());
  const std::string ckpt = dir + "/sampled_" + tag + ".ckpt.h5", mid = dir + "/sampled_mid_" + tag + ".ckpt.h5";
  const std::int64_t n = 1500;
  auto run = [&](const std::string& resume) {
    Scene sc = load_scene_text(std::string(kFlow) + "output: {contact_stress: {samples_per_tc: 10}}\n", "restart");
    sc.steps = 2 * n;
    sc.duration = 0;
    sc.output_file.clear();
    std::vector<Snapshot> frames;
    RunOptions o;
    o.progress = false;
    o.resume_from = resume;
    if (resume.empty()) {
      o.checkpoint_file = ckpt;
      o.checkpoint_every = n;
    }
    o.on_frame = [&](const Snapshot& s) {
      frames.push_back(s);
      if (resume.empty() && s.step == n + 1) std::filesystem::copy_file(ckpt, mid, std::filesystem::copy_options::overwrite_existing);
    };
    const System probe = build_system(sc);
    sc.output_every = double(n + 1) * probe.dt;
    run_scene(sc, o);
    return frames;
  };
  const std::vector<Snapshot> whole = run("");
  ASSERT_EQ(whole.size(), 3u);
  ASSERT_EQ(whole[1].step, n + 1);
  const std::vector<Snapshot> resumed = run(mid);
  ASSERT_EQ(resumed.size(), 2u);
  for (int k = 0; k < 2; ++k) {
    const StressProfile &a = whole[k + 1].contact_stress, &b = resumed[k].contact_stress;
    ASSERT_EQ(resumed[k].step, whole[k + 1].step);
    EXPECT_EQ(a.samples, b.samples) << "frame at step " << whole[k + 1].step;
    ASSERT_EQ(a.value.size(), b.value.size());
    std::size_t differ = 0, nonzero = 0;
    for (std::size_t q = 0; q < a.value.size(); ++q) differ += a.value[q] != b.value[q], nonzero += !a.value[q].isZero(0);
    EXPECT_EQ(differ, 0u) << "bins that differ, frame at step " << whole[k + 1].step;
    EXPECT_GT(nonzero, 10u);
  }
  // (n + 1) / 5 samples precede the first later frame: the restored ones are in it
  EXPECT_EQ(whole[1].contact_stress.samples, (n + 1) / 5);
  std::remove(ckpt.c_str());
  std::remove(mid.c_str());
}
