// SPDX-License-Identifier: MIT
// Cell (bin) list: particles sorted into cells at least `cutoff` wide, and for each cell the
// unique cells that can hold a partner closer than `cutoff` (periodic wrap and Lees-Edwards
// shifted images included). Built from wrapped positions.
#pragma once
#include <cstdint>
#include <vector>

#include "core/geometry/box.hpp"

namespace demcheck {

class CellList {
 public:
  void build(const Box& box, const std::vector<Vec3>& x, double cutoff, int dimension);

  int cells() const { return n_[0] * n_[1] * n_[2]; }
  int cell_of(std::size_t i) const { return cell_of_particle_[i]; }
  // Particles of cell c: order_[start_[c] .. start_[c+1]).
  const std::int32_t* begin(int c) const { return order_.data() + start_[c]; }
  const std::int32_t* end(int c) const { return order_.data() + start_[c + 1]; }
  // Cells that may hold partners of a particle in cell c (c itself included), sorted, unique.
  // `scratch` (kMaxInterior ints) holds them for an interior cell, whose stencil is not stored.
  struct Cells {
    const int *first, *last;
    const int* begin() const { return first; }
    const int* end() const { return last; }
  };
  static constexpr int kMaxInterior = 27;
  Cells stencil(int c, int* scratch) const {
    const int lo = stencil_start_[c], hi = stencil_start_[c + 1];
    if (lo != hi) return {stencil_cells_.data() + lo, stencil_cells_.data() + hi};
    for (std::size_t k = 0; k < interior_offsets_.size(); ++k) scratch[k] = c + interior_offsets_[k];
    return {scratch, scratch + interior_offsets_.size()};
  }
  const int* dims() const { return n_; }
  // Neighbour cells stored (those of the boundary cells): what the stencils cost in memory.
  std::size_t stored_stencil_cells() const { return stencil_cells_.size(); }

 private:
  int n_[3] = {1, 1, 1};
  std::vector<int> cell_of_particle_, start_;
  std::vector<std::int32_t> order_;
  // The stencils of the cells next to a boundary of the grid (periodic wrap, Lees-Edwards shift or
  // open side), one after the other (cell c's: stencil_cells_[stencil_start_[c] ..
  // stencil_start_[c + 1])). An interior cell's range is empty: its stencil is c plus
  // interior_offsets_, the same for all. A 1e6-sphere grid of 81^3 cells stored 57 MB of stencils
  // for all cells; the boundary cells alone take 4 MB.
  std::vector<int> stencil_start_, stencil_cells_;
  std::vector<int> interior_offsets_;  // ascending
};

}  // namespace demcheck
