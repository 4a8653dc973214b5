// SPDX-License-Identifier: MIT
// The golden tolerances (golden/<regime>/tolerances.yaml): the rule that turns the seed-to-seed
// spread of a metric into its tolerance, and the file, one section per size:
//
//   ci:
//     c_mu: {abs: 0.035, rel: 0.01, reason: "..."}
//     angle_of_repose: {abs: 2.0, rel: 0, reason: "...", by_hand: true}   # regen keeps it as it is
//   paper: ...                                                            # optional
//
// A size without a section is checked with the ci section's tolerances.
#pragma once
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "core/verify/golden.hpp"

namespace demcheck {

// A metric over the seeds that define it (NaN ones, e.g. c_mu without a closed cell, left out).
struct SeedSpread {
  double mean = 0, std = 0;  // std with n - 1 in its denominator
  std::size_t n = 0;
};

// tolerances.yaml: size -> metric -> tolerance. InputError with file:line:col on bad content (a
// file without sections, a key that is not a size or not a tolerance's).
using ToleranceFile = std::map<std::string, std::map<std::string, GoldenTolerance>>;
ToleranceFile read_tolerance_file(const std::string& path);

// The tolerance the rule gives a metric: the half-width of the prediction interval of one new
// sample (core/verify/prediction.hpp) at a false-alarm probability of 1e-4, never below the
// metric's absolute floor nor 1 % of the reference. n >= 2.
GoldenTolerance tolerance_from_spread(const std::string& metric, const SeedSpread& s,
                                      const std::vector<std::uint64_t>& seeds);

// The tolerance of the mean of k checked seeds, from the entry for one (n reference seeds): a
// generated entry's spread part shrinks by sqrt((1/k + 1/n) / (1 + 1/n)), never below the metric's
// floor; an entry set by hand is what it says.
GoldenTolerance for_mean_of(const std::string& metric, const GoldenTolerance& one, std::size_t n, std::size_t k);

// Rewrites the size's section from the spread (entries marked by_hand are kept, measured or not;
// the other section too). With one seed there is no spread: the section is left as it is. A metric
// defined in fewer than two seeds gets its floor.
void write_tolerances(const GoldenRegime& g, const std::string& size, const std::map<std::string, SeedSpread>& stats,
                      const std::function<void(const std::string&)>& log);

// Every metric's tolerance for the size (its section, else the ci section's). InputError with
// file:line:col on bad content; `fell_back` tells whether the ci section stood in.
std::map<std::string, GoldenTolerance> read_tolerances(const GoldenRegime& g, const std::string& size,
                                                       bool* fell_back = nullptr);

}  // namespace demcheck
