// SPDX-License-Identifier: MIT
// The contact stress sampled between frames (core/system/stress_sampler.hpp): a branch segment is
// split over the bins it crosses in proportion to its length in each, so one sample's bins sum to
// the contacts' virial sum f (x) b; a frame carries the mean over the steps sampled since the
// previous frame, every n-th step with n = floor(1 / (samples_per_tc dt/t_c)).
#include <gtest/gtest.h>

#include <cmath>

#include "core/integrate/run.hpp"
#include "core/integrate/verlet.hpp"
#include "core/scene/scene.hpp"
#include "core/system/stress_sampler.hpp"
#include "core/util/threads.hpp"
#include "verification/support/random_config.hpp"

using namespace demcheck;

namespace {

Mat3 tensor() {
  Mat3 t;
  t << 1, 2, 3, 4, 5, 6, 7, 8, 9;
  return t;
}

// The largest |entry| of a - b over the largest |entry| of b.
double relative(const Mat3& a, const Mat3& b) { return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff(); }

Mat3 virial(const std::vector<SnapshotContact>& contacts) {
  Mat3 v = Mat3::Zero();
  for (const SnapshotContact& c : contacts) v += c.force * c.branch.transpose();
  return v;
}

Mat3 total(const std::vector<Mat3>& bins) {
  Mat3 t = Mat3::Zero();
  for (const Mat3& b : bins) t += b;
  return t;
}

}  // namespace

TEST(StressSampler, ASegmentIsSplitOverTheBinsItCrossesInProportion) {
  const Mat3 t = tensor();
  // [0.23, 1.07] over bins of 0.1 from 0: 0.07 in bin 2, all of bins 3-9, 0.07 in bin 10.
  std::vector<Mat3> bins(20, Mat3::Zero());
  EXPECT_TRUE(fold_segment(1.07, 0.84, t, 0.0, 0.1, false, bins));
  for (int k = 0; k < 20; ++k) {
    const double expected = k == 2 || k == 10 ? 0.07 / 0.84 : k > 2 && k < 10 ? 0.1 / 0.84 : 0.0;
    EXPECT_NEAR(bins[k](1, 2), expected * t(1, 2), 1e-14) << "bin " << k;
  }
  EXPECT_LT(relative(total(bins), t), 1e-14);
  // b_z < 0: the segment lies above z_i, the same bins.
  std::vector<Mat3> above(20, Mat3::Zero());
  EXPECT_TRUE(fold_segment(0.23, -0.84, t, 0.0, 0.1, false, above));
  for (int k = 0; k < 20; ++k) EXPECT_NEAR(above[k](0, 0), bins[k](0, 0), 1e-14) << "bin " << k;
  // A horizontal branch goes whole to the bin of z_i.
  std::vector<Mat3> flat(20, Mat3::Zero());
  EXPECT_TRUE(fold_segment(0.55, 0.0, t, 0.0, 0.1, false, flat));
  EXPECT_EQ(flat[5], t);
  EXPECT_EQ(total(flat), t);
  // Through the top of non-periodic bins: the part outside is dropped and reported.
  std::vector<Mat3> top(10, Mat3::Zero());
  EXPECT_FALSE(fold_segment(1.2, 0.4, t, 0.0, 0.1, false, top));  // [0.8, 1.2]: half inside
  EXPECT_LT(relative(total(top), 0.5 * t), 1e-14);
  // A segment ending on the bins' top edge, or a point on it (a wall contact at the box's top),
  // lies inside: nothing is reported outside.
  std::vector<Mat3> edge(10, Mat3::Zero());
  EXPECT_TRUE(fold_segment(0.95, -0.05, t, 0.0, 0.1, false, edge));  // [0.95, 1.0]
  EXPECT_TRUE(fold_segment(1.0, 0.0, t, 0.0, 0.1, false, edge));
  EXPECT_TRUE(fold_segment(0.0, 0.0, t, 0.0, 0.1, false, edge));
  EXPECT_LT(relative(edge[9], 2.0 * t), 1e-14);
  EXPECT_EQ(edge[0], t);
  // Periodic bins of one period [0, 1): [-0.15, 0.05] wraps into bins 8 (1/4), 9 (1/2) and 0 (1/4).
  std::vector<Mat3> ring(10, Mat3::Zero());
  EXPECT_TRUE(fold_segment(0.05, 0.2, t, 0.0, 0.1, true, ring));
  EXPECT_LT(relative(ring[8], 0.25 * t), 1e-13);
  EXPECT_LT(relative(ring[9], 0.5 * t), 1e-13);
  EXPECT_LT(relative(ring[0], 0.25 * t), 1e-13);
  EXPECT_LT(relative(total(ring), t), 1e-14);
  // ... also when z_i is given an image away (periodic positions need not be wrapped).
  std::vector<Mat3> image(10, Mat3::Zero());
  EXPECT_TRUE(fold_segment(3.05, 0.2, t, 0.0, 0.1, true, image));
  for (int k = 0; k < 10; ++k) EXPECT_LT((image[k] - ring[k]).cwiseAbs().maxCoeff(), 1e-13) << "bin " << k;
}

TEST(StressSampler, ASampleSumsToTheContactVirialAndAFrameGetsTheMean) {
  for (const bool periodic : {false, true}) {
    test::ConfigOptions o;
    o.periodic_z = periodic;  // else plane walls bound z: wall contacts too
    System s = test::random_system(o);
    VelocityVerlet vv(s);
    vv.setup();
    StressSampler sampler(s, 0.05);
    std::vector<SnapshotContact> a, b;
    vv.step(&a);
    sampler.add(s, a);
    const std::vector<double> after_one = sampler.state();
    vv.step(&b);
    sampler.add(s, b);
    ASSERT_GT(a.size(), 100u);
    const StressProfile p = sampler.take();
    EXPECT_EQ(p.samples, 2);
    EXPECT_EQ(p.outside, 0.0) << "every segment lies inside the box";
    // The bins partition each segment: their sum is the virial, to rounding.
    EXPECT_LT(relative(total(p.value), 0.5 * (virial(a) + virial(b))), 1e-12) << (periodic ? "periodic z" : "walls");
    // and the first take emptied the sums
    const StressProfile empty = sampler.take();
    EXPECT_EQ(empty.samples, 0);
    EXPECT_EQ(total(empty.value), Mat3::Zero());
    // A checkpoint's state restores the sums: one sample restored, one added, is the same mean.
    sampler.restore(after_one);
    sampler.add(s, b);
    const StressProfile again = sampler.take();
    ASSERT_EQ(again.value.size(), p.value.size());
    for (std::size_t k = 0; k < p.value.size(); ++k) EXPECT_EQ(again.value[k], p.value[k]) << "bin " << k;
    EXPECT_THROW(sampler.restore(std::vector<double>(5, 0.0)), std::invalid_argument);
  }
}

namespace {
// Spheres in a lattice on a glued base, falling onto it under gravity (contacts from the start).
const char* kCell = R"(
scene: sampler-bed
dimension: 2
domain: {size: [20, 30], periodic: [x]}
particles: {shape: sphere, count: 190, diameter: {mean: 1.0, spread: 0.2}, seed: 5,
            packing: {method: lattice, region: {lo: [0, 1.6], hi: [20, 17]}}}
contact:
  normal: {law: linear, stiffness: 2618, restitution: 0.9}
  tangential: {law: history, friction: 0.5}
walls: [{type: glued, side: bottom, thickness: 1.5}]
forces: [{gravity: [0, -1]}]
time: {dt_over_tc: 0.02, steps: 300}
)";

std::vector<Snapshot> frames_of(const std::string& extra, double every_steps, std::int64_t steps = 300) {
  Scene sc = load_scene_text(std::string(kCell) + extra, "sampler-bed");
  sc.steps = steps;
  sc.output_file.clear();
  sc.lammps_dump.clear();
  std::vector<Snapshot> out;
  RunOptions o;
  o.progress = false;
  o.on_frame = [&](const Snapshot& s) { out.push_back(s); };
  const System probe = build_system(sc);
  sc.output_every = every_steps * probe.dt;
  run_scene(sc, o);
  return out;
}
}  // namespace

TEST(StressSampler, ARunAveragesEveryNthStepBetweenItsFrames) {
  // dt/t_c = 0.02 and 10 samples a t_c: every floor(1 / 0.2) = 5th step; frames every 37 steps.
  const std::vector<Snapshot> f = frames_of("output: {contact_stress: {samples_per_tc: 10}}\n", 37);
  ASSERT_EQ(f.size(), 1 + 300 / 37 + 1u);  // step 0, every 37th, the last (300)
  EXPECT_EQ(f[0].contact_stress.samples, 1);  // step 0 alone
  // the default bin: a twentieth of the free grains' mean diameter
  double dsum = 0, nfree = 0;
  for (std::size_t i = 0; i < f[0].size(); ++i)
    if (!f[0].fixed[i]) dsum += 2 * f[0].radius[i], ++nfree;
  EXPECT_NEAR(f[0].contact_stress.bin, 0.05 * dsum / nfree, 1e-15);
  for (std::size_t k = 1; k < f.size(); ++k) {
    const std::int64_t a = f[k - 1].step, b = f[k].step;
    EXPECT_EQ(f[k].contact_stress.samples, b / 5 - a / 5) << "frame at step " << b;  // multiples of 5 in (a, b]
  }
  // Sampled every step with a frame every step, a frame's profile is its own contacts' stress.
  // (From step 1800 on, t = 2.1: the lattice's grains have landed on the base.)
  std::vector<Snapshot> g = frames_of("output: {contact_stress: {samples_per_tc: 1000, bin: 0.25}}\n", 1, 2100);
  ASSERT_EQ(g.size(), 2101u);
  g.erase(g.begin(), g.begin() + 1800);
  std::size_t touching = 0;
  for (const Snapshot& s : g) {
    ASSERT_EQ(s.contact_stress.samples, 1) << "step " << s.step;
    EXPECT_DOUBLE_EQ(s.contact_stress.bin, 0.25);
    if (s.contacts.empty()) {
      EXPECT_EQ(total(s.contact_stress.value), Mat3::Zero()) << "step " << s.step;
      continue;
    }
    ++touching;
    EXPECT_LT(relative(total(s.contact_stress.value), virial(s.contacts)), 1e-12) << "step " << s.step;
  }
  EXPECT_GT(touching, 150u) << "the grains should touch in most frames (192 of the 301 did)";
  // Without the key, no profile.
  EXPECT_TRUE(frames_of("", 100).back().contact_stress.empty());
}

// Sampling only reads the contacts: the trajectory is the same bits with and without it, on one
// thread and on two (a sampled step's contact pass runs on one lane, as a frame's does; the lanes'
// order of additions is the same by design, core/forces/contacts.cpp).
TEST(StressSampler, SamplingLeavesTheTrajectoryAsItWas) {
  for (const int threads : {1, 2}) {
    const int was = set_threads(threads);
    const std::size_t minimum = parallel_minimum();
    set_parallel_minimum(16);  // split the 203 particles when two threads run
    // (frames_of's last frame: a frame every 2500 steps, so at 0 and 2500)
    auto last = [](const std::string& extra) { return frames_of(extra, 2500, 2500).back(); };
    const Snapshot plain = last(""), sampled = last("output: {contact_stress: {samples_per_tc: 10}}\n");
    set_parallel_minimum(minimum);
    set_threads(was);
    ASSERT_EQ(plain.size(), sampled.size());
    EXPECT_FALSE(sampled.contact_stress.empty());
    std::size_t differ = 0;
    for (std::size_t i = 0; i < plain.size(); ++i)
      differ += plain.position[i] != sampled.position[i] || plain.velocity[i] != sampled.velocity[i] ||
                plain.omega[i] != sampled.omega[i];
    EXPECT_EQ(differ, 0u) << threads << " thread(s)";
  }
}
