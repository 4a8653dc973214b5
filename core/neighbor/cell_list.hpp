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
  struct Cells {
    const int *first, *last;
    const int* begin() const { return first; }
    const int* end() const { return last; }
  };
  Cells stencil(int c) const { return {stencil_cells_.data() + stencil_start_[c], stencil_cells_.data() + stencil_start_[c + 1]}; }
  const int* dims() const { return n_; }

 private:
  int n_[3] = {1, 1, 1};
  std::vector<int> cell_of_particle_, start_;
  std::vector<std::int32_t> order_;
  // The stencils, one after the other (cell c's: stencil_cells_[stencil_start_[c] ..
  // stencil_start_[c + 1])): 4 bytes a neighbour cell, where a vector per cell took some 150 bytes.
  std::vector<int> stencil_start_, stencil_cells_;
};

}  // namespace demcheck
