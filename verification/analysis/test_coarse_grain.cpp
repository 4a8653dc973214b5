// SPDX-License-Identifier: MIT
// Exact identities of the coarse-graining (verification.md section 4): they hold per frame for
// every kernel width and spacing, on periodic, Lees-Edwards and bounded boxes, on 1D layers and on
// 2D and 3D grids. Expected values are sums over the grains and contacts made here.
#include <gtest/gtest.h>

#include "core/analysis/coarse_grain.hpp"
#include "verification/analysis/cg_test_util.hpp"

using namespace demcheck;
using namespace demcheck::test;

namespace {

struct Case {
  const char* name;
  int dimension;
  std::array<bool, 3> axes;
  bool periodic_z;
  double le_offset;
};

const Case kCases[] = {
    {"3D grid, periodic", 3, {true, true, true}, true, 0.0},
    {"3D grid, Lees-Edwards", 3, {true, true, true}, true, 2.7},
    {"z layers, Lees-Edwards", 3, {false, false, true}, true, 5.1},
    {"x-z grid, Lees-Edwards", 3, {true, false, true}, true, 1.3},
    {"2D x-z grid, periodic", 2, {true, false, true}, true, 0.0},
    {"2D z layers, Lees-Edwards", 2, {false, false, true}, true, 3.3},
    {"2D x-z grid, bounded z", 2, {true, false, true}, false, 0.0},
    {"3D z layers, bounded z", 3, {false, false, true}, false, 0.0},
};
const double kWidths[] = {0.3, 1.0, 2.5};

Snapshot make(const Case& c, unsigned seed) {
  SnapOptions o;
  o.dimension = c.dimension;
  o.n = c.dimension == 3 ? 300 : 150;
  if (c.dimension == 2) o.length = Vec3(14, 1.0, 12);
  o.periodic[2] = c.periodic_z;
  o.le_offset = c.le_offset;
  o.le_velocity = c.le_offset != 0 ? 0.9 : 0.0;
  o.seed = seed;
  return random_snapshot(o);
}

// On a bounded axis the grid must hold every kernel whole for the integrals to be exact.
// Cells no wider than half a kernel width (0.45 for the narrow ones): the identities hold for any
// spacing, and wide kernels on fine 3D grids only cost time.
GridSpec grid_for(const Snapshot& s, const Case& c, double w) {
  const double h = std::max(0.45, 0.5 * w);
  GridSpec g = full_grid(s, c.axes, w, h);
  if (!c.periodic_z) {
    g.lo.z() -= g.cutoff * w + 1.0;
    g.hi.z() += g.cutoff * w + 1.0;
    g.cells[2] = int(std::ceil((g.hi.z() - g.lo.z()) / h));
  }
  return g;
}

}  // namespace

// Sum of rho over the cells times the cell volume equals the total mass; likewise the volume
// fraction integrates to the grains' volume (3D) or 2/3 of their area times the slab (2D).
// Tolerance 1e-12 relative: a few hundred terms of double round-off per cell.
TEST(CoarseGrain, MassAndVolumeIntegralsAreExactForEveryWidth) {
  for (const Case& c : kCases)
    for (double w : kWidths) {
      const Snapshot s = make(c, 3);
      CoarseGrainOptions o;
      o.grid = grid_for(s, c, w);
      const Fields f = coarse_grain({s}, o);
      const double dv = cell_volume(o.grid, s.box);
      double mass = 0, vol = 0, mass_cg = 0, vol_cg = 0;
      for (std::size_t i = 0; i < s.size(); ++i) {
        mass += s.mass[i];
        const double d = 2 * s.radius[i];
        vol += c.dimension == 3 ? M_PI * d * d * d / 6 : M_PI * d * d / 6 * s.box.length.y();
      }
      for (std::size_t k = 0; k < f.rho.size(); ++k) {
        mass_cg += f.rho[k] * dv;
        vol_cg += f.phi[k] * dv;
      }
      EXPECT_NEAR(mass_cg / mass, 1.0, 1e-12) << c.name << ", w = " << w;
      EXPECT_NEAR(vol_cg / vol, 1.0, 1e-12) << c.name << ", w = " << w;
    }
}

// Love-Weber: the volume integral of P^c equals sum_c f_c (x) b_c, component by component.
// Tolerance 1e-12 of the largest component (round-off of the quadrature sums).
TEST(CoarseGrain, VirialIdentityIsExactForEveryWidth) {
  for (const Case& c : kCases)
    for (double w : kWidths) {
      const Snapshot s = make(c, 5);
      ASSERT_GT(s.contacts.size(), 50u) << c.name;
      CoarseGrainOptions o;
      o.grid = grid_for(s, c, w);
      const Fields f = coarse_grain({s}, o);
      Mat3 expected = Mat3::Zero(), integral = Mat3::Zero();
      for (const auto& ct : s.contacts) expected += ct.force * ct.branch.transpose();
      for (const Mat3& p : f.contact_stress) integral += p * cell_volume(o.grid, s.box);
      EXPECT_LT((integral - expected).cwiseAbs().maxCoeff(), 1e-12 * expected.cwiseAbs().maxCoeff())
          << c.name << ", w = " << w << "\nexpected\n" << expected << "\ngot\n" << integral;
    }
}

// Wall contacts (j < 0, branch from the centre to the contact point) enter the same way.
TEST(CoarseGrain, WallContactsEnterTheVirial) {
  const Case c = kCases[7];
  Snapshot s = make(c, 9);
  s.contacts.clear();
  for (std::size_t i = 0; i < 20; ++i) {
    SnapshotContact ct;
    ct.i = s.id[i];
    ct.j = -1;
    ct.branch = Vec3(0, 0, s.radius[i]);
    ct.force = Vec3(0.1 * i, 0, 1.0 + i);
    s.contacts.push_back(ct);
  }
  CoarseGrainOptions o;
  o.grid = grid_for(s, c, 0.7);
  const Fields f = coarse_grain({s}, o);
  Mat3 expected = Mat3::Zero(), integral = Mat3::Zero();
  for (const auto& ct : s.contacts) expected += ct.force * ct.branch.transpose();
  for (const Mat3& p : f.contact_stress) integral += p * cell_volume(o.grid, s.box);
  EXPECT_LT((integral - expected).cwiseAbs().maxCoeff(), 1e-12 * expected.cwiseAbs().maxCoeff());
}

// A grain's kernel is a normalised Gaussian: on a fine 1D grid the density of one grain at z0
// matches m exp(-(z - z0)^2 / 2w^2) / (sqrt(2 pi) w erf(3/sqrt2) A) at the cell centres, up to the
// cell-averaging error w''h^2/24 (h = w/20: 1e-3 of the peak).
TEST(CoarseGrain, OneGrainGivesTheTruncatedGaussian) {
  Snapshot s;
  s.dimension = 3;
  s.box.length = Vec3(2, 3, 20);
  s.id = {7};
  s.position = {Vec3(1, 1, 9.3)};
  s.velocity = {Vec3(0.5, 0, 0)};
  s.omega = {Vec3::Zero()};
  s.radius = {0.5};
  s.mass = {2.0};
  s.fixed = {0};
  CoarseGrainOptions o;
  o.grid.lo = Vec3(0, 0, 0);
  o.grid.hi = Vec3(2, 3, 20);
  o.grid.cells = {1, 1, 400};
  o.grid.width = Vec3(1, 1, 1.0);
  const Fields f = coarse_grain({s}, o);
  const double norm = 2.0 / (std::sqrt(2 * M_PI) * std::erf(3 / std::sqrt(2.0)) * 6.0);
  for (std::size_t k = 0; k < f.rho.size(); ++k) {
    const double z = o.grid.center(k).z(), dz = z - 9.3;
    const double expected = std::fabs(dz) < 2.9 ? norm * std::exp(-dz * dz / 2) : 0.0;
    if (std::fabs(std::fabs(dz) - 3.0) < 0.1) continue;  // the cell holding the cut-off
    EXPECT_NEAR(f.rho[k], expected, 1e-3 * norm) << "z = " << z;
  }
  EXPECT_NEAR(f.velocity[180].x(), 0.5, 1e-15);
}

// Bad grids are refused with a message naming the axis.
TEST(CoarseGrain, BadGridsAreRefused) {
  CoarseGrainOptions o;
  o.grid.cells = {1, 1, 0};
  EXPECT_THROW(CoarseGrainer{o}, std::invalid_argument);
  o.grid.cells = {1, 1, 10};
  o.grid.width.z() = 0;
  EXPECT_THROW(CoarseGrainer{o}, std::invalid_argument);
  o.grid.width.z() = 1;
  o.grid.gridded = {false, true, true};
  o.grid.cells = {1, 4, 10};
  CoarseGrainer cg(o);
  Snapshot s = make(kCases[4], 1);  // 2D
  EXPECT_THROW(cg.add(s), std::invalid_argument);
}

// Time blocks merged equal the frames added to one grainer (the bootstrap relies on it).
TEST(CoarseGrain, MergedBlocksEqualOneRun) {
  const Case c = kCases[1];
  CoarseGrainOptions o;
  const Snapshot s0 = make(c, 1), s1 = make(c, 2), s2 = make(c, 3);
  o.grid = grid_for(s0, c, 1.0);
  CoarseGrainer all(o), a(o), b(o);
  for (const auto* s : {&s0, &s1, &s2}) all.add(*s);
  a.add(s0);
  b.add(s1);
  b.add(s2);
  a.merge(b);
  const Fields fa = all.fields(), fb = a.fields();
  for (std::size_t k = 0; k < fa.rho.size(); ++k) {
    EXPECT_NEAR(fa.rho[k], fb.rho[k], 1e-13 * (1 + fa.rho[k]));
    EXPECT_LT((fa.contact_stress[k] - fb.contact_stress[k]).cwiseAbs().maxCoeff(), 1e-12);
  }
}

// Lees-Edwards images: a grain just below the top of the box appears below the bottom shifted by
// -offset in x and moving at v_x - le_velocity, so the bottom cells see it there. The cell mean
// velocity there is exactly v_x - U; the density peak sits at x0 - offset (mod Lx) within a cell.
TEST(CoarseGrain, LeesEdwardsImagesAreShiftedAndMoving) {
  Snapshot s;
  s.dimension = 2;
  s.box.length = Vec3(10, 1, 10);
  s.box.periodic[0] = s.box.periodic[2] = true;
  s.box.le_offset = 3.3;
  s.box.le_velocity = 0.8;
  s.id = {0};
  s.position = {Vec3(1.0, 0, 9.9)};
  s.velocity = {Vec3(0.25, 0, 0)};
  s.omega = {Vec3::Zero()};
  s.radius = {0.5};
  s.mass = {1.0};
  s.fixed = {0};
  CoarseGrainOptions o;
  o.grid = full_grid(s, {true, false, true}, 0.5, 0.25);
  const Fields f = coarse_grain({s}, o);
  const GridSpec& g = f.grid;
  int best = -1;
  double peak = 0;
  for (int ix = 0; ix < g.cells[0]; ++ix) {
    const std::size_t k = g.index(ix, 0, 0);  // bottom row: only the image reaches it
    if (f.rho[k] > peak) peak = f.rho[k], best = ix;
    if (f.rho[k] > 0) {
      EXPECT_NEAR(f.velocity[k].x(), 0.25 - 0.8, 1e-14);
    }
  }
  const double expected_x = std::fmod(1.0 - 3.3 + 10.0, 10.0);
  EXPECT_NEAR(g.center(g.index(best, 0, 0)).x(), expected_x, g.spacing(0));
  // The top row sees the grain itself at x0 with its own velocity.
  for (int ix = 0; ix < g.cells[0]; ++ix) {
    const std::size_t k = g.index(ix, 0, g.cells[2] - 1);
    if (f.rho[k] > 0) {
      EXPECT_NEAR(f.velocity[k].x(), 0.25, 1e-14);
    }
  }
}

// fixed_fraction: 1 deep inside a band of fixed grains, 0 far from it (a kernel of width 0.5
// reaches 1.5 d: the cells tested lie 2 d away from the band's edge).
TEST(CoarseGrain, FixedFractionMarksTheWallBand) {
  const Case c = kCases[7];  // 3D layers, bounded z
  Snapshot s = make(c, 4);
  for (std::size_t i = 0; i < s.size(); ++i) s.fixed[i] = s.position[i].z() < 3.0 ? 1 : 0;
  CoarseGrainOptions o;
  o.grid = grid_for(s, c, 0.5);
  const Fields f = coarse_grain({s}, o);
  for (std::size_t k = 0; k < f.rho.size(); ++k) {
    const double z = o.grid.center(k).z();
    if (z > 0.2 && z < 1.0) {
      EXPECT_DOUBLE_EQ(f.fixed_fraction[k], 1.0) << z;
    }
    if (z > 5.0 && z < 8.5) {
      EXPECT_DOUBLE_EQ(f.fixed_fraction[k], 0.0) << z;
    }
  }
}
