// SPDX-License-Identifier: MIT
// Coarse-grained continuum fields on a grid, time-averaged over the snapshots that made them
// (core/analysis/coarse_grain.hpp builds them). One value per grid cell, cells stored x fastest:
// k = ix + nx * (iy + ny * iz). Axes that are not gridded are averaged over the whole box (a 1D
// "layer" grid grids z only). Tensors are 3x3 in every dimension; in 2D (motion in x-z) the y row
// and column are zero and D = 2.
//
// Conventions (see README "Analysis"): stress is compressive-positive (the paper's P); in 2D every
// density is per unit volume of the slab whose thickness is the box's y edge, so that rho, P^c and
// P^k have their 3D units.
#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

#include <Eigen/Dense>

#include "core/geometry/vec.hpp"

namespace demcheck {

using Mat3 = Eigen::Matrix3d;

struct GridSpec {
  std::array<bool, 3> gridded = {false, false, true};  // which axes carry a grid (default: z layers)
  Vec3 lo = Vec3::Zero();           // region of the gridded axes (non-gridded axes: the box)
  Vec3 hi = Vec3::Ones();
  std::array<int, 3> cells = {1, 1, 1};  // cells per axis (1 on non-gridded axes)
  Vec3 width = Vec3::Ones();        // Gaussian standard deviation per gridded axis
  double cutoff = 3.0;              // kernel truncated at cutoff * width and renormalised

  // Layers of variable thickness (physics.md §2.6): when not empty, the cells[2] + 1 edges of the z
  // cells, increasing from lo.z to hi.z; empty: cells of equal thickness.
  std::vector<double> z_edges;

  std::size_t size() const { return std::size_t(cells[0]) * cells[1] * cells[2]; }
  bool uniform(int a) const { return a != 2 || z_edges.empty(); }
  double spacing(int a) const { return (hi[a] - lo[a]) / cells[a]; }  // of a uniform axis
  // Lower edge of cell c along axis a (c = cells[a]: the upper edge of the last).
  double edge(int a, int c) const { return uniform(a) ? lo[a] + c * spacing(a) : z_edges[std::size_t(c)]; }
  // Upper edge and middle of cell c along a (on a uniform axis lower edge + spacing, as always)
  double upper(int a, int c) const { return uniform(a) ? edge(a, c) + spacing(a) : z_edges[std::size_t(c) + 1]; }
  double middle(int a, int c) const { return uniform(a) ? edge(a, c) + 0.5 * spacing(a) : 0.5 * (edge(a, c) + upper(a, c)); }
  // The cell holding coordinate x along a (floor; may be -1 or cells[a] and beyond outside).
  int cell_of(int a, double x) const {
    if (uniform(a)) return int(std::floor((x - lo[a]) / spacing(a)));
    return int(std::upper_bound(z_edges.begin(), z_edges.end(), x) - z_edges.begin()) - 1;
  }
  std::size_t index(int ix, int iy, int iz) const {
    return std::size_t(ix) + std::size_t(cells[0]) * (std::size_t(iy) + std::size_t(cells[1]) * iz);
  }
  // Centre of cell k (on a non-gridded axis: the middle of the region).
  Vec3 center(std::size_t k) const {
    const int ix = int(k % cells[0]), iy = int((k / cells[0]) % cells[1]), iz = int(k / (std::size_t(cells[0]) * cells[1]));
    const int i[3] = {ix, iy, iz};
    Vec3 c;
    for (int a = 0; a < 3; ++a)
      c[a] = uniform(a) ? lo[a] + (i[a] + 0.5) * spacing(a) : 0.5 * (z_edges[std::size_t(i[a])] + z_edges[std::size_t(i[a]) + 1]);
    return c;
  }
};

struct Fields {
  GridSpec grid;
  int dimension = 3;                // D
  double particle_density = 1.0;    // rho_p, material density of the grains
  double diameter = 1.0;            // d, the mean grain diameter (unit of Pe, M, I, lambda)
  std::size_t frames = 0;           // snapshots averaged

  // Per cell (all vectors have grid.size() entries). A cell no grain's kernel reached has
  // rho = 0 and NaN in every ratio (velocity, T, ...).
  std::vector<double> rho;          // mass density
  std::vector<double> phi;          // solid volume fraction; in 2D 2/3 of the area fraction
  std::vector<Vec3> velocity;       // mass-weighted mean velocity V = p / rho
  std::vector<Mat3> grad_v;         // grad_v(a, b) = d_a V_b (local linear fit, exact for affine)
  std::vector<Mat3> strain_rate;    // eps_ab = d_a V_b + d_b V_a  (the paper's, without 1/2)
  std::vector<double> gdot;         // sqrt(sum eps^d_ab eps^d_ab / 2)
  std::vector<Mat3> contact_stress; // P^c (branch-vector line integral; includes wall contacts)
  std::vector<Mat3> kinetic_stress; // P^k (Artoni-Richard: fluctuation about the mean field at the grain); 0 where rho = 0
  std::vector<double> temperature;  // T = sum_a P^k_aa / (rho D)  (= the paper's rho_p phi D)
  std::vector<Vec3> grad_T;         // finite differences of T along the gridded axes
  std::vector<double> samples;      // effective number of grains in the kernel, (sum w)^2 / sum w^2
  std::vector<double> fixed_fraction;  // share of rho from fixed (glued) grains: 1 inside a rough wall
};

}  // namespace demcheck
