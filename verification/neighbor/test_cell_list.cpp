// SPDX-License-Identifier: MIT
// The cell list's stencils (core/neighbor/cell_list.cpp): a boundary cell's is stored, an interior
// cell's is its index plus fixed offsets. Either way, every particle closer than the cutoff to a
// particle of cell c (minimum image, Lees-Edwards images included) must sit in a cell of c's
// stencil, and the stencil must list each cell once, ascending. Checked against all pairs on grids
// with axes of 1, 2, 3 and many cells, open, periodic and sheared.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "core/neighbor/cell_list.hpp"

using namespace demcheck;

namespace {

struct Grid {
  const char* name;
  Vec3 length;
  bool periodic[3];
  bool lees_edwards;
  int dimension;
};

// Every pair closer than `cutoff` is found through the stencil of the first one's cell; returns
// the number of such pairs (so that a case that tests nothing shows).
long check_grid(const Grid& g, double cutoff, double le_fraction, unsigned seed) {
  Box box;
  box.length = g.length;
  for (int a = 0; a < 3; ++a) box.periodic[a] = g.periodic[a];
  box.lees_edwards = g.lees_edwards;
  box.le_offset = le_fraction * g.length.x();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const std::size_t n = 600;
  std::vector<Vec3> x(n);
  for (Vec3& xi : x) {
    xi = Vec3(u(rng) * g.length.x(), u(rng) * g.length.y(), u(rng) * g.length.z());
    if (g.dimension == 2) xi.y() = 0.5 * g.length.y();
  }
  CellList cells;
  cells.build(box, x, cutoff, g.dimension);
  std::vector<int> of(n);
  for (std::size_t i = 0; i < n; ++i) of[i] = cells.cell_of(i);
  long close = 0;
  int scratch[CellList::kMaxInterior];
  for (std::size_t i = 0; i < n; ++i) {
    const CellList::Cells st = cells.stencil(of[i], scratch);
    const std::vector<int> list(st.begin(), st.end());
    EXPECT_TRUE(std::is_sorted(list.begin(), list.end())) << g.name << " cell " << of[i];
    EXPECT_EQ(std::adjacent_find(list.begin(), list.end()), list.end()) << g.name << " cell " << of[i];
    EXPECT_TRUE(std::binary_search(list.begin(), list.end(), of[i])) << g.name << " cell " << of[i];
    for (std::size_t j = 0; j < n; ++j) {
      if (j == i || box.separation(x[i], x[j]).norm() >= cutoff) continue;
      ++close;
      EXPECT_TRUE(std::binary_search(list.begin(), list.end(), of[j]))
          << g.name << ": particles " << i << " and " << j << " are closer than the cutoff, but cell " << of[j]
          << " is not in the stencil of cell " << of[i];
    }
  }
  return close;
}

}  // namespace

TEST(CellList, StencilsHoldEveryPartnerWithinTheCutoff) {
  const double cutoff = 1.0;
  const Grid grids[] = {
      {"periodic 8^3", Vec3(8.4, 8.4, 8.4), {true, true, true}, false, 3},
      {"open 8^3", Vec3(8.4, 8.4, 8.4), {false, false, false}, false, 3},
      {"mixed 3 x 2 x 9", Vec3(3.3, 2.2, 9.5), {true, false, true}, false, 3},
      {"one cell along y", Vec3(7.5, 0.9, 7.5), {true, true, false}, false, 3},
      {"Lees-Edwards 8^3", Vec3(8.4, 8.4, 8.4), {true, true, true}, true, 3},
      {"Lees-Edwards, one cell along z", Vec3(8.4, 8.4, 1.5), {true, true, true}, true, 3},
      {"2D periodic 12 x 12", Vec3(12.5, 1.0, 12.5), {true, true, true}, false, 2},
      {"2D Lees-Edwards 12 x 3", Vec3(12.5, 1.0, 3.2), {true, true, true}, true, 2},
  };
  for (const Grid& g : grids)
    for (const double le : {0.0, 0.37}) {
      if (le > 0 && !g.lees_edwards) continue;
      EXPECT_GT(check_grid(g, cutoff, le, 3), 100) << g.name << ": too few close pairs to test anything";
    }
}

// The memory the stencils take: a grid of 20^3 cells stores those of its 20^3 - 18^3 boundary
// cells (27 neighbours each), not the interior's: 27 * 2168 entries, not 27 * 8000.
TEST(CellList, InteriorStencilsAreNotStored) {
  Box box;
  box.length = Vec3(20.5, 20.5, 20.5);
  for (bool& p : box.periodic) p = true;
  std::vector<Vec3> x(2000, Vec3(1.0, 1.0, 1.0));  // the grid allows 4 cells a particle
  CellList cells;
  cells.build(box, x, 1.0, 3);
  ASSERT_EQ(cells.cells(), 8000);
  EXPECT_EQ(cells.stored_stencil_cells(), std::size_t{27} * (8000 - 18 * 18 * 18));
}
