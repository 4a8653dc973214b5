// SPDX-License-Identifier: MIT
// From the accumulated kernel sums to the time-averaged fields: the mean-field fit per cell, the
// Artoni-Richard kinetic stress, the strain rate and T with its gradient.
#include <cmath>
#include <limits>

#include "core/analysis/coarse_grain.hpp"

namespace demcheck {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A gridded axis enters the fit only when the grains in the kernel spread along it by more than a
// tenth of the width; otherwise its slope is not determined (e.g. one layer of grains at a free
// surface) and the cell's gradient along it is NaN.
constexpr double kMinSpread = 0.1;

// d T / d x_a by central differences (one-sided at the ends and beside NaN cells); a gridded axis
// that spans a periodic box wraps.
double derivative(const std::vector<double>& T, const GridSpec& g, std::size_t k, int a, bool wrap) {
  int i[3] = {int(k % g.cells[0]), int((k / g.cells[0]) % g.cells[1]), int(k / (std::size_t(g.cells[0]) * g.cells[1]))};
  const int n = g.cells[a];
  if (n < 2) return kNaN;
  auto at = [&](int shift, double& out) {
    int j[3] = {i[0], i[1], i[2]};
    j[a] += shift;
    if (wrap) j[a] = (j[a] % n + n) % n;
    if (j[a] < 0 || j[a] >= n) return false;
    out = T[g.index(j[0], j[1], j[2])];
    return std::isfinite(out);
  };
  double tm = kNaN, tp = kNaN, t0 = T[k];
  const bool hm = at(-1, tm), hp = at(+1, tp);
  if (g.uniform(a)) {
    const double h = g.spacing(a);
    if (hm && hp) return (tp - tm) / (2 * h);
    if (hp && std::isfinite(t0)) return (tp - t0) / h;
    if (hm && std::isfinite(t0)) return (t0 - tm) / h;
    return kNaN;
  }
  // Layers of variable thickness: differences over the distances between the layers' centres (a
  // wrapped neighbour lies one span beyond)
  const auto centre = [&](int c) {
    const int w = (c % n + n) % n;
    return g.middle(a, w) + double((c - w) / n) * (g.hi[a] - g.lo[a]);
  };
  const double zm = centre(i[a] - 1), z0 = centre(i[a]), zp = centre(i[a] + 1);
  if (hm && hp) return (tp - tm) / (zp - zm);
  if (hp && std::isfinite(t0)) return (tp - t0) / (zp - z0);
  if (hm && std::isfinite(t0)) return (t0 - tm) / (z0 - zm);
  return kNaN;
}

}  // namespace

Fields CoarseGrainer::fields() const {
  Fields f;
  f.grid = opt_.grid;
  f.dimension = dimension_ == 0 ? 3 : dimension_;
  f.frames = static_cast<std::size_t>(std::llround(frames_));
  f.particle_density = opt_.particle_density > 0 ? opt_.particle_density
                       : sphere_volume_sum_ > 0  ? mass_sum_ / sphere_volume_sum_
                                                 : kNaN;
  f.diameter = opt_.diameter > 0 ? opt_.diameter : free_count_ > 0 ? diameter_sum_ / free_count_ : kNaN;
  const std::size_t n = cells_.size();
  const double inv_frames = frames_ > 0 ? 1.0 / frames_ : kNaN;
  f.rho.assign(n, 0.0);
  f.phi.assign(n, 0.0);
  f.velocity.assign(n, Vec3::Constant(kNaN));
  f.grad_v.assign(n, Mat3::Constant(kNaN));
  f.strain_rate.assign(n, Mat3::Constant(kNaN));
  f.gdot.assign(n, kNaN);
  f.contact_stress.assign(n, Mat3::Zero());
  f.kinetic_stress.assign(n, Mat3::Constant(kNaN));
  f.temperature.assign(n, kNaN);
  f.grad_T.assign(n, Vec3::Constant(kNaN));
  f.samples.assign(n, 0.0);
  f.fixed_fraction.assign(n, kNaN);

  const int D = f.dimension;
  const int dims2[2] = {0, 2}, dims3[3] = {0, 1, 2};
  const int* dims = D == 2 ? dims2 : dims3;

  for (std::size_t k = 0; k < n; ++k) {
    const Cell& c = cells_[k];
    f.rho[k] = c.A(0, 0) * inv_frames;
    f.phi[k] = c.volume * inv_frames;
    f.contact_stress[k] = c.pc * inv_frames;
    const double m = c.A(0, 0);
    if (!(m > 0)) {
      f.kinetic_stress[k].setZero();  // no grain reaches the cell: no kinetic stress, T undefined
      continue;
    }
    f.samples[k] = m * m / c.Q(0, 0);
    f.fixed_fraction[k] = c.fixed_mass / m;
    f.velocity[k] = c.Y.row(0).transpose() / m;

    // The unknowns of the mean-field fit: the value at the cell centre and the slope along every
    // gridded axis the grains spread over.
    int idx[4] = {0, 0, 0, 0}, nfit = 1;
    bool undetermined[3] = {false, false, false};
    for (int a = 0; a < 3; ++a) {
      if (!opt_.grid.gridded[a]) continue;
      const double mean = c.A(0, a + 1) / m;
      const double var = c.A(a + 1, a + 1) / m - mean * mean;
      const double w = opt_.grid.width[a];
      if (var > kMinSpread * kMinSpread * w * w) idx[nfit++] = a + 1;
      else undetermined[a] = true;
    }
    Eigen::MatrixXd A(nfit, nfit), Q(nfit, nfit), Y(nfit, 3);
    for (int r = 0; r < nfit; ++r) {
      Y.row(r) = c.Y.row(idx[r]);
      for (int s = 0; s < nfit; ++s) {
        A(r, s) = c.A(idx[r], idx[s]);
        Q(r, s) = c.Q(idx[r], idx[s]);
      }
    }
    const Eigen::LDLT<Eigen::MatrixXd> ldlt(A);
    const Eigen::MatrixXd theta = ldlt.solve(Y);     // row 0: intercept; row r: d_{axis} V
    const double dof = m - ldlt.solve(Q).trace();    // E[residual sum] / variance
    Mat3 residual = c.vv - Y.transpose() * theta;    // sum w (v - fit)(v - fit)^T
    residual = 0.5 * (residual + residual.transpose()).eval();

    Mat3 grad = Mat3::Zero();
    for (int r = 1; r < nfit; ++r) grad.row(idx[r] - 1) = theta.row(r);
    for (int a = 0; a < 3; ++a)
      if (undetermined[a]) grad.row(a).setConstant(kNaN);
    if (D == 2) {  // motion in x-z: nothing varies along or moves along y
      grad.row(1).setZero();
      grad.col(1).setZero();
    }
    f.grad_v[k] = grad;
    Mat3 eps = grad + grad.transpose();
    f.strain_rate[k] = eps;
    double tr = 0.0;
    for (int i = 0; i < D; ++i) tr += eps(dims[i], dims[i]);
    double norm2 = 0.0;
    for (int i = 0; i < D; ++i)
      for (int j = 0; j < D; ++j) {
        const double e = eps(dims[i], dims[j]) - (i == j ? tr / D : 0.0);
        norm2 += e * e;
      }
    f.gdot[k] = std::sqrt(norm2 / 2.0);

    if (dof > 1e-9 * m) {
      const Mat3 pk = residual * (inv_frames * m / dof);
      f.kinetic_stress[k] = pk;
      double trk = 0.0;
      for (int i = 0; i < D; ++i) trk += pk(dims[i], dims[i]);
      f.temperature[k] = trk / (f.rho[k] * D);
    }
  }

  for (int a = 0; a < 3; ++a) {
    if (!opt_.grid.gridded[a]) {
      for (std::size_t k = 0; k < n; ++k) f.grad_T[k][a] = 0.0;
      continue;
    }
    const double span = opt_.grid.hi[a] - opt_.grid.lo[a];
    const bool wrap = box_periodic_[a] && std::fabs(span - box_length_[a]) <= 1e-9 * box_length_[a];
    for (std::size_t k = 0; k < n; ++k) f.grad_T[k][a] = derivative(f.temperature, opt_.grid, k, a, wrap);
  }
  if (D == 2)
    for (std::size_t k = 0; k < n; ++k) f.grad_T[k][1] = 0.0;
  return f;
}

}  // namespace demcheck
