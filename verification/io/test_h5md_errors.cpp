// SPDX-License-Identifier: MIT
// Damaged H5MD files: the reader throws IoError naming the file, the dataset and what it expected,
// and tolerates only the one benign damage a killed writer can leave (a torn last frame).
#include <gtest/gtest.h>

#include <fstream>
#include <functional>

#include "core/io/hdf5_handle.hpp"
#include "core/io/h5md_reader.hpp"
#include "core/io/h5md_writer.hpp"
#include "verification/io/io_test_util.hpp"

namespace demcheck {
namespace {

using testing_io::ScratchDir;

constexpr std::size_t kN = 12;
constexpr std::size_t kFrames = 3;

// A valid three-frame file, then `damage` applied to it through the raw HDF5 API.
std::string damaged_file(const ScratchDir& dir, const std::function<void(hid_t)>& damage) {
  const std::string path = dir.file("damaged.h5");
  const bool periodic[3] = {true, false, true};
  std::mt19937_64 rng(3);
  H5mdMeta meta;
  meta.dimension = 3;
  {
    H5mdWriter w(path, meta);
    for (std::size_t k = 0; k < kFrames; ++k) {
      Snapshot s = testing_io::random_snapshot(rng, 3, kN, static_cast<std::int64_t>(k), periodic, false);
      if (s.contacts.size() < 2) s.contacts.resize(2);
      w.append(s);
    }
  }
  h5::File f = h5::open_file(path, /*writable=*/true);
  damage(f.id());
  return path;
}

// The reader's error for `path`, or "" when it opened and read every frame.
std::string reader_error(const std::string& path) {
  try {
    read_h5md(path);
  } catch (const IoError& e) {
    return e.what();
  }
  return "";
}

void shrink(hid_t f, const char* path, hsize_t rows) {
  h5::Dataset ds = h5::open_dataset(f, path);
  std::vector<hsize_t> d = h5::shape(ds);
  d[0] = rows;
  ASSERT_GE(H5Dset_extent(ds.id(), d.data()), 0);
}

TEST(H5mdErrors, MissingFileNamesIt) {
  ScratchDir dir;
  const std::string path = dir.file("nowhere.h5");
  const std::string msg = reader_error(path);
  EXPECT_NE(msg.find(path), std::string::npos) << msg;
}

TEST(H5mdErrors, NotAnHdf5FileNamesIt) {
  ScratchDir dir;
  const std::string path = dir.file("text.h5");
  std::ofstream(path) << "ITEM: TIMESTEP\n0\n";
  const std::string msg = reader_error(path);
  EXPECT_NE(msg.find(path), std::string::npos) << msg;
  EXPECT_NE(msg.find("HDF5"), std::string::npos) << msg;
}

TEST(H5mdErrors, TruncatedFileIsAnIoError) {
  ScratchDir dir;
  const std::string good = damaged_file(dir, [](hid_t) {});
  const std::string cut = dir.file("cut.h5");
  const auto size = std::filesystem::file_size(good);
  std::filesystem::copy_file(good, cut);
  std::filesystem::resize_file(cut, size / 2);
  const std::string msg = reader_error(cut);
  EXPECT_NE(msg.find(cut), std::string::npos) << msg;
}

TEST(H5mdErrors, CorruptChunkNamesTheDataset) {
  ScratchDir dir;
  haddr_t chunk = HADDR_UNDEF;
  const std::string path = damaged_file(dir, [&](hid_t f) {
    h5::Dataset ds = h5::open_dataset(f, "/particles/all/velocity/value");
    const hsize_t origin[3] = {0, 0, 0};
    unsigned filters = 0;
    hsize_t size = 0;
    ASSERT_GE(H5Dget_chunk_info_by_coord(ds.id(), origin, &filters, &chunk, &size), 0);
    ASSERT_GT(size, 16u);
  });
  ASSERT_NE(chunk, HADDR_UNDEF);
  {
    std::fstream io(path, std::ios::in | std::ios::out | std::ios::binary);
    io.seekg(static_cast<std::streamoff>(chunk + 9));
    const char c = static_cast<char>(io.get() ^ 0x5a);
    io.seekp(static_cast<std::streamoff>(chunk + 9));
    io.put(c);
  }
  H5mdReader r(path);  // the layout is intact
  try {
    r.read(0);
    FAIL() << "a flipped byte in a velocity chunk must be detected";
  } catch (const IoError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(path + ":/particles/all/velocity/value"), std::string::npos) << msg;
    EXPECT_NE(msg.find("(HDF5: "), std::string::npos) << msg;
  }
}

TEST(H5mdErrors, MissingDatasetNamesIt) {
  ScratchDir dir;
  const std::string path = damaged_file(dir, [](hid_t f) {
    ASSERT_GE(H5Ldelete(f, "/particles/all/velocity/value", H5P_DEFAULT), 0);
  });
  const std::string msg = reader_error(path);
  EXPECT_NE(msg.find(path + ":/particles/all/velocity/value"), std::string::npos) << msg;
  EXPECT_NE(msg.find("expected a dataset"), std::string::npos) << msg;
}

TEST(H5mdErrors, MissingPositionStepNamesIt) {
  ScratchDir dir;
  const std::string path = damaged_file(dir, [](hid_t f) {
    ASSERT_GE(H5Ldelete(f, "/particles/all/position/step", H5P_DEFAULT), 0);
  });
  EXPECT_NE(reader_error(path).find("/particles/all/position/step"), std::string::npos) << reader_error(path);
}

TEST(H5mdErrors, TruncatedDatasetNamesItAndTheRowCount) {
  ScratchDir dir;
  const std::string path = damaged_file(dir, [](hid_t f) { shrink(f, "/particles/all/omega/value", 1); });
  const std::string msg = reader_error(path);
  EXPECT_NE(msg.find("/particles/all/omega/value"), std::string::npos) << msg;
  EXPECT_NE(msg.find("[>=3][12][3]"), std::string::npos) << msg;
  EXPECT_NE(msg.find("[1][12][3]"), std::string::npos) << msg;
}

TEST(H5mdErrors, WrongShapeNamesIt) {
  ScratchDir dir;
  const std::string path = damaged_file(dir, [](hid_t f) {
    ASSERT_GE(H5Ldelete(f, "/particles/all/radius/value", H5P_DEFAULT), 0);
    h5::Group g = h5::open_group(f, "/particles/all/radius");
    h5::Dataset ds = h5::create_extensible(g.id(), "value", h5::Type::Float64, {kN + 1});
    std::vector<double> rows(kFrames * (kN + 1), 1.0);
    h5::append_rows(ds, rows.data(), kFrames);
  });
  const std::string msg = reader_error(path);
  EXPECT_NE(msg.find("/particles/all/radius/value"), std::string::npos) << msg;
  EXPECT_NE(msg.find("expected shape [>=3][12]"), std::string::npos) << msg;
}

TEST(H5mdErrors, DecreasingContactOffsetsNameTheOffsetDataset) {
  ScratchDir dir;
  const std::string path = damaged_file(dir, [](hid_t f) {
    h5::Dataset ds = h5::open_dataset(f, "/contacts/offset");
    std::vector<std::int64_t> off(kFrames + 1);
    h5::read_rows(ds, 0, kFrames + 1, off.data());
    off[2] = off[1] - 1;
    ASSERT_GE(H5Dwrite(ds.id(), H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, off.data()), 0);
  });
  const std::string msg = reader_error(path);
  EXPECT_NE(msg.find("/contacts/offset"), std::string::npos) << msg;
  EXPECT_NE(msg.find("non-decreasing"), std::string::npos) << msg;
}

TEST(H5mdErrors, OffsetsPastTheContactRowsNameTheContactDataset) {
  ScratchDir dir;
  const std::string path = damaged_file(dir, [](hid_t f) { shrink(f, "/contacts/force", 1); });
  const std::string msg = reader_error(path);
  EXPECT_NE(msg.find("/contacts/force"), std::string::npos) << msg;
  EXPECT_NE(msg.find("expected shape"), std::string::npos) << msg;
}

TEST(H5mdErrors, ShortOffsetDatasetNamesIt) {
  ScratchDir dir;
  const std::string path = damaged_file(dir, [](hid_t f) { shrink(f, "/contacts/offset", kFrames); });
  const std::string msg = reader_error(path);
  EXPECT_NE(msg.find("/contacts/offset"), std::string::npos) << msg;
  EXPECT_NE(msg.find("[>=4]"), std::string::npos) << msg;
}

TEST(H5mdErrors, BadBoundaryAttributeNamesIt) {
  ScratchDir dir;
  const std::string path = damaged_file(dir, [](hid_t f) {
    h5::Group box = h5::open_group(f, "/particles/all/box");
    h5::write_attribute(box.id(), "boundary", std::vector<std::string>{"periodic", "wrap", "none"});
  });
  const std::string msg = reader_error(path);
  EXPECT_NE(msg.find("/particles/all/box@boundary"), std::string::npos) << msg;
  EXPECT_NE(msg.find("wrap"), std::string::npos) << msg;
}

TEST(H5mdErrors, TornLastFrameIsIgnored) {
  ScratchDir dir;
  // What a writer killed inside append() leaves: some datasets one row longer than position/step.
  const std::string path = damaged_file(dir, [](hid_t f) {
    h5::Dataset ds = h5::open_dataset(f, "/particles/all/position/value");
    std::vector<double> row(kN * 3, 9.0);
    h5::append_rows(ds, row.data(), 1);
    h5::Dataset off = h5::open_dataset(f, "/contacts/offset");
    const std::int64_t past = 1000;
    h5::append_rows(off, &past, 1);
  });
  EXPECT_EQ(reader_error(path), "");
  EXPECT_EQ(H5mdReader(path).frames(), kFrames);
}

TEST(H5mdErrors, ContactStepsMustMatchParticleSteps) {
  ScratchDir dir;
  const std::string path = damaged_file(dir, [](hid_t f) {
    h5::Dataset ds = h5::open_dataset(f, "/contacts/step");
    const std::vector<std::int64_t> wrong{0, 5, 2};
    ASSERT_GE(H5Dwrite(ds.id(), H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, wrong.data()), 0);
  });
  const std::string msg = reader_error(path);
  EXPECT_NE(msg.find("/contacts/step"), std::string::npos) << msg;
}

}  // namespace
}  // namespace demcheck
