// SPDX-License-Identifier: MIT
#include "core/analysis/coarse_grain.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include "core/geometry/box.hpp"

namespace demcheck {
namespace {


// One cell an axis contributes to: its index, the kernel weight (1/length) and the offset of the
// grain (or quadrature point) from the cell centre.
struct Hit {
  int cell;
  double w, delta;
};

// Grain sphere volume pi d^3 / 6.
double sphere_volume(double radius) { return 4.0 / 3.0 * M_PI * radius * radius * radius; }

Box box_of(const SnapshotBox& b) {
  Box box;
  box.lo = b.lo;
  box.length = b.length;
  for (int a = 0; a < 3; ++a) box.periodic[a] = b.periodic[a];
  box.lees_edwards = b.le_offset != 0.0 || b.le_velocity != 0.0;
  box.le_offset = b.le_offset;
  box.le_rate = b.length.z() > 0 ? b.le_velocity / b.length.z() : 0.0;
  return box;
}

}  // namespace

CoarseGrainer::CoarseGrainer(const CoarseGrainOptions& opt) : opt_(opt) {
  const GridSpec& g = opt_.grid;
  for (int a = 0; a < 3; ++a) {
    if (!g.gridded[a]) {
      opt_.grid.cells[a] = 1;
      continue;
    }
    const char* axis = &"xyz"[a];
    if (!(g.cells[a] >= 1)) throw std::invalid_argument(std::string("grid: axis ") + *axis + " needs at least one cell");
    if (!(g.hi[a] > g.lo[a])) throw std::invalid_argument(std::string("grid: axis ") + *axis + " needs hi > lo");
    if (!(g.width[a] > 0) || !std::isfinite(g.width[a]))
      throw std::invalid_argument(std::string("grid: axis ") + *axis + " needs a kernel width > 0");
    kernel_[a] = AxisKernel(g.width[a], g.cutoff);
  }
  if (!(g.cutoff > 0)) throw std::invalid_argument("grid: the kernel cut-off must be > 0 widths");
  if (!g.z_edges.empty()) {
    const std::vector<double>& e = g.z_edges;
    if (!g.gridded[2] || e.size() != std::size_t(g.cells[2]) + 1 || e.front() != g.lo.z() || e.back() != g.hi.z())
      throw std::invalid_argument("grid: variable layers need z gridded and cells + 1 edges from lo.z to hi.z");
    for (std::size_t c = 0; c + 1 < e.size(); ++c)
      if (!(e[c + 1] > e[c])) throw std::invalid_argument("grid: the layers' z edges must increase");
  }
  cells_.resize(opt_.grid.size());
}

void CoarseGrainer::add(const Snapshot& s) {
  if (dimension_ == 0) dimension_ = s.dimension;
  if (s.dimension != dimension_) throw std::invalid_argument("coarse-graining: frames of different dimension");
  if (s.dimension == 2 && opt_.grid.gridded[1])
    throw std::invalid_argument("coarse-graining: a 2D flow lies in x-z; y cannot be gridded");
  for (int a = 0; a < 3; ++a)
    if (!(s.box.length[a] > 0)) throw std::invalid_argument("coarse-graining: the box has a zero edge");

  const Box box = box_of(s.box);
  box_lo_ = s.box.lo;
  box_length_ = s.box.length;
  for (int a = 0; a < 3; ++a) box_periodic_[a] = s.box.periodic[a];
  std::vector<Vec3> x(s.position);
  std::vector<Vec3> v(s.velocity.size() == s.size() ? s.velocity : std::vector<Vec3>(s.size(), Vec3::Zero()));
  for (std::size_t i = 0; i < s.size(); ++i) box.wrap(x[i], v[i]);

  for (std::size_t i = 0; i < s.size(); ++i) {
    const bool fixed = i < s.fixed.size() && s.fixed[i];
    if (!fixed) {
      mass_sum_ += s.mass[i];
      sphere_volume_sum_ += sphere_volume(s.radius[i]);
      diameter_sum_ += 2.0 * s.radius[i];
      ++free_count_;
    }
    if (fixed && !opt_.include_fixed) continue;
    // 3D: the grain's volume. 2D: pi d^2 / 6 per unit area (2/3 of the disk area) times the slab
    // thickness, which the y factor 1/Ly divides out again.
    const double d = 2.0 * s.radius[i];
    const double vol = s.dimension == 2 ? M_PI * d * d / 6.0 * s.box.length.y() : sphere_volume(s.radius[i]);
    add_grain(x[i], v[i], s.mass[i], vol, fixed, s);
  }

  if (uses_profile(s)) {
    add_profile(s.contact_stress, s);
    ++frames_;
    return;
  }
  std::unordered_map<std::int64_t, std::size_t> index;
  index.reserve(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) index.emplace(s.id[i], i);
  for (const SnapshotContact& c : s.contacts) {
    const auto it = index.find(c.i);
    if (it == index.end())
      throw std::invalid_argument("coarse-graining: contact names grain id " + std::to_string(c.i) +
                                  ", which is not in the frame at step " + std::to_string(s.step));
    add_contact(x[it->second], c.branch, c.force, s);
  }
  ++frames_;
}

// The images of a coordinate along a periodic gridded axis whose kernel support [x - c w, x + c w]
// (widened by `extent` for segments) can reach the grid.
namespace {
struct Images {
  int k0 = 0, k1 = 0;
};
Images images(bool periodic, double x_min, double x_max, double lo, double hi, double support, double length) {
  if (!periodic) return {};
  return {int(std::ceil((lo - support - x_max) / length)), int(std::floor((hi + support - x_min) / length))};
}
}  // namespace

void CoarseGrainer::add_grain(const Vec3& x0, const Vec3& v0, double mass, double volume, bool fixed,
                              const Snapshot& s) {
  const GridSpec& g = opt_.grid;
  const bool le = s.box.le_offset != 0.0 || s.box.le_velocity != 0.0;
  std::vector<Hit> hits[3];
  auto axis_hits = [&](int a, double xa, std::vector<Hit>& out) {
    if (!g.gridded[a]) {
      out.push_back({0, 1.0 / s.box.length[a], 0.0});
      return;
    }
    const double cut = kernel_[a].support();
    const int c0 = std::max(0, g.cell_of(a, xa - cut)), c1 = std::min(g.cells[a] - 1, g.cell_of(a, xa + cut));
    for (int c = c0; c <= c1; ++c) {
      const double w = kernel_[a].cell_weight(g.edge(a, c), g.upper(a, c), xa);
      if (w > 0) out.push_back({c, w, xa - g.middle(a, c)});
    }
  };
  const Images iz = g.gridded[2] ? images(s.box.periodic[2], x0.z(), x0.z(), g.lo.z(), g.hi.z(),
                                          kernel_[2].support(), s.box.length.z())
                                 : Images{};
  for (int kz = iz.k0; kz <= iz.k1; ++kz) {
    Vec3 x = x0, v = v0;
    x.z() += kz * s.box.length.z();
    if (le) {
      x.x() += kz * s.box.le_offset;
      v.x() += kz * s.box.le_velocity;
    }
    for (auto& h : hits) h.clear();
    axis_hits(2, x.z(), hits[2]);
    if (hits[2].empty()) continue;
    for (int a = 0; a < 2; ++a) {
      const Images ia = g.gridded[a] ? images(s.box.periodic[a], x[a], x[a], g.lo[a], g.hi[a], kernel_[a].support(),
                                              s.box.length[a])
                                     : Images{};
      for (int k = ia.k0; k <= ia.k1; ++k) axis_hits(a, x[a] + k * s.box.length[a], hits[a]);
    }
    const Mat3 vv = v * v.transpose();
    for (const Hit& hz : hits[2])
      for (const Hit& hy : hits[1])
        for (const Hit& hx : hits[0]) {
          const double phi = hx.w * hy.w * hz.w;
          const double w = mass * phi;
          const Eigen::Vector4d c(1.0, hx.delta, hy.delta, hz.delta);
          Cell& cell = cells_[g.index(hx.cell, hy.cell, hz.cell)];
          const Eigen::Matrix4d cc = c * c.transpose();
          cell.A.noalias() += w * cc;
          cell.Q.noalias() += (w * w) * cc;
          cell.Y.noalias() += w * c * v.transpose();
          cell.vv.noalias() += w * vv;
          cell.volume += volume * phi;
          if (fixed) cell.fixed_mass += w;
        }
  }
}

void CoarseGrainer::add_contact(const Vec3& xi, const Vec3& branch, const Vec3& force, const Snapshot& s) {
  const GridSpec& g = opt_.grid;
  const bool le = s.box.le_offset != 0.0 || s.box.le_velocity != 0.0;
  const Mat3 fb = force * branch.transpose();
  int n_gridded = 0;
  for (int a = 0; a < 3; ++a) n_gridded += g.gridded[a];

  // Weights of one axis for the segment x_a(s) = x0 - s dx: with a single gridded axis the exact
  // mean over s of the cell weight; otherwise the cell weight at one quadrature point (dx = 0).
  auto axis_hits = [&](int a, double x0, double dx, std::vector<std::pair<int, double>>& out) {
    if (!g.gridded[a]) {
      out.push_back({0, 1.0 / s.box.length[a]});
      return;
    }
    const double cut = kernel_[a].support();
    const double lo = std::min(x0, x0 - dx), hi = std::max(x0, x0 - dx);
    const int c0 = std::max(0, g.cell_of(a, lo - cut)), c1 = std::min(g.cells[a] - 1, g.cell_of(a, hi + cut));
    for (int c = c0; c <= c1; ++c) {
      const double a0 = g.edge(a, c), a1 = g.upper(a, c);
      const double w = dx == 0.0 ? kernel_[a].cell_weight(a0, a1, x0) : kernel_[a].segment_weight(a0, a1, x0, dx);
      if (w > 0) out.push_back({c, w});
    }
  };

  // Quadrature along the branch: exact (one point, the closed form) for one gridded axis; else
  // 3-point Gauss-Legendre on ceil(max |b_a| / w_a) sub-segments. Either way the weights of each
  // point sum to one over the cells, so the virial integral is exact.
  std::vector<std::pair<double, double>> nodes;  // (s, weight)
  if (n_gridded <= 1) {
    nodes.push_back({0.0, 1.0});
  } else {
    double ratio = 0.0;
    for (int a = 0; a < 3; ++a)
      if (g.gridded[a]) ratio = std::max(ratio, std::fabs(branch[a]) / g.width[a]);
    const int m = std::max(1, int(std::ceil(ratio)));
    const double gl_x[3] = {-std::sqrt(0.6), 0.0, std::sqrt(0.6)}, gl_w[3] = {5.0 / 18, 8.0 / 18, 5.0 / 18};
    for (int k = 0; k < m; ++k)
      for (int q = 0; q < 3; ++q) nodes.push_back({(k + 0.5 + 0.5 * gl_x[q]) / m, gl_w[q] / m});
  }

  const Vec3 xj = xi - branch;
  const Images iz = g.gridded[2] ? images(s.box.periodic[2], std::min(xi.z(), xj.z()), std::max(xi.z(), xj.z()),
                                          g.lo.z(), g.hi.z(), kernel_[2].support(), s.box.length.z())
                                 : Images{};
  std::vector<std::pair<int, double>> hits[3];
  for (int kz = iz.k0; kz <= iz.k1; ++kz) {
    Vec3 x = xi;
    x.z() += kz * s.box.length.z();
    if (le) x.x() += kz * s.box.le_offset;
    Images ia[2];
    for (int a = 0; a < 2; ++a)
      if (g.gridded[a])
        ia[a] = images(s.box.periodic[a], std::min(x[a], x[a] - branch[a]), std::max(x[a], x[a] - branch[a]), g.lo[a],
                       g.hi[a], kernel_[a].support(), s.box.length[a]);
    for (const auto& [sq, wq] : nodes) {
      for (auto& h : hits) h.clear();
      for (int a = 0; a < 3; ++a) {
        const int k0 = a == 2 ? 0 : ia[a].k0, k1 = a == 2 ? 0 : ia[a].k1;
        for (int k = k0; k <= k1; ++k) {
          const double xa = x[a] + k * s.box.length[a];
          if (n_gridded <= 1) axis_hits(a, xa, branch[a], hits[a]);
          else axis_hits(a, xa - sq * branch[a], 0.0, hits[a]);
        }
      }
      for (const auto& [cz, wz] : hits[2])
        for (const auto& [cy, wy] : hits[1])
          for (const auto& [cx, wx] : hits[0]) cells_[g.index(cx, cy, cz)].pc.noalias() += (wq * wx * wy * wz) * fb;
    }
  }
}

bool CoarseGrainer::uses_profile(const Snapshot& s) const {
  const StressProfile& p = s.contact_stress;
  // Periodic z: the bins must tile this frame's period (a box compressed since would not).
  const bool tiles = !s.box.periodic[2] ||
                     std::fabs(double(p.value.size()) * p.bin - s.box.length.z()) <= 1e-9 * s.box.length.z();
  return opt_.use_profile && !p.empty() && p.samples > 0 && tiles && !opt_.grid.gridded[0] && !opt_.grid.gridded[1];
}

void CoarseGrainer::add_profile(const StressProfile& p, const Snapshot& s) {
  const GridSpec& g = opt_.grid;
  const double inv_area = 1.0 / (s.box.length.x() * s.box.length.y());
  const double lz = s.box.length.z();
  for (std::size_t k = 0; k < p.value.size(); ++k) {
    const Mat3& t = p.value[k];
    if ((t.array() == 0.0).all()) continue;
    const double z0 = p.lo + double(k) * p.bin, z1 = z0 + p.bin;
    if (!g.gridded[2]) {
      cells_[0].pc.noalias() += (inv_area / lz) * t;
      continue;
    }
    const double cut = kernel_[2].support();
    const Images iz = images(s.box.periodic[2], z0, z1, g.lo.z(), g.hi.z(), cut, lz);
    for (int kz = iz.k0; kz <= iz.k1; ++kz) {
      const double a = z0 + kz * lz, b = z1 + kz * lz;
      const int c0 = std::max(0, g.cell_of(2, a - cut)), c1 = std::min(g.cells[2] - 1, g.cell_of(2, b + cut));
      for (int c = c0; c <= c1; ++c) {
        // The mean cell weight over the bin: a segment [a, b] in the closed form.
        const double w = kernel_[2].segment_weight(g.edge(2, c), g.upper(2, c), b, p.bin);
        if (w > 0) cells_[g.index(0, 0, c)].pc.noalias() += (w * inv_area) * t;
      }
    }
  }
  profile_frames_ += 1;
  profile_samples_ += double(p.samples);
}

void CoarseGrainer::merge(const CoarseGrainer& o, double weight) {
  if (o.cells_.size() != cells_.size()) throw std::invalid_argument("coarse-graining: merging different grids");
  if (dimension_ == 0) dimension_ = o.dimension_;
  for (std::size_t k = 0; k < cells_.size(); ++k) {
    Cell& c = cells_[k];
    const Cell& d = o.cells_[k];
    c.A += weight * d.A;
    c.Q += weight * d.Q;
    c.Y += weight * d.Y;
    c.vv += weight * d.vv;
    c.pc += weight * d.pc;
    c.volume += weight * d.volume;
    c.fixed_mass += weight * d.fixed_mass;
  }
  frames_ += weight * o.frames_;
  profile_frames_ += weight * o.profile_frames_;
  profile_samples_ += weight * o.profile_samples_;
  if (o.frames_ > 0) {
    box_lo_ = o.box_lo_;
    box_length_ = o.box_length_;
    for (int a = 0; a < 3; ++a) box_periodic_[a] = o.box_periodic_[a];
  }
  mass_sum_ += weight * o.mass_sum_;
  sphere_volume_sum_ += weight * o.sphere_volume_sum_;
  diameter_sum_ += weight * o.diameter_sum_;
  free_count_ += weight * o.free_count_;
}

Fields coarse_grain(const std::vector<Snapshot>& frames, const CoarseGrainOptions& opt) {
  CoarseGrainer cg(opt);
  for (const Snapshot& s : frames) cg.add(s);
  return cg.fields();
}

}  // namespace demcheck
