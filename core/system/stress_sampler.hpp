// SPDX-License-Identifier: MIT
// The contact stress along z sampled during a run and averaged between frames (scene key
// output.contact_stress; Snapshot::contact_stress). A frame's contact list is one instant, and an
// impact's force lasts about t_c: frames far apart against t_c see too few impacts, and the
// layer-averaged stress of a collisional flow then misses its momentum balance by several
// percent (golden/README.md, "Sampling the contacts"). A sampler folds the contacts of every n-th
// step into fine bins of height, so a frame carries the mean over all the steps it stands for.
//
// Each contact c adds T_c = f_c (x) b_c (the force on i, b = x_i - x_j; walls: x_i - contact
// point) times the fraction of its branch segment [z_i - b_z, z_i] inside each bin: the same line
// integral the coarse-graining of a frame's contacts takes (core/analysis/coarse_grain.hpp), with
// the segment's position kept to one bin. The bins tile the box's z extent; under periodic z they
// tile the period exactly (the bin is shrunk to Lz / round(Lz / bin)) and a segment wraps; a part
// above an open top (or below the box) is dropped and counted (StressProfile::outside). The bins
// are fixed by the built box: a scene that compresses its box refuses the sampler.
#pragma once
#include <cstdint>
#include <vector>

#include "core/io/snapshot.hpp"
#include "core/system/system.hpp"

namespace demcheck {

// Adds t times the fraction of the segment [zi - bz, zi] inside each bin k (spanning
// [lo + k bin, lo + (k + 1) bin]) to bins[k]; a segment shorter than 1e-12 bin goes whole to the
// bin of zi. Periodic: bins.size() bins tile one period and the segment wraps. Returns false when
// part of the segment lay outside the bins (never, periodic).
bool fold_segment(double zi, double bz, const Mat3& t, double lo, double bin, bool periodic, std::vector<Mat3>& bins);

class StressSampler {
 public:
  // Bins of height `bin` (> 0) over the box's z extent, for the particles of `s` (their ids are
  // looked up once: a run does not reorder particles).
  StressSampler(const System& s, double bin);

  // One sampled step: the contacts its force pass collected, at the particles' current positions.
  void add(const System& s, const std::vector<SnapshotContact>& contacts);
  // The mean over the samples since the last take (empty values and samples = 0 if none), and a
  // fresh start.
  StressProfile take();

  double lo() const { return lo_; }
  double bin() const { return bin_; }
  std::size_t bins() const { return sum_.size(); }

  // The running sums, for a checkpoint: 9 doubles a bin (row-major), then samples and outside.
  std::vector<double> state() const;
  // Throws std::invalid_argument when `state` is not of this sampler's size.
  void restore(const std::vector<double>& state);

 private:
  double lo_ = 0, bin_ = 0;
  bool periodic_ = false;
  std::vector<Mat3> sum_;
  std::int64_t samples_ = 0;
  double outside_ = 0;  // contacts partly outside, summed over the samples
  std::vector<std::int64_t> dense_;                   // id -> index when the ids are dense
  std::vector<std::pair<std::int64_t, std::size_t>> sparse_;  // else sorted (id, index)
  std::size_t index_of(std::int64_t id) const;
};

}  // namespace demcheck
