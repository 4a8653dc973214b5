// SPDX-License-Identifier: MIT
// The contact stress sampled between frames (Snapshot::contact_stress) in H5MD:
// /observables/contact_stress holds [lo, bin] and per frame the bins' tensors (shuffled and
// deflated), the sample count and the contacts outside; they read back bit for bit, in the
// tensor's row order, and a frame with another bin count than the first is refused.
#include "verification/io/io_test_util.hpp"

#include "core/io/h5md_reader.hpp"
#include "core/io/h5md_writer.hpp"
#include "core/io/io_error.hpp"

namespace demcheck {
namespace {

using namespace testing_io;

const bool kPeriodicX[3] = {true, false, false};

StressProfile profile(std::mt19937_64& rng, std::size_t bins, std::int64_t samples) {
  StressProfile p;
  p.lo = -0.75;
  p.bin = 0.05;
  p.samples = samples;
  p.outside = awkward(rng, 1.0);
  for (std::size_t k = 0; k < bins; ++k) {
    Mat3 m;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) m(a, b) = k % 3 == 0 ? 0.0 : awkward(rng, 10.0);  // zeros, as above a flow
    p.value.push_back(m);
  }
  return p;
}

TEST(H5mdContactStress, TheProfilesReadBackBitForBit) {
  ScratchDir dir;
  std::mt19937_64 rng(5);
  std::vector<Snapshot> frames;
  for (int k = 0; k < 3; ++k) {
    frames.push_back(random_snapshot(rng, 2, 6, k * 10, kPeriodicX, false));
    frames.back().contact_stress = profile(rng, 300, 7 + k);
  }
  // 300 bins are three chunks of 128 (the last partial). A frame stores its bins up to its last
  // non-zero one: frames 0 and 2 all 300 (bin 299 is not zero), frame 1 up to bin 200 (the rest of
  // the second chunk written as zeros, the third chunk not at all), frame 3 (no contact) none.
  for (int k = 201; k < 300; ++k) frames[1].contact_stress.value[k].setZero();
  frames.push_back(random_snapshot(rng, 2, 6, 30, kPeriodicX, false));
  frames.back().contact_stress = profile(rng, 300, 0);
  for (Mat3& m : frames.back().contact_stress.value) m.setZero();
  H5mdMeta meta;
  meta.dimension = 2;
  {
    H5mdWriter w(dir.file("c.h5"), meta);
    for (const Snapshot& s : frames) w.append(s);
    w.close();
  }
  const std::vector<Snapshot> back = read_h5md(dir.file("c.h5"));
  ASSERT_EQ(back.size(), frames.size());
  for (std::size_t k = 0; k < back.size(); ++k) {
    const StressProfile &a = frames[k].contact_stress, &b = back[k].contact_stress;
    EXPECT_EQ(b.lo, a.lo);
    EXPECT_EQ(b.bin, a.bin);
    EXPECT_EQ(b.samples, a.samples);
    EXPECT_EQ(b.outside, a.outside);
    ASSERT_EQ(b.value.size(), a.value.size());
    for (std::size_t q = 0; q < a.value.size(); ++q) EXPECT_EQ(b.value[q], a.value[q]) << "frame " << k << ", bin " << q;
  }
  // The file's rows are P_ab with a the row: value[t][k][0][2] is P_xz.
  h5::File f = h5::open_file(dir.file("c.h5"));
  const std::vector<double> raw = h5::read_array(f.id(), "/observables/contact_stress/tensor/value");
  ASSERT_EQ(raw.size(), 4 * 300 * 9u);
  EXPECT_EQ(raw[9 * 1 + 2], frames[0].contact_stress.value[1](0, 2));
  EXPECT_EQ(raw[9 * 1 + 6], frames[0].contact_stress.value[1](2, 0));
  // A file without the group reads back without a profile.
  {
    H5mdWriter w(dir.file("none.h5"), meta);
    w.append(random_snapshot(rng, 2, 6, 0, kPeriodicX, false));
    w.close();
  }
  EXPECT_TRUE(read_h5md(dir.file("none.h5")).front().contact_stress.empty());
}

TEST(H5mdContactStress, AFrameWithAnotherBinCountIsRefused) {
  ScratchDir dir;
  std::mt19937_64 rng(6);
  H5mdMeta meta;
  meta.dimension = 2;
  H5mdWriter w(dir.file("c.h5"), meta);
  Snapshot a = random_snapshot(rng, 2, 5, 0, kPeriodicX, false);
  a.contact_stress = profile(rng, 12, 1);
  w.append(a);
  Snapshot b = a;
  b.contact_stress = profile(rng, 13, 1);
  try {
    w.append(b);
    FAIL() << "a profile of 13 bins after one of 12 was written";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("/observables/contact_stress"), std::string::npos) << e.what();
  }
  Snapshot c = a;
  c.contact_stress = StressProfile();
  EXPECT_THROW(w.append(c), IoError);
}

}  // namespace
}  // namespace demcheck
