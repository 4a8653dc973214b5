// SPDX-License-Identifier: MIT
// LAMMPS 2D Lees-Edwards dumps: the box's xy tilt (gradient y) is read as the offset, its gradient
// marked y until lammps_xy_to_xz maps it to the core's z; a pair seen through the sheared image
// gets its branch from the xy tilt, and when the distance column says the ghost sat at the tilt
// of the step's start (fix deform moves the box on before the dump) the branch's x shift is fitted
// to that distance. Two tilts at once, or yz, are refused.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include <fmt/format.h>

#include "core/io/lammps_local.hpp"
#include "core/lammps/translate.hpp"
#include "verification/io/io_test_util.hpp"

namespace demcheck {
namespace {

using testing_io::ScratchDir;

// Box 10 x 10 (x, y), tilt `tilt`; grain 1 near the top, grain 2 near the bottom, in contact through
// the image above y: x_2 + L_y e_y + tilt e_x is at distance 0.95 from x_1 when the image sat at
// `tilt_ghost`.
struct Case {
  std::string atoms, local;
};

Case write_case(const ScratchDir& dir, double xy, double tilt_ghost, double xz = 0) {
  const double x1 = 3.0, y1 = 9.8, y2 = 0.3;
  // ghost of 2 at (x2 + tilt_ghost, y2 + 10): x2 such that |x1 - ghost| = 0.95 with dy = -0.5
  const double dy = y1 - (y2 + 10.0), dx = std::sqrt(0.95 * 0.95 - dy * dy);
  const double x2 = x1 - dx - tilt_ghost;
  // LAMMPS's bounding box: xlo_bound = xlo + min(0, xy, xz, xy + xz), xhi likewise with max
  const double lo = std::min({0.0, xy, xz, xy + xz}), hi = 10 + std::max({0.0, xy, xz, xy + xz});
  Case c{dir.file("a.dump"), dir.file("c.dump")};
  std::ofstream(c.atoms) << "ITEM: TIMESTEP\n5\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS xy xz yz pp pp pp\n"
                         << fmt::format("{:.17g} {:.17g} {:.17g}\n0 10 {:.17g}\n-0.5 0.5 0\n", lo, hi, xy, xz)
                         << "ITEM: ATOMS id type radius mass x y z vx vy vz\n"
                         << fmt::format("1 1 0.5 1 {:.17g} {} 0 0 0 0\n2 1 0.5 1 {:.17g} {} 0 0 0 0\n", x1, y1, x2, y2);
  std::ofstream(c.local) << "ITEM: TIMESTEP\n5\nITEM: NUMBER OF ENTRIES\n1\nITEM: BOX BOUNDS xy xz yz pp pp pp\n"
                         << "0 10 0\n0 10 0\n-0.5 0.5 0\n"
                         << "ITEM: ENTRIES c_pid[1] c_pid[2] c_pf[1] c_pf[2] c_pf[3] c_pf[4]\n"
                         << "1 2 0.95 1 0 0\n";
  return c;
}

TEST(LammpsTilt2d, XyTiltIsTheOffsetWithItsGradientAlongY) {
  ScratchDir dir;
  const Case c = write_case(dir, 2.5, 2.5);
  std::vector<Snapshot> f = read_lammps(c.atoms, c.local);
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].box.le_offset, 2.5);
  EXPECT_EQ(f[0].box.le_gradient, 1);
  ASSERT_EQ(f[0].contacts.size(), 1u);
  EXPECT_NEAR(f[0].contacts[0].branch.norm(), 0.95, 1e-12);
  EXPECT_NEAR(f[0].contacts[0].branch.y(), -0.5, 1e-12);  // through the image above y
  lammps_xy_to_xz(f[0]);
  EXPECT_EQ(f[0].box.le_gradient, 2);
  EXPECT_NEAR(f[0].contacts[0].branch.z(), -0.5, 1e-12);
}

TEST(LammpsTilt2d, ALaggingImageIsFittedToTheDistanceColumn) {
  ScratchDir dir;
  // the dump's tilt is one step of a fix deform ahead of the ghost's (3.2 * 6.4e-4)
  const Case c = write_case(dir, 2.5 + 0.002048, 2.5);
  std::vector<Snapshot> f = read_lammps(c.atoms, c.local);
  ASSERT_EQ(f[0].contacts.size(), 1u);
  EXPECT_NEAR(f[0].contacts[0].branch.norm(), 0.95, 1e-12);
  EXPECT_NEAR(f[0].contacts[0].overlap, 0.05, 1e-12);
  // a shift of more than a tenth of the contact is a misaligned file, not a lag
  const Case far = write_case(dir, 2.5 + 0.3, 2.5);
  EXPECT_THROW(read_lammps(far.atoms, far.local), IoError);
}

TEST(LammpsTilt2d, TwoTiltsOrYzAreRefused) {
  ScratchDir dir;
  const Case c = write_case(dir, 1.5, 1.5, 0.5);
  try {
    read_lammps(c.atoms, c.local);
    FAIL() << "xy and xz together";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("one tilt factor at most"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace demcheck
