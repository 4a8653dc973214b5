// SPDX-License-Identifier: MIT
// The H5MD layout as other tools see it: hard-linked step/time, the /h5md metadata and box
// attributes, and the files read by h5py (Debian's /usr/bin/python3) and h5dump.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "core/io/hdf5_handle.hpp"
#include "core/io/h5md_reader.hpp"
#include "core/io/h5md_writer.hpp"
#include "verification/io/io_test_util.hpp"

namespace demcheck {
namespace {

using testing_io::ScratchDir;

std::vector<Snapshot> write_sample(const std::string& path, std::size_t n, std::size_t frames) {
  const bool periodic[3] = {true, false, true};
  std::mt19937_64 rng(99);
  H5mdMeta meta;
  meta.dimension = 3;
  meta.scene_text = "scene: layout\n";
  meta.provenance = {{"seed", "1"}};
  meta.creator_version = "9.9";
  std::vector<Snapshot> seq;
  H5mdWriter w(path, meta);
  for (std::size_t k = 0; k < frames; ++k) {
    seq.push_back(testing_io::random_snapshot(rng, 3, n, static_cast<std::int64_t>(k * 100), periodic, false));
    w.append(seq.back());
  }
  return seq;
}

struct ObjectInfo {
  std::string address;
  unsigned links = 0;
};

ObjectInfo object_info(hid_t f, const std::string& path) {
  ObjectInfo out;
#if H5_VERSION_GE(1, 12, 0)
  H5O_info2_t info;
  if (H5Oget_info_by_name3(f, path.c_str(), &info, H5O_INFO_BASIC, H5P_DEFAULT) < 0) return out;
  char* s = nullptr;
  H5Otoken_to_str(f, &info.token, &s);
  out.address = s != nullptr ? s : "";
  H5free_memory(s);
#else
  H5O_info_t info;
  if (H5Oget_info_by_name(f, path.c_str(), &info, H5P_DEFAULT) < 0) return out;
  out.address = std::to_string(info.addr);
#endif
  out.links = info.rc;
  return out;
}

TEST(H5mdLayout, StepAndTimeAreHardLinkedToPosition) {
  ScratchDir dir;
  const std::string path = dir.file("links.h5");
  write_sample(path, 5, 2);
  h5::File f = h5::open_file(path);
  const std::string all = "/particles/all/";
  for (const char* which : {"step", "time"}) {
    const ObjectInfo pos = object_info(f.id(), all + "position/" + which);
    ASSERT_FALSE(pos.address.empty());
    EXPECT_EQ(pos.links, 11u) << which << ": position + 6 particle elements + 4 box elements";
    for (const char* el : {"velocity", "omega", "radius", "mass", "id", "fixed", "box/edges", "box/offset",
                           "box/lees_edwards_offset", "box/lees_edwards_velocity"})
      EXPECT_EQ(object_info(f.id(), all + el + "/" + which).address, pos.address) << el << "/" << which;
  }
  EXPECT_NE(object_info(f.id(), all + "position/step").address, object_info(f.id(), all + "position/time").address);
  EXPECT_NE(object_info(f.id(), all + "position/value").address, object_info(f.id(), all + "velocity/value").address);
}

// A frame larger than 1 MiB is chunked along the particles (core/io/hdf5_handle.cpp): the filter
// pipeline and the chunk cache each hold a chunk, so whole-frame chunks of 1e6 positions cost
// 48 MB of a run's peak. 50 000 positions (1.2 MB a frame) make chunks of 43 690 rows of 3, and
// every value reads back.
TEST(H5mdLayout, LargeFramesAreChunkedAlongTheParticles) {
  ScratchDir dir("h5md_chunks");
  const std::string path = (dir.path() / "big.h5").string();
  const std::vector<Snapshot> seq = write_sample(path, 50000, 2);
  h5::File f = h5::open_file(path);
  h5::Dataset d = h5::open_dataset(f.id(), "/particles/all/position/value");
  const hid_t dcpl = H5Dget_create_plist(d.id());
  hsize_t chunk[3] = {0, 0, 0};
  ASSERT_EQ(H5Pget_chunk(dcpl, 3, chunk), 3);
  H5Pclose(dcpl);
  EXPECT_EQ(chunk[0], 1u);
  EXPECT_EQ(chunk[1], 1024u * 1024u / 24u);
  EXPECT_EQ(chunk[2], 3u);
  H5mdReader r(path);
  ASSERT_EQ(r.frames(), 2u);
  EXPECT_EQ(r.read(1).position, seq[1].position);
  EXPECT_EQ(r.read(1).velocity, seq[1].velocity);
}

TEST(H5mdLayout, MetadataAndBoxAttributes) {
  ScratchDir dir;
  const std::string path = dir.file("meta.h5");
  write_sample(path, 4, 1);
  h5::File f = h5::open_file(path);
  EXPECT_EQ(h5::read_int_attribute(h5::open_group(f.id(), "/h5md").id(), "version"), (std::vector<int>{1, 1}));
  EXPECT_EQ(h5::read_string_attribute(h5::open_group(f.id(), "/h5md/author").id(), "name").at(0), "demcheck");
  h5::Group creator = h5::open_group(f.id(), "/h5md/creator");
  EXPECT_EQ(h5::read_string_attribute(creator.id(), "name").at(0), "demcheck");
  EXPECT_EQ(h5::read_string_attribute(creator.id(), "version").at(0), "9.9");
  h5::Group box = h5::open_group(f.id(), "/particles/all/box");
  EXPECT_EQ(h5::read_int_attribute(box.id(), "dimension"), std::vector<int>{3});
  EXPECT_EQ(h5::read_string_attribute(box.id(), "boundary"), (std::vector<std::string>{"periodic", "none", "periodic"}));
  h5::Group params = h5::open_group(f.id(), "/parameters");
  EXPECT_EQ(h5::read_int_attribute(params.id(), "dimension"), std::vector<int>{3});
  EXPECT_EQ(h5::read_string_dataset(f.id(), "/parameters/scene"), "scene: layout\n");
  EXPECT_TRUE(h5::exists(f.id(), "/observables"));
  EXPECT_EQ(h5::shape(h5::open_dataset(f.id(), "/particles/all/position/value")), (std::vector<hsize_t>{1, 4, 3}));
  EXPECT_EQ(h5::shape(h5::open_dataset(f.id(), "/particles/all/box/edges/value")), (std::vector<hsize_t>{1, 3}));
  EXPECT_EQ(h5::shape(h5::open_dataset(f.id(), "/contacts/offset")), (std::vector<hsize_t>{2}));
}

TEST(H5mdLayout, ErrorsNameFileAndPath) {
  ScratchDir dir;
  const std::string path = dir.file("where.h5");
  write_sample(path, 3, 1);
  h5::File f = h5::open_file(path);
  try {
    h5::open_dataset(f.id(), "/particles/all/nothing/value");
    FAIL() << "opening a missing dataset must throw";
  } catch (const IoError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path + ":/particles/all/nothing/value: ", 0), 0u) << e.what();
  }
}

bool python_has_h5py() {
  return std::system("/usr/bin/python3 -c 'import h5py' >/dev/null 2>&1") == 0;
}

TEST(H5mdLayout, ReadableByH5py) {
  if (!python_has_h5py()) GTEST_SKIP() << "/usr/bin/python3 lacks h5py";
  ScratchDir dir;
  const std::string path = dir.file("h5py.h5");
  const auto seq = write_sample(path, 6, 3);
  const std::string script =
      "import h5py, sys\n"
      "f = h5py.File(sys.argv[1], 'r')\n"
      "v = f['particles/all/position/value']\n"
      "print(v.shape[0], v.shape[1], v.shape[2])\n"
      "print(' '.join(repr(float(x)) for x in v[2].ravel()))\n"
      "print(' '.join(f['particles/all/box'].attrs['boundary']))\n"
      "print(f['particles/all/velocity/step'] == f['particles/all/position/step'])\n";
  const std::string script_path = dir.file("read.py");
  std::ofstream(script_path) << script;
  std::string out;
  ASSERT_EQ(testing_io::run_command("/usr/bin/python3 " + script_path + " " + path, &out), 0) << out;
  std::istringstream in(out);
  std::size_t t = 0, n = 0, d = 0;
  in >> t >> n >> d;
  EXPECT_EQ(t, 3u);
  EXPECT_EQ(n, 6u);
  EXPECT_EQ(d, 3u);
  for (std::size_t q = 0; q < n; ++q)
    for (int c = 0; c < 3; ++c) {
      std::string word;
      in >> word;
      EXPECT_EQ(testing_io::bits(std::strtod(word.c_str(), nullptr)), testing_io::bits(seq[2].position[q][c]))
          << "particle " << q << " component " << c << ": h5py says " << word;
    }
  std::string b0, b1, b2, same;
  in >> b0 >> b1 >> b2 >> same;
  EXPECT_EQ(b0 + " " + b1 + " " + b2, "periodic none periodic");
  EXPECT_EQ(same, "True") << "h5py sees velocity/step and position/step as the same object";
}

TEST(H5mdLayout, H5dumpReadsTheHeader) {
  if (std::system("command -v h5dump >/dev/null 2>&1") != 0) GTEST_SKIP() << "h5dump not installed";
  ScratchDir dir;
  const std::string path = dir.file("dump.h5");
  write_sample(path, 4, 2);
  std::string out;
  ASSERT_EQ(testing_io::run_command("h5dump -H " + path + " 2>&1", &out), 0) << out;
  EXPECT_NE(out.find("GROUP \"position\""), std::string::npos) << out;
  EXPECT_NE(out.find("DATASPACE  SIMPLE { ( 2, 4, 3 ) / ( H5S_UNLIMITED, 4, 3 ) }"), std::string::npos) << out;
  EXPECT_NE(out.find("HARDLINK"), std::string::npos) << "h5dump reports the shared step/time";
}

}  // namespace
}  // namespace demcheck
