// SPDX-License-Identifier: MIT
// LAMMPS dump custom: what the writer prints, the round trip (particle data to 1 ulp, box bounds to
// 1 ulp of their magnitude), column mapping by name, and reader errors with file:line.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "core/io/lammps_dump.hpp"
#include "verification/io/io_test_util.hpp"

namespace demcheck {
namespace {

using testing_io::slurp;

using testing_io::ScratchDir;
using testing_io::ulps;

void expect_within_ulp(const std::vector<Vec3>& a, const std::vector<Vec3>& b, const char* what) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t q = 0; q < a.size(); ++q)
    for (int c = 0; c < 3; ++c) EXPECT_LE(ulps(a[q][c], b[q][c]), 1u) << what << " " << q << " " << c;
}

// |a - b| within one ulp of the larger of the box bounds it came from (lo and lo + length are
// printed, lengths and the Lees-Edwards bound shift are recomputed by subtraction).
void expect_box_close(const SnapshotBox& a, const SnapshotBox& b) {
  for (int c = 0; c < 3; ++c) {
    const double scale = std::max({std::abs(a.lo[c]), std::abs(a.lo[c] + a.length[c]), std::abs(a.le_offset)});
    const double tol = 2.0 * std::numeric_limits<double>::epsilon() * scale;
    EXPECT_NEAR(a.lo[c], b.lo[c], tol) << "lo " << c;
    EXPECT_NEAR(a.length[c], b.length[c], tol) << "length " << c;
    EXPECT_EQ(a.periodic[c], b.periodic[c]) << "periodic " << c;
  }
  EXPECT_EQ(testing_io::bits(a.le_offset), testing_io::bits(b.le_offset));
}

TEST(LammpsDump, WriterPrintsTheLammpsLayout) {
  ScratchDir dir;
  const std::string path = dir.file("one.dump");
  Snapshot s;
  s.step = 42;
  s.time = 0.5;
  s.box.lo = Vec3(-1.0, 0.0, -2.0);
  s.box.length = Vec3(2.0, 1.0, 4.0);
  s.box.periodic[0] = true;
  s.id = {7, 8};
  s.position = {Vec3(0.1, 0.0, -1.5), Vec3(0.25, 0.0, 1.0)};
  s.velocity = {Vec3(1.0, 0.0, 0.0), Vec3::Zero()};
  s.omega = {Vec3(0.0, 3.0, 0.0), Vec3::Zero()};
  s.radius = {0.5, 0.5};
  s.mass = {1.0, 1.0};
  s.fixed = {0, 1};
  LammpsDumpWriter(path).append(s);
  EXPECT_EQ(slurp(path),
            "ITEM: TIME\n0.5\nITEM: TIMESTEP\n42\nITEM: NUMBER OF ATOMS\n2\n"
            "ITEM: BOX BOUNDS pp ff ff\n"
            "-1.0000000000000000e+00 1.0000000000000000e+00\n"
            "0.0000000000000000e+00 1.0000000000000000e+00\n"
            "-2.0000000000000000e+00 2.0000000000000000e+00\n"
            "ITEM: ATOMS id type radius mass x y z vx vy vz omegax omegay omegaz\n"
            "7 1 0.5 1 0.10000000000000001 0 -1.5 1 0 0 0 3 0\n"
            "8 2 0.5 1 0.25 0 1 0 0 0 0 0 0\n");

  s.box.le_offset = -0.75;  // triclinic: xz tilt, x bounds widened on the low side
  LammpsDumpWriter(path).append(s);
  const std::string t = slurp(path);
  EXPECT_NE(t.find("ITEM: BOX BOUNDS xy xz yz pp ff ff\n"
                   "-1.7500000000000000e+00 1.0000000000000000e+00 0.0000000000000000e+00\n"
                   "0.0000000000000000e+00 1.0000000000000000e+00 -7.5000000000000000e-01\n"
                   "-2.0000000000000000e+00 2.0000000000000000e+00 0.0000000000000000e+00\n"),
            std::string::npos)
      << t;
}

TEST(LammpsDump, RoundTripWithinOneUlp) {
  ScratchDir dir;
  const std::string path = dir.file("trip.dump");
  const bool periodic[3] = {true, false, true};
  std::mt19937_64 rng(8);
  std::vector<Snapshot> seq;
  {
    LammpsDumpWriter w(path);
    for (std::int64_t k = 0; k < 4; ++k) {  // odd steps carry a Lees-Edwards offset
      seq.push_back(testing_io::random_snapshot(rng, 3, 30, k, periodic, false));
      w.append(seq.back());
    }
  }
  const auto back = read_lammps_dump(path);
  ASSERT_EQ(back.size(), seq.size());
  for (std::size_t k = 0; k < seq.size(); ++k) {
    SCOPED_TRACE("frame " + std::to_string(k));
    const Snapshot &a = seq[k], &b = back[k];
    EXPECT_EQ(a.step, b.step);
    EXPECT_LE(ulps(a.time, b.time), 1u);
    EXPECT_EQ(a.id, b.id);
    EXPECT_EQ(a.fixed, b.fixed);
    expect_within_ulp(a.position, b.position, "position");
    expect_within_ulp(a.velocity, b.velocity, "velocity");
    expect_within_ulp(a.omega, b.omega, "omega");
    for (std::size_t q = 0; q < a.size(); ++q) EXPECT_LE(ulps(a.radius[q], b.radius[q]), 1u);
    EXPECT_EQ(b.mass, a.mass) << "mass is a dump column (rmass in LAMMPS)";
    EXPECT_TRUE(b.contacts.empty());
    expect_box_close(a.box, b.box);
  }
}

std::string write_text(const ScratchDir& dir, const std::string& text) {
  const std::string path = dir.file("hand.dump");
  std::ofstream(path) << text;
  return path;
}

const char* kHeader =
    "ITEM: TIMESTEP\n100\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS ff ff ff\n"
    "-1.0000000000000000e-02 1.0000000000000000e-02\n-1 1\n-2 2\n";  // lines 1..8

TEST(LammpsDump, ColumnsAreMappedByName) {
  ScratchDir dir;
  const std::string path = write_text(
      dir, std::string(kHeader) +
               "ITEM: ATOMS zu mass id c_extra yu xu type\n"
               "3 2.5 11 99 2 1 2\n"
               "-3 0.5 12 99 -2 -1 1\n");
  const auto frames = read_lammps_dump(path);
  ASSERT_EQ(frames.size(), 1u);
  const Snapshot& s = frames[0];
  EXPECT_EQ(s.step, 100);
  EXPECT_EQ(s.time, 0.0);
  EXPECT_EQ(s.id, (std::vector<std::int64_t>{11, 12}));
  EXPECT_EQ(s.position[0], Vec3(1, 2, 3));
  EXPECT_EQ(s.position[1], Vec3(-1, -2, -3));
  EXPECT_EQ(s.mass, (std::vector<double>{2.5, 0.5}));
  EXPECT_EQ(s.fixed, (std::vector<std::uint8_t>{1, 0}));
  EXPECT_EQ(s.velocity[0], Vec3::Zero());
  EXPECT_EQ(s.radius[1], 0.0);
  EXPECT_DOUBLE_EQ(s.box.lo.x(), -0.01);
  EXPECT_DOUBLE_EQ(s.box.length.x(), 0.02);
  EXPECT_EQ(s.box.length.z(), 4.0);
  EXPECT_FALSE(s.box.periodic[0]);
}

// The error message of reading `text`, or "" when it read.
std::string error_of(const ScratchDir& dir, const std::string& text) {
  const std::string path = write_text(dir, text);
  try {
    read_lammps_dump(path);
  } catch (const IoError& e) {
    return e.what();
  }
  return "";
}

TEST(LammpsDump, ReaderErrorsNameFileAndLine) {
  ScratchDir dir;
  const std::string p = dir.file("hand.dump");
  const std::string atoms = "ITEM: ATOMS id type x y z vx\n";  // line 9
  EXPECT_EQ(error_of(dir, std::string(kHeader) + atoms + "1 1 0 0 0 0\n2 1 0 0 0 abc\n"),
            p + ":11: column 'vx' is not a valid number: 'abc'");
  EXPECT_EQ(error_of(dir, std::string(kHeader) + atoms + "1 1 0 0 0 0\n2 1 0 0 0\n"),
            p + ":11: expected 6 fields, found 5");
  EXPECT_EQ(error_of(dir, std::string(kHeader) + atoms + "1 1 0 0 0 0\n"),
            p + ":10: unexpected end of file, expected 2 atom lines, found 1");
  EXPECT_EQ(error_of(dir, std::string(kHeader) + "ITEM: ATOMS type x y z\n1 0 0 0\n2 0 0 0\n"),
            p + ":9: missing required column 'id' in ITEM: ATOMS");
  EXPECT_EQ(error_of(dir, std::string(kHeader) + "ITEM: ATOMS id x z\n1 0 0\n2 0 0\n"),
            p + ":9: missing required column 'y' (or 'yu') in ITEM: ATOMS");
  EXPECT_EQ(error_of(dir, "ITEM: TIMESTEP\nten\n"), p + ":2: TIMESTEP is not a valid number: 'ten'");
  EXPECT_EQ(error_of(dir, "ITEM: TIMESTEP\n1\nITEM: NUMBER OF ATOMS\n1\nITEM: BOX BOUNDS pp pp pp\n0 1\n0\n"),
            p + ":7: expected 2 numbers on a box bounds line, found 1");
  EXPECT_EQ(error_of(dir, "ITEM: TIMESTEP\n1\nITEM: ATOMS id x y z\n"),
            p + ":3: ITEM: ATOMS before ITEM: TIMESTEP, NUMBER OF ATOMS and BOX BOUNDS");
  EXPECT_EQ(error_of(dir, "hello\n"), p + ":1: expected an 'ITEM:' line, found 'hello'");
  const std::string second = std::string(kHeader) + atoms + "1 1 0 0 0 0\n2 1 0 0 0 0\n";
  EXPECT_EQ(error_of(dir, second + second.substr(0, second.find("ITEM: BOX"))),
            p + ":15: unexpected end of file, expected the next ITEM: line of the frame");
  EXPECT_EQ(error_of(dir, second + "\n" + second), "") << "two frames with a blank line between";
  EXPECT_EQ(error_of(dir, ""), "") << "an empty file has no frames";
  // A frame that declares far more atoms than it has lines fails on the missing lines without
  // allocating for the declared count (a fuzz finding: 1e18 atoms asked for std::length_error).
  EXPECT_EQ(error_of(dir, "ITEM: TIMESTEP\n1\nITEM: NUMBER OF ATOMS\n1000000000000000000\nITEM: BOX BOUNDS pp pp pp\n"
                          "0 1\n0 1\n0 1\nITEM: ATOMS id x y z\n1 0 0 0\n"),
            p + ":10: unexpected end of file, expected 1000000000000000000 atom lines, found 1");
}

TEST(LammpsDump, MissingFileThrows) {
  ScratchDir dir;
  EXPECT_THROW(read_lammps_dump(dir.file("absent.dump")), IoError);
  EXPECT_THROW(LammpsDumpWriter(dir.file("no/such/dir/x.dump")), IoError);
}

}  // namespace
}  // namespace demcheck
