// SPDX-License-Identifier: MIT
// The XDMF sidecar: well-formed XML, one grid per frame with the right sizes and times, and the
// HDF5 file referenced relative to the .xmf's folder.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <fstream>
#include <sstream>

#include "core/io/h5md_writer.hpp"
#include "core/io/xdmf.hpp"
#include "verification/io/io_test_util.hpp"

namespace demcheck {
namespace {

using testing_io::slurp;

using testing_io::ScratchDir;

std::vector<Snapshot> write_h5(const std::string& path, std::size_t n, std::size_t frames) {
  const bool periodic[3] = {true, false, true};
  std::mt19937_64 rng(17);
  H5mdMeta meta;
  meta.dimension = 3;
  std::vector<Snapshot> seq;
  H5mdWriter w(path, meta);
  for (std::size_t k = 0; k < frames; ++k) {
    seq.push_back(testing_io::random_snapshot(rng, 3, n, static_cast<std::int64_t>(k), periodic, false));
    w.append(seq.back());
  }
  return seq;
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t c = 0;
  for (std::size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++c;
  return c;
}

TEST(Xdmf, OneGridPerFrameWithSizesAndTimes) {
  ScratchDir dir;
  const std::string h5 = dir.file("traj.h5"), xmf = dir.file("traj.xmf");
  const auto seq = write_h5(h5, 7, 3);
  write_xdmf_sidecar(h5, xmf);
  const std::string x = slurp(xmf);
  EXPECT_EQ(count(x, "<Grid Name=\"frame_"), 3u);
  EXPECT_EQ(count(x, "CollectionType=\"Temporal\""), 1u);
  EXPECT_EQ(count(x, "TopologyType=\"Polyvertex\" NumberOfElements=\"7\""), 3u);
  EXPECT_EQ(count(x, "Dimensions=\"3 7 3\""), 9u) << "position, velocity, omega per frame";
  EXPECT_EQ(count(x, "Dimensions=\"3 7\""), 3u) << "radius per frame";
  EXPECT_EQ(count(x, ">traj.h5:/particles/all/position/value<"), 3u) << "relative file name";
  EXPECT_EQ(count(x, "Name=\"radius\" AttributeType=\"Scalar\""), 3u);
  EXPECT_EQ(count(x, "Name=\"velocity\" AttributeType=\"Vector\""), 3u);
  EXPECT_EQ(count(x, "Name=\"omega\" AttributeType=\"Vector\""), 3u);
  EXPECT_NE(x.find(">2 0 0 1 1 1 1 7 3<"), std::string::npos) << "frame 2 selects row 2";
  for (const Snapshot& s : seq) EXPECT_NE(x.find(fmt::format("<Time Value=\"{:.17g}\"/>", s.time)), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(xmf + ".tmp"));
}

TEST(Xdmf, ParsesAsXml) {
  if (std::system("/usr/bin/python3 -c 'import xml.etree.ElementTree' >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "/usr/bin/python3 not available";
  ScratchDir dir;
  const std::string h5 = dir.file("t.h5"), xmf = dir.file("t.xmf");
  write_h5(h5, 5, 4);
  write_xdmf_sidecar(h5, xmf);
  std::string out;
  const std::string cmd =
      "/usr/bin/python3 -c \"import sys, xml.etree.ElementTree as E; r = E.parse(sys.argv[1]).getroot(); "
      "g = r.find('Domain/Grid'); print(len(g.findall('Grid')), g.find('Grid/Topology').get('NumberOfElements'))\" " +
      xmf + " 2>&1";
  ASSERT_EQ(testing_io::run_command(cmd, &out), 0) << out;
  EXPECT_EQ(out, "4 5\n");
}

TEST(Xdmf, ReferencesTheH5FileRelativeToTheXmfFolder) {
  ScratchDir dir;
  std::filesystem::create_directories(dir.path() / "views" / "deep");
  const std::string h5 = dir.file("run & co.h5"), xmf = (dir.path() / "views" / "deep" / "t.xmf").string();
  write_h5(h5, 2, 1);
  write_xdmf_sidecar(h5, xmf);
  const std::string x = slurp(xmf);
  EXPECT_NE(x.find(">../../run &amp; co.h5:/particles/all/position/value<"), std::string::npos) << x;
}

TEST(Xdmf, ReplacesAnExistingSidecarAndFailsCleanly) {
  ScratchDir dir;
  const std::string h5 = dir.file("a.h5"), xmf = dir.file("a.xmf");
  write_h5(h5, 3, 1);
  std::ofstream(xmf) << "old";
  write_xdmf_sidecar(h5, xmf);
  EXPECT_EQ(count(slurp(xmf), "<Grid Name=\"frame_"), 1u);
  write_h5(h5, 3, 2);
  write_xdmf_sidecar(h5, xmf);
  EXPECT_EQ(count(slurp(xmf), "<Grid Name=\"frame_"), 2u);
  EXPECT_THROW(write_xdmf_sidecar(dir.file("missing.h5"), dir.file("m.xmf")), IoError);
  EXPECT_FALSE(std::filesystem::exists(dir.file("m.xmf")));
  EXPECT_THROW(write_xdmf_sidecar(h5, dir.file("no/such/folder/x.xmf")), IoError);
}

}  // namespace
}  // namespace demcheck
