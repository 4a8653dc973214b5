// SPDX-License-Identifier: MIT
// Binning of one per-cell quantity y against another x over a mask (physics.md §5.4: "plot the bin
// mean of mu; the supplement also shows the standard deviation").
#pragma once
#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

namespace demcheck {

enum class BinSpacing { linear, log };

struct BinOptions {
  std::size_t nbins = 20;
  BinSpacing spacing = BinSpacing::log;
  // Limits of the binned x range; NaN = automatic: the smallest and largest x among the points that
  // take part (masked, x and y finite, and x > 0 for log spacing).
  double lo = std::numeric_limits<double>::quiet_NaN();
  double hi = std::numeric_limits<double>::quiet_NaN();
};

// One bin [lo, hi) (the last bin also holds x == hi). Empty bins are kept (count 0, NaN statistics)
// so that every binning with the same limits has the same bins, bin i comparable across runs.
struct Bin {
  double lo = 0, hi = 0;
  double x_mean = std::numeric_limits<double>::quiet_NaN();  // mean of x of the bin's points (NaN if empty)
  double mean = std::numeric_limits<double>::quiet_NaN();    // mean of y (NaN if empty)
  double stddev = std::numeric_limits<double>::quiet_NaN();  // sample std of y, divisor count-1 (NaN if count<2)
  std::size_t count = 0;
};

// The limits bin_by would use (automatic ones resolved); {NaN, NaN} when no point takes part.
// Equal automatic limits are widened: linear by 0.5 |x| each way (0.5 if x = 0), log by a factor 2.
std::pair<double, double> bin_limits(const std::vector<double>& x, const std::vector<double>& y,
                                     const std::vector<bool>& mask, const BinOptions& opt);

// nbins + 1 edges between lo and hi, equally spaced in x (linear) or in ln x (log).
std::vector<double> bin_edges(double lo, double hi, std::size_t nbins, BinSpacing spacing);

// Bins y against x over the points k with mask[k] (empty mask = all), finite x and y, x inside
// [lo, hi] and, for log spacing, x > 0. Returns nbins bins, or none when the limits are undefined.
// Throws std::invalid_argument on size mismatch, nbins = 0, or lo >= hi / lo <= 0 (log) given.
std::vector<Bin> bin_by(const std::vector<double>& x, const std::vector<double>& y, const std::vector<bool>& mask,
                        const BinOptions& opt);

// Index of the bin holding x among the given edges, or -1 when outside [edges.front(), edges.back()].
long bin_index(const std::vector<double>& edges, double x);

}  // namespace demcheck
