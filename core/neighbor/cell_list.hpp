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
  const std::vector<int>& stencil(int c) const { return stencil_[c]; }
  const int* dims() const { return n_; }

 private:
  int n_[3] = {1, 1, 1};
  std::vector<int> cell_of_particle_, start_;
  std::vector<std::int32_t> order_;
  std::vector<std::vector<int>> stencil_;
};

}  // namespace demcheck
