// SPDX-License-Identifier: MIT
#include "core/analysis/binning.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace demcheck {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool takes_part(const std::vector<double>& x, const std::vector<double>& y, const std::vector<bool>& mask,
                std::size_t k, BinSpacing spacing) {
  if (!mask.empty() && !mask[k]) return false;
  if (!std::isfinite(x[k]) || !std::isfinite(y[k])) return false;
  return spacing == BinSpacing::linear || x[k] > 0;
}

void check_sizes(const std::vector<double>& x, const std::vector<double>& y, const std::vector<bool>& mask) {
  if (y.size() != x.size() || (!mask.empty() && mask.size() != x.size()))
    throw std::invalid_argument("bin_by: x, y and mask must have the same size");
}

}  // namespace

std::pair<double, double> bin_limits(const std::vector<double>& x, const std::vector<double>& y,
                                     const std::vector<bool>& mask, const BinOptions& opt) {
  check_sizes(x, y, mask);
  double lo = opt.lo, hi = opt.hi;
  if (std::isnan(lo) || std::isnan(hi)) {
    double mn = kNaN, mx = kNaN;
    for (std::size_t k = 0; k < x.size(); ++k) {
      if (!takes_part(x, y, mask, k, opt.spacing)) continue;
      mn = std::isnan(mn) ? x[k] : std::min(mn, x[k]);
      mx = std::isnan(mx) ? x[k] : std::max(mx, x[k]);
    }
    if (std::isnan(lo)) lo = mn;
    if (std::isnan(hi)) hi = mx;
    if (std::isnan(lo) || std::isnan(hi)) return {kNaN, kNaN};
    if (lo == hi) {
      if (opt.spacing == BinSpacing::log) {
        lo /= 2;
        hi *= 2;
      } else {
        const double w = lo == 0 ? 0.5 : 0.5 * std::abs(lo);
        lo -= w;
        hi += w;
      }
    }
  }
  return {lo, hi};
}

// Edges lo + i (hi - lo)/n (linear) or lo (hi/lo)^(i/n) (log); the end edges are exactly lo and hi.
std::vector<double> bin_edges(double lo, double hi, std::size_t nbins, BinSpacing spacing) {
  std::vector<double> e(nbins + 1);
  for (std::size_t i = 0; i <= nbins; ++i) {
    const double t = double(i) / double(nbins);
    e[i] = spacing == BinSpacing::linear ? lo + t * (hi - lo) : std::exp(std::log(lo) + t * std::log(hi / lo));
  }
  e.front() = lo;
  e.back() = hi;
  return e;
}

// Binary search: bin i holds edges[i] <= x < edges[i+1]; the last bin also holds x == edges.back().
long bin_index(const std::vector<double>& edges, double x) {
  if (edges.size() < 2 || !(x >= edges.front()) || !(x <= edges.back())) return -1;
  const auto it = std::upper_bound(edges.begin(), edges.end(), x);
  const long i = long(it - edges.begin()) - 1;
  return std::min(i, long(edges.size()) - 2);
}

// Per bin: count, mean of x, mean of y, sample standard deviation of y (two-pass, no cancellation).
std::vector<Bin> bin_by(const std::vector<double>& x, const std::vector<double>& y, const std::vector<bool>& mask,
                        const BinOptions& opt) {
  check_sizes(x, y, mask);
  if (opt.nbins == 0) throw std::invalid_argument("bin_by: nbins must be positive");
  const auto [lo, hi] = bin_limits(x, y, mask, opt);
  if (std::isnan(lo) || std::isnan(hi)) return {};
  if (!(lo < hi) || (opt.spacing == BinSpacing::log && !(lo > 0)))
    throw std::invalid_argument("bin_by: need lo < hi (and lo > 0 for log bins)");
  const std::vector<double> edges = bin_edges(lo, hi, opt.nbins, opt.spacing);

  std::vector<Bin> bins(opt.nbins);
  std::vector<double> sx(opt.nbins, 0), sy(opt.nbins, 0), ss(opt.nbins, 0);
  std::vector<long> idx(x.size(), -1);
  for (std::size_t k = 0; k < x.size(); ++k) {
    if (!takes_part(x, y, mask, k, opt.spacing)) continue;
    idx[k] = bin_index(edges, x[k]);
    if (idx[k] < 0) continue;
    const std::size_t i = std::size_t(idx[k]);
    ++bins[i].count;
    sx[i] += x[k];
    sy[i] += y[k];
  }
  for (std::size_t i = 0; i < opt.nbins; ++i) {
    bins[i].lo = edges[i];
    bins[i].hi = edges[i + 1];
    const double n = double(bins[i].count);
    bins[i].x_mean = bins[i].count ? sx[i] / n : kNaN;
    bins[i].mean = bins[i].count ? sy[i] / n : kNaN;
  }
  for (std::size_t k = 0; k < x.size(); ++k)
    if (idx[k] >= 0) {
      const double r = y[k] - bins[std::size_t(idx[k])].mean;
      ss[std::size_t(idx[k])] += r * r;
    }
  for (std::size_t i = 0; i < opt.nbins; ++i)
    bins[i].stddev = bins[i].count >= 2 ? std::sqrt(ss[i] / double(bins[i].count - 1)) : kNaN;
  return bins;
}

}  // namespace demcheck
