// SPDX-License-Identifier: MIT
// H5mdWriter -> H5mdReader gives back every field bit for bit, in 2D and 3D, with contacts, and a
// killed writer leaves every appended frame readable.
#include <gtest/gtest.h>

#include <cstdlib>

#include "core/io/h5md_reader.hpp"
#include "core/io/h5md_writer.hpp"
#include "verification/io/io_test_util.hpp"

namespace demcheck {
namespace {

using testing_io::ScratchDir;

H5mdMeta test_meta(int dimension) {
  H5mdMeta m;
  m.scene_text = "scene: round-trip\ndimension: " + std::to_string(dimension) + "\nnote: \"quotes\" & <tags>\n";
  m.units_note = "length d, density rho_p, stress P";
  m.provenance = {{"git_revision", "abc123"}, {"seed", "7"}, {"compiler", "GNU 12.2.0"}};
  m.dimension = dimension;
  m.write_contacts = true;
  m.creator_version = "0.1.0";
  return m;
}

std::vector<Snapshot> random_sequence(int dimension, std::size_t n, std::size_t frames, const bool periodic[3],
                                      bool fluid, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<Snapshot> seq;
  for (std::size_t k = 0; k < frames; ++k)
    seq.push_back(testing_io::random_snapshot(rng, dimension, n, static_cast<std::int64_t>(10 * k + 3), periodic, fluid));
  seq[1].contacts.clear();  // a frame without contacts: offset[2] == offset[1]
  return seq;
}

void write_all(const std::string& path, const H5mdMeta& meta, const std::vector<Snapshot>& seq) {
  H5mdWriter w(path, meta);
  for (const Snapshot& s : seq) w.append(s);
  EXPECT_EQ(w.frames(), seq.size());
  w.close();
}

TEST(H5mdRoundTrip, Random3DSequenceWithContactsIsBitIdentical) {
  ScratchDir dir;
  const bool periodic[3] = {true, false, true};
  const auto seq = random_sequence(3, 40, 5, periodic, /*fluid=*/true, 11);
  const std::string path = dir.file("traj3d.h5");
  write_all(path, test_meta(3), seq);

  const std::vector<Snapshot> back = read_h5md(path);
  ASSERT_EQ(back.size(), seq.size());
  for (std::size_t k = 0; k < seq.size(); ++k) {
    SCOPED_TRACE("frame " + std::to_string(k));
    testing_io::expect_identical(seq[k], back[k]);
  }
  H5mdReader r(path);
  EXPECT_EQ(r.frames(), 5u);
  EXPECT_EQ(r.particles(), 40u);
  EXPECT_EQ(r.dimension(), 3);
  EXPECT_TRUE(r.has_contacts());
  EXPECT_EQ(r.scene_text(), test_meta(3).scene_text);
  EXPECT_EQ(r.provenance(), test_meta(3).provenance);
  testing_io::expect_identical(seq[3], r.read(3));  // random access, out of order
  testing_io::expect_identical(seq[0], r.read(0));
}

TEST(H5mdRoundTrip, Random2DSequenceWithContactsIsBitIdentical) {
  ScratchDir dir;
  const bool periodic[3] = {true, false, false};
  const auto seq = random_sequence(2, 25, 4, periodic, /*fluid=*/false, 12);
  const std::string path = dir.file("traj2d.h5");
  write_all(path, test_meta(2), seq);

  H5mdReader r(path);
  ASSERT_EQ(r.frames(), seq.size());
  EXPECT_EQ(r.dimension(), 2);
  for (std::size_t k = 0; k < seq.size(); ++k) {
    SCOPED_TRACE("frame " + std::to_string(k));
    const Snapshot s = r.read(k);
    testing_io::expect_identical(seq[k], s);
    EXPECT_TRUE(s.fluid_force.empty());
    for (const Vec3& x : s.position) EXPECT_EQ(x.y(), 0.0);
  }
  EXPECT_THROW(r.read(4), IoError);
}

TEST(H5mdRoundTrip, ContactsCanBeLeftOut) {
  ScratchDir dir;
  const bool periodic[3] = {false, false, false};
  const auto seq = random_sequence(3, 8, 3, periodic, false, 13);
  H5mdMeta meta = test_meta(3);
  meta.write_contacts = false;
  const std::string path = dir.file("nocontacts.h5");
  write_all(path, meta, seq);
  H5mdReader r(path);
  EXPECT_FALSE(r.has_contacts());
  ASSERT_EQ(r.frames(), 3u);
  Snapshot expected = seq[2];
  expected.contacts.clear();
  testing_io::expect_identical(expected, r.read(2));
}

TEST(H5mdRoundTrip, ParticleCountChangeThrowsAndKeepsEarlierFrames) {
  ScratchDir dir;
  const bool periodic[3] = {true, true, true};
  std::mt19937_64 rng(5);
  const std::string path = dir.file("nchange.h5");
  const Snapshot a = testing_io::random_snapshot(rng, 3, 10, 0, periodic, false);
  const Snapshot b = testing_io::random_snapshot(rng, 3, 11, 1, periodic, false);
  {
    H5mdWriter w(path, test_meta(3));
    w.append(a);
    try {
      w.append(b);
      FAIL() << "a frame with 11 particles after one with 10 must throw";
    } catch (const IoError& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find(path), std::string::npos) << msg;
      EXPECT_NE(msg.find("/particles/all/position/value"), std::string::npos) << msg;
      EXPECT_NE(msg.find("11"), std::string::npos) << msg;
    }
  }
  const auto back = read_h5md(path);
  ASSERT_EQ(back.size(), 1u);
  testing_io::expect_identical(a, back[0]);
}

TEST(H5mdRoundTrip, InconsistentSnapshotsThrow) {
  ScratchDir dir;
  const bool periodic[3] = {true, false, true};
  std::mt19937_64 rng(6);
  H5mdWriter w(dir.file("bad.h5"), test_meta(3));
  Snapshot s = testing_io::random_snapshot(rng, 3, 6, 0, periodic, false);
  Snapshot short_velocity = s;
  short_velocity.velocity.pop_back();
  EXPECT_THROW(w.append(short_velocity), IoError);
  Snapshot flat = s;
  flat.dimension = 2;
  EXPECT_THROW(w.append(flat), IoError);
  w.append(s);
  Snapshot other_boundary = s;
  other_boundary.box.periodic[1] = true;
  EXPECT_THROW(w.append(other_boundary), IoError);
  Snapshot with_fluid = s;
  with_fluid.fluid_force.assign(6, Vec3::Ones());
  EXPECT_THROW(w.append(with_fluid), IoError);
  w.close();
  EXPECT_THROW(w.append(s), IoError);
  EXPECT_THROW(H5mdWriter(dir.file("dim.h5"), [] { auto m = test_meta(3); m.dimension = 4; return m; }()), IoError);
}

TEST(H5mdRoundTrip, KilledWriterLeavesAppendedFramesReadable) {
  ScratchDir dir;
  const bool periodic[3] = {true, false, true};
  const auto seq = random_sequence(3, 30, 3, periodic, false, 21);
  const std::string path = dir.file("killed.h5");
  std::fflush(nullptr);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {  // the "run": three frames, then death without closing anything
    H5mdWriter* w = new H5mdWriter(path, test_meta(3));
    for (const Snapshot& s : seq) w->append(s);
    std::_Exit(0);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  const auto back = read_h5md(path);
  ASSERT_EQ(back.size(), seq.size());
  for (std::size_t k = 0; k < seq.size(); ++k) testing_io::expect_identical(seq[k], back[k]);
}

}  // namespace
}  // namespace demcheck
