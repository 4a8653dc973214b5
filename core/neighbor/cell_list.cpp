// SPDX-License-Identifier: MIT
#include "core/neighbor/cell_list.hpp"

#include <algorithm>
#include <cmath>

namespace demcheck {

namespace {
int wrap_index(int k, int n) { return ((k % n) + n) % n; }
}  // namespace

void CellList::build(const Box& box, const std::vector<Vec3>& x, double cutoff, int dimension) {
  double w[3];
  // A sparse system in a huge box would make a grid of mostly empty cells: keep the number of
  // cells at most a few per particle by widening them (any width >= cutoff is correct).
  const double max_cells = 4.0 * static_cast<double>(x.size()) + 64.0;
  double width = cutoff;
  for (int pass = 0; pass < 64; ++pass) {
    double total = 1;
    for (int a = 0; a < 3; ++a) {
      const bool flat = (dimension == 2 && a == 1);
      n_[a] = flat ? 1 : std::max(1, static_cast<int>(std::min(1e6, std::floor(box.length[a] / width))));
      total *= n_[a];
    }
    if (total <= max_cells) break;
    width *= std::cbrt(total / max_cells) * 1.01;
  }
  for (int a = 0; a < 3; ++a) w[a] = box.length[a] / n_[a];
  const int nc = cells();
  const std::size_t np = x.size();
  cell_of_particle_.assign(np, 0);
  start_.assign(nc + 1, 0);
  for (std::size_t i = 0; i < np; ++i) {
    int idx[3];
    for (int a = 0; a < 3; ++a) {
      // Wrapped periodic axes are in range; open axes (and non-finite values) clamp, in double,
      // before the conversion to int.
      double k = std::floor((x[i][a] - box.lo[a]) / w[a]);
      if (!(k >= 0.0)) k = 0.0;
      if (k > n_[a] - 1) k = n_[a] - 1;
      idx[a] = static_cast<int>(k);
    }
    const int c = (idx[2] * n_[1] + idx[1]) * n_[0] + idx[0];
    cell_of_particle_[i] = c;
    ++start_[c + 1];
  }
  for (int c = 0; c < nc; ++c) start_[c + 1] += start_[c];
  order_.resize(np);
  std::vector<int> fill(start_.begin(), start_.end() - 1);
  for (std::size_t i = 0; i < np; ++i) order_[fill[cell_of_particle_[i]]++] = static_cast<std::int32_t>(i);

  // Stencils. Across the z boundary of a Lees-Edwards box the partner image is shifted by
  // +/- offset in x: search the x cells covering [x_lo - s - cutoff, x_hi - s + cutoff].
  // Interior: each axis of more than one cell has a neighbour cell on both sides, inside the grid
  // (no wrap, no shift). An axis of one cell contributes itself alone, wrapped or not.
  interior_offsets_.clear();
  for (int dz = -1; dz <= 1; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
        if ((n_[2] > 1 || dz == 0) && (n_[1] > 1 || dy == 0) && (n_[0] > 1 || dx == 0))
          interior_offsets_.push_back((dz * n_[1] + dy) * n_[0] + dx);
  // A Lees-Edwards z axis of one cell still shifts the images above and below: never interior.
  const auto inside = [](int i, int n) { return n == 1 || (i >= 1 && i <= n - 2); };
  const bool z_shifted = box.lees_edwards && box.periodic[2];
  stencil_start_.assign(nc + 1, 0);
  stencil_cells_.clear();
  std::vector<int> xs, st;
  for (int iz = 0; iz < n_[2]; ++iz)
    for (int iy = 0; iy < n_[1]; ++iy)
      for (int ix = 0; ix < n_[0]; ++ix) {
        st.clear();
        if (inside(ix, n_[0]) && inside(iy, n_[1]) && inside(iz, n_[2]) && !(z_shifted && n_[2] == 1)) {
          stencil_start_[(iz * n_[1] + iy) * n_[0] + ix + 1] = static_cast<int>(stencil_cells_.size());
          continue;
        }
        for (int dz = -1; dz <= 1; ++dz) {
          int jz = iz + dz;
          double shift = 0.0;
          if (jz < 0 || jz >= n_[2]) {
            if (!box.periodic[2]) continue;
            if (box.lees_edwards) shift = (jz < 0 ? -1.0 : 1.0) * box.le_offset;
            jz = wrap_index(jz, n_[2]);
          }
          xs.clear();
          if (shift == 0.0) {
            for (int dx = -1; dx <= 1; ++dx) xs.push_back(ix + dx);
          } else {
            const int k0 = static_cast<int>(std::floor((ix * w[0] - shift - cutoff) / w[0]));
            const int k1 = static_cast<int>(std::floor(((ix + 1) * w[0] - shift + cutoff) / w[0]));
            for (int k = k0; k <= k1; ++k) xs.push_back(k);
          }
          for (int dy = -1; dy <= 1; ++dy) {
            int jy = iy + dy;
            if (jy < 0 || jy >= n_[1]) {
              if (!box.periodic[1]) continue;
              jy = wrap_index(jy, n_[1]);
            }
            for (int jx : xs) {
              if (jx < 0 || jx >= n_[0]) {
                if (!box.periodic[0]) continue;
                jx = wrap_index(jx, n_[0]);
              }
              st.push_back((jz * n_[1] + jy) * n_[0] + jx);
            }
          }
        }
        std::sort(st.begin(), st.end());
        st.erase(std::unique(st.begin(), st.end()), st.end());
        stencil_cells_.insert(stencil_cells_.end(), st.begin(), st.end());
        stencil_start_[(iz * n_[1] + iy) * n_[0] + ix + 1] = static_cast<int>(stencil_cells_.size());
      }
}

}  // namespace demcheck
