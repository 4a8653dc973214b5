// SPDX-License-Identifier: MIT
// LAMMPS dump local contacts: the writer's layout, the bit-exact round trip, branch reconstruction
// from positions (periodic, Lees-Edwards), column mapping, errors with file:line, frame matching by
// TIMESTEP, and (when /usr/bin/lmp exists) real LAMMPS granular output against the Hooke law.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <utility>

#include "core/io/lammps_dump.hpp"
#include "core/io/lammps_local.hpp"
#include "verification/io/io_test_util.hpp"

namespace demcheck {
namespace {

using testing_io::slurp;

using testing_io::bits;
using testing_io::ScratchDir;

std::string write_text(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
  return path;
}

void expect_contacts_identical(const std::vector<SnapshotContact>& a, const std::vector<SnapshotContact>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].i, b[k].i) << "contact " << k;
    EXPECT_EQ(a[k].j, b[k].j) << "contact " << k;
    EXPECT_EQ(bits(a[k].overlap), bits(b[k].overlap)) << "contact " << k;
    for (int c = 0; c < 3; ++c) {
      EXPECT_EQ(bits(a[k].force[c]), bits(b[k].force[c])) << "contact " << k << " force " << c;
      EXPECT_EQ(bits(a[k].branch[c]), bits(b[k].branch[c])) << "contact " << k << " branch " << c;
    }
  }
}

// Two particles (ids 7, 8) in a box periodic in x; one pair contact and one wall contact.
Snapshot small_snapshot() {
  Snapshot s;
  s.step = 42;
  s.time = 0.5;
  s.box.lo = Vec3(-1.0, 0.0, -2.0);
  s.box.length = Vec3(2.0, 1.0, 4.0);
  s.box.periodic[0] = true;
  s.id = {7, 8};
  s.position = {Vec3(-0.9, 0.5, 0.0), Vec3(0.8, 0.5, 0.0)};
  s.velocity = s.omega = {Vec3::Zero(), Vec3::Zero()};
  s.radius = {0.25, 0.25};
  s.mass = {1.0, 1.0};
  s.fixed = {0, 0};
  s.contacts = {{7, 8, Vec3(1.5, 0.0, -0.0), Vec3(0.3, 0.0, 0.0), 0.2},
                {8, -1, Vec3(0.0, 0.0, 2.0), Vec3(0.0, 0.0, 0.1), 0.15}};
  return s;
}

TEST(LammpsLocal, WriterPrintsTheLammpsLayout) {
  ScratchDir dir;
  const std::string path = dir.file("one.local");
  Snapshot s = small_snapshot();
  LammpsLocalWriter(path).append(s);
  EXPECT_EQ(slurp(path),
            "ITEM: TIME\n0.5\nITEM: TIMESTEP\n42\nITEM: NUMBER OF ENTRIES\n2\n"
            "ITEM: BOX BOUNDS pp ff ff\n"
            "-1.0000000000000000e+00 1.0000000000000000e+00\n"
            "0.0000000000000000e+00 1.0000000000000000e+00\n"
            "-2.0000000000000000e+00 2.0000000000000000e+00\n"
            "ITEM: ENTRIES id1 id2 fx fy fz branchx branchy branchz overlap\n"
            "7 8 1.5 0 -0 0.29999999999999999 0 0 0.20000000000000001\n"
            "8 -1 0 0 2 0 0 0.10000000000000001 0.14999999999999999\n");
  s.box.le_offset = -0.75;  // the triclinic lines of LammpsDumpWriter
  s.contacts.clear();
  LammpsLocalWriter(path).append(s);
  EXPECT_EQ(slurp(path),
            "ITEM: TIME\n0.5\nITEM: TIMESTEP\n42\nITEM: NUMBER OF ENTRIES\n0\n"
            "ITEM: BOX BOUNDS xy xz yz pp ff ff\n"
            "-1.7500000000000000e+00 1.0000000000000000e+00 0.0000000000000000e+00\n"
            "0.0000000000000000e+00 1.0000000000000000e+00 -7.5000000000000000e-01\n"
            "-2.0000000000000000e+00 2.0000000000000000e+00 0.0000000000000000e+00\n"
            "ITEM: ENTRIES id1 id2 fx fy fz branchx branchy branchz overlap\n");
  LammpsLocalWriter w(dir.file("closed.local"));
  w.close();
  w.close();
  EXPECT_THROW(w.append(s), IoError);
  EXPECT_THROW(LammpsLocalWriter(dir.file("no/such/dir/x.local")), IoError);
}

TEST(LammpsLocal, RoundTripIsBitIdentical) {
  ScratchDir dir;
  const bool periodic[3] = {true, false, true};
  std::mt19937_64 rng(21);
  std::vector<Snapshot> seq;
  for (std::int64_t k = 0; k < 5; ++k) {  // odd steps carry a Lees-Edwards offset
    Snapshot s = testing_io::random_snapshot(rng, 3, 25, 10 * k, periodic, false);
    for (SnapshotContact& c : s.contacts) {  // random_snapshot draws indices: make them ids
      c.i = s.id[static_cast<std::size_t>(c.i) % s.size()];
      if (c.j >= 0) c.j = s.id[static_cast<std::size_t>(c.j)];
    }
    seq.push_back(std::move(s));
  }
  seq[2].contacts.push_back({seq[2].id[0], -7, Vec3(-0.0, 1e-310, -1e300), Vec3(1e-300, -0.0, 0.5), 4.9e-324});
  const std::string atoms = dir.file("trip.dump"), local = dir.file("trip.local");
  export_lammps(seq, atoms, local);
  const std::vector<Snapshot> back = read_lammps(atoms, local);
  ASSERT_EQ(back.size(), seq.size());
  std::size_t walls = 0;
  for (std::size_t k = 0; k < seq.size(); ++k) {
    SCOPED_TRACE("frame " + std::to_string(k));
    EXPECT_EQ(back[k].step, seq[k].step);
    EXPECT_EQ(back[k].box.le_offset, seq[k].box.le_offset);
    expect_contacts_identical(seq[k].contacts, back[k].contacts);
    for (const SnapshotContact& c : seq[k].contacts) walls += c.j < 0;
  }
  EXPECT_GT(walls, 3u);
  EXPECT_TRUE(read_lammps(atoms, "")[1].contacts.empty());
}

// Pairs placed at a known branch b: x_j = x_i - b, then moved to an image inside the box (the
// image above z shifted by +offset in x). The reader must recover b from the stored positions.
Snapshot pairs_across_faces(std::mt19937_64& rng, double offset, std::vector<Vec3>& expected, int& crossed_z) {
  Snapshot s;
  s.step = 3;
  s.box.lo = Vec3(-2.0, 1.0, -3.0);
  s.box.length = Vec3(4.0, 3.0, 5.0);
  for (bool& p : s.box.periodic) p = true;
  s.box.le_offset = offset;
  std::uniform_real_distribution<double> u(0.0, 1.0), c(-0.45, 0.45);
  const Vec3 lo = s.box.lo, len = s.box.length;
  for (int p = 0; p < 40; ++p) {
    // i near a face or corner half of the time
    Vec3 xi;
    for (int a = 0; a < 3; ++a) xi[a] = lo[a] + len[a] * (p % 2 == 0 ? (u(rng) < 0.5 ? 0.02 : 0.98) : u(rng));
    const Vec3 b(c(rng), c(rng), c(rng));
    Vec3 xj = xi - b;
    const double kz = std::floor((xj.z() - lo.z()) / len.z());
    xj.z() -= kz * len.z();
    xj.x() -= kz * offset;
    crossed_z += kz != 0.0;
    for (int a = 0; a < 2; ++a) xj[a] -= std::floor((xj[a] - lo[a]) / len[a]) * len[a];
    for (const Vec3& x : {xi, xj}) {
      s.id.push_back(static_cast<std::int64_t>(s.id.size() + 1));
      s.position.push_back(x);
      s.radius.push_back(0.3);
    }
    expected.push_back(b);
    s.contacts.push_back({s.id[s.size() - 2], s.id[s.size() - 1], Vec3(1.0, 2.0, 3.0), Vec3::Zero(), 0.0});
  }
  const std::size_t n = s.size();
  s.velocity.assign(n, Vec3::Zero());
  s.omega.assign(n, Vec3::Zero());
  s.mass.assign(n, 1.0);
  s.fixed.assign(n, 0);
  return s;
}

// The frame's contacts as a LAMMPS-style dump local (ids, force, dist or a dummy column; no branch,
// no overlap).
void write_lammps_style(const std::string& path, const Snapshot& s, const std::vector<Vec3>& branch, bool dist) {
  std::ofstream out(path);
  out << "ITEM: TIMESTEP\n"
      << s.step << "\nITEM: NUMBER OF ENTRIES\n"
      << s.contacts.size() << "\nITEM: BOX BOUNDS pp pp pp\n0 1\n0 1\n0 1\nITEM: ENTRIES c_pf[4] c_pid[2] "
      << (dist ? "c_pf[1]" : "c_x") << " c_pf[2] c_pid[1] c_pf[3] \n";
  out.precision(17);
  for (std::size_t k = 0; k < s.contacts.size(); ++k) {
    const SnapshotContact& c = s.contacts[k];
    out << c.force.z() << " " << c.j << " " << (dist ? branch[k].norm() : 99.0) << " " << c.force.x() << " " << c.i
        << " " << c.force.y() << " \n";
  }
}

TEST(LammpsLocal, BranchFromPeriodicAndLeesEdwardsPositions) {
  for (const double offset : {0.0, -2.9, 1.3, 3.7}) {
    SCOPED_TRACE("le_offset " + std::to_string(offset));
    ScratchDir dir;
    std::mt19937_64 rng(5);
    std::vector<Vec3> expected;
    int crossed_z = 0;
    const Snapshot s = pairs_across_faces(rng, offset, expected, crossed_z);
    EXPECT_GE(crossed_z, 8);
    const std::string atoms = dir.file("a.dump"), local = dir.file("c.local");
    LammpsDumpWriter(atoms).append(s);
    write_lammps_style(local, s, expected, offset > 0.0);  // 0 and -2.9: no distance column
    const std::vector<Snapshot> back = read_lammps(atoms, local);
    ASSERT_EQ(back.size(), 1u);
    ASSERT_EQ(back[0].contacts.size(), expected.size());
    for (std::size_t k = 0; k < expected.size(); ++k) {
      const SnapshotContact& c = back[0].contacts[k];
      EXPECT_EQ(c.i, s.contacts[k].i);
      EXPECT_EQ(c.j, s.contacts[k].j);
      EXPECT_EQ(c.force, Vec3(1.0, 2.0, 3.0));
      for (int a = 0; a < 3; ++a) EXPECT_NEAR(c.branch[a], expected[k][a], 1e-12) << "contact " << k << " axis " << a;
      EXPECT_NEAR(c.overlap, 0.6 - expected[k].norm(), 1e-12) << "contact " << k;
    }
  }
}

TEST(LammpsLocal, ColumnsByNameTangentialAddedAndLabel) {
  ScratchDir dir;
  Snapshot s = small_snapshot();
  s.contacts.clear();
  const std::string atoms = dir.file("a.dump");
  LammpsDumpWriter(atoms).append(s);
  const std::string local =
      write_text(dir.file("c.local"),
                 "ITEM: TIMESTEP\n42\nITEM: NUMBER OF CONTACTS\n1\nITEM: BOX BOUNDS pp ff ff\n"
                 "-1 1\n0 1\n-2 2\n"
                 "ITEM: CONTACTS q c_pf[7] c_pf[6] c_pf[5] c_pf[4] c_pf[3] c_pf[2] c_pid[2] c_pid[1]\n"
                 "7 0.25 0.5 0.75 3 2 1 7 8\n");
  std::vector<Snapshot> frames = read_lammps_dump(atoms);
  attach_lammps_contacts(frames, local);
  ASSERT_EQ(frames[0].contacts.size(), 1u);
  const SnapshotContact& c = frames[0].contacts[0];
  EXPECT_EQ(c.i, 8);
  EXPECT_EQ(c.j, 7);
  EXPECT_EQ(c.force, Vec3(1.75, 2.5, 3.25));  // fx fy fz + p1 p2 p3
  EXPECT_NEAR(c.branch.x(), -0.3, 1e-15);     // 0.8 - (-0.9 + 2) across x
  EXPECT_NEAR(c.overlap, 0.2, 1e-15);

  LammpsLocalColumns mine;  // caller's own names
  mine.id1 = {"q"};
  mine.id2 = {"c_pid[1]"};
  mine.force = {{{"c_pf[5]"}, {"c_pf[6]"}, {"c_pf[7]"}}};
  mine.force_tangential = {};
  mine.overlap = {"c_pf[2]"};
  attach_lammps_contacts(frames, local, mine);
  EXPECT_EQ(frames[0].contacts[0].i, 7);
  EXPECT_EQ(frames[0].contacts[0].j, 8);
  EXPECT_EQ(frames[0].contacts[0].force, Vec3(0.75, 0.5, 0.25));
  EXPECT_EQ(frames[0].contacts[0].overlap, 1.0);
}

// The error message of attaching `text` to the small snapshot's frame, or "" when it read.
std::string error_of(const ScratchDir& dir, const std::string& text, const LammpsLocalColumns& cols = {}) {
  const std::string atoms = dir.file("a.dump"), local = dir.file("hand.local");
  LammpsDumpWriter(atoms).append(small_snapshot());
  write_text(local, text);
  std::vector<Snapshot> frames = read_lammps_dump(atoms);
  try {
    attach_lammps_contacts(frames, local, cols);
  } catch (const IoError& e) {
    EXPECT_TRUE(frames[0].contacts.empty()) << "frames changed by a failed read";
    return e.what();
  }
  return "";
}

const char* kHeader =
    "ITEM: TIME\n0.5\nITEM: TIMESTEP\n42\nITEM: NUMBER OF ENTRIES\n2\nITEM: BOX BOUNDS pp ff ff\n"
    "-1 1\n0 1\n-2 2\n";  // lines 1..10

TEST(LammpsLocal, ReaderErrorsNameFileAndLine) {
  ScratchDir dir;
  const std::string p = dir.file("hand.local");
  const std::string h = std::string(kHeader) + "ITEM: ENTRIES c_pid[1] c_pid[2] c_pf[1] c_pf[2] c_pf[3] c_pf[4]\n";
  const std::string ok = "7 8 0.3 1 0 0\n";  // line 12
  EXPECT_EQ(error_of(dir, h + ok + "8 7 0.3 -1 0 0\n"), "");
  const std::pair<std::string, std::string> cases[] = {
      {h + ok + "8 7 0.3 -1 0 x\n", ":13: column 'c_pf[4]' is not a valid number: 'x'"},
      {h + ok + "8 7.5 0.3 -1 0 0\n", ":13: column 'c_pid[2]' is not a valid number: '7.5'"},
      {h + ok + "8 7 0.3 -1 0\n", ":13: expected 6 fields, found 5"},
      {h + ok, ":12: unexpected end of file, expected 2 entry lines, found 1"},
      {h + ok + "8 9 0.3 -1 0 0\n",
       ":13: column 'c_pid[2]': id 9 is not a particle in the per-atom frame at TIMESTEP 42"},
      {h + ok + "8 -1 0.3 -1 0 0\n", ":13: wall contact (id2 = -1) needs branch columns"},
      {h + ok + "8 7 0.5 -1 0 0\n",
       ":13: distance column gives 0.5 but the branch has length 0.29999999999999982 (ids 8 7 in the per-atom frame "
       "at TIMESTEP 42; rows misaligned, or positions printed with too few digits?)"},
      {kHeader + std::string("ITEM: ENTRIES c_pid[2] c_pf[2] c_pf[3] c_pf[4]\n"),
       ":11: missing required column 'id1' or 'c_pid[1]' in ITEM: ENTRIES"},
      {kHeader + std::string("ITEM: ENTRIES id1 id2 fx fz\n"),
       ":11: missing column 'fy' or 'c_pf[3]' in ITEM: ENTRIES"},
      {kHeader + std::string("ITEM: ENTRIES id1 id2 fx fy fz branchx branchz\n"),
       ":11: missing column 'branchy' in ITEM: ENTRIES (the other two of its vector are present)"},
      {kHeader + std::string("ITEM: ENTRIES id1 id2 fx fy fz fx\n"), ":11: duplicate column 'fx' in ITEM: ENTRIES"},
      {"ITEM: TIMESTEP\n42\nITEM: ENTRIES id1\n", ":3: ITEM: ENTRIES before ITEM: NUMBER OF ENTRIES"},
      {"ITEM: TIMESTEP\n42\nITEM: NUMBER OF ENTRIES\n0\nITEM: ENTRIES id1\n",
       ":5: ITEM: ENTRIES before ITEM: TIMESTEP, NUMBER OF ENTRIES and BOX BOUNDS"},
      {"ITEM: TIMESTEP\n42\nITEM: NUMBER OF ENTRIES\n-1\n", ":4: NUMBER OF ENTRIES must not be negative"},
      {"ITEM: TIMESTEP\n4 2\n", ":2: expected one value after ITEM: TIMESTEP, found 2"},
      {"ITEM: TIME\nnow\n", ":2: TIME is not a valid number: 'now'"},
      {"ITEM: TIMESTEP\n42\nITEM: BOX BOUNDS pp pp\n", ":3: expected 3 boundary flags after ITEM: BOX BOUNDS"},
      {"ITEM: TIMESTEP\n42\nITEM: BOX BOUNDS pp pp pp\n0 1\n0 1 2\n",
       ":5: expected 2 numbers on a box bounds line, found 3"},
      {"contacts\n", ":1: expected an 'ITEM:' line, found 'contacts'"},
      {"ITEM: TIMESTEP\n42\n", ":2: unexpected end of file, expected the next ITEM: line of the frame"},
  };
  for (const auto& [text, message] : cases) EXPECT_EQ(error_of(dir, text), p + message) << text;
  LammpsLocalColumns lax;
  lax.distance_tolerance = -1.0;
  EXPECT_EQ(error_of(dir, h + ok + "8 7 0.5 -1 0 0\n", lax), "");
  EXPECT_THROW(read_lammps(dir.file("a.dump"), dir.file("absent.local")), IoError);
}

TEST(LammpsLocal, FramesAreMatchedByTimestep) {
  ScratchDir dir;
  const std::string atoms = dir.file("a.dump"), local = dir.file("c.local");
  std::vector<Snapshot> seq(3, small_snapshot());
  seq[0].step = 0;
  seq[1].step = 10;
  seq[2].step = 10;  // LAMMPS repeats a step when one run follows another
  seq[2].contacts.pop_back();
  export_lammps(seq, atoms, local);
  const std::string text = slurp(local);
  const std::size_t frame1 = text.find("ITEM: TIME\n", 1), frame2 = text.find("ITEM: TIME\n", frame1 + 1);
  // local frames in another order than the per-atom frames: matched by TIMESTEP, repeats in order
  write_text(local, text.substr(frame1, frame2 - frame1) + text.substr(0, frame1) + "\n" + text.substr(frame2));
  std::vector<Snapshot> frames = read_lammps_dump(atoms);
  attach_lammps_contacts(frames, local);
  for (std::size_t k = 0; k < 3; ++k) expect_contacts_identical(seq[k].contacts, frames[k].contacts);

  auto error = [&](const std::string& t) -> std::string {
    write_text(local, t);
    std::vector<Snapshot> f = read_lammps_dump(atoms);
    try {
      attach_lammps_contacts(f, local);
    } catch (const IoError& e) {
      for (const Snapshot& s : f) EXPECT_TRUE(s.contacts.empty());
      return e.what();
    }
    return "";
  };
  const std::size_t lines1 = 13;  // lines of a frame with 2 contacts (12 with 1)
  EXPECT_EQ(error(text.substr(0, frame2)),
            local + ": no dump local frame for the per-atom frame at TIMESTEP 10 (frame 2)");
  EXPECT_EQ(error(text + text.substr(frame1, frame2 - frame1)),
            local + ":" + std::to_string(lines1 + lines1 + 12 + 4) +
                ": more dump local frames than per-atom frames with TIMESTEP 10");
  std::string other = text;
  other.replace(other.find("TIMESTEP\n10"), 11, "TIMESTEP\n11");
  EXPECT_EQ(error(other), local + ":" + std::to_string(lines1 + 4) + ": no per-atom frame with TIMESTEP 11");
}

}  // namespace
}  // namespace demcheck
