// SPDX-License-Identifier: MIT
// Half Verlet list with skin: every pair i < j whose surfaces are closer than `skin`, built from a
// cell list. Tangential histories travel with their pair across rebuilds. The list stays valid
// while no particle moved more than skin/2 (Lees-Edwards: plus the change of the image offset).
#pragma once
#include <cstdint>
#include <utility>
#include <vector>

#include "core/geometry/box.hpp"
#include "core/neighbor/cell_list.hpp"

namespace demcheck {

using Pair = std::pair<std::int32_t, std::int32_t>;

class VerletList {
 public:
  explicit VerletList(double skin = 0.1) : skin_(skin) {}

  // Rebuild from positions (must be wrapped into the box) and radii. If `history` is non-null it is
  // carried over: on return it is aligned with pairs(), zero for new pairs.
  // With `brute_force` the candidate pairs come from the plain O(N^2) loop instead of the cells
  // (the reference path; same pairs, same order). With `keep_reference` the positions and offset
  // the skin criterion measures from are left as they were (brute-force mode between rebuilds).
  void build(const Box& box, const std::vector<Vec3>& x, const std::vector<double>& radius,
             int dimension, std::vector<Vec3>* history, bool brute_force = false,
             bool keep_reference = false);

  // True when some pair may have come within contact range since the last build.
  bool needs_rebuild(const Box& box, const std::vector<Vec3>& x) const;

  const std::vector<Pair>& pairs() const { return pairs_; }
  double skin() const { return skin_; }
  long builds() const { return builds_; }
  // Changes whenever pairs() may have changed (every build, also in brute-force mode, and restore):
  // what a cache of per-pair data compares against.
  std::uint64_t version() const { return version_; }
  double accumulated_offset() const { return le_shift_; }
  void advance_offset(double ds) { le_shift_ += ds; }

  // Checkpoint/restart: the positions the skin criterion measures from, and a restore of the whole
  // list state so that a resumed run rebuilds on the same steps as an uninterrupted one.
  const std::vector<Vec3>& reference_positions() const { return x_at_build_; }
  void restore(std::vector<Pair> pairs, std::vector<Vec3> x_at_build, double le_shift, long builds) {
    pairs_ = std::move(pairs);
    x_at_build_ = std::move(x_at_build);
    le_shift_ = le_shift;
    builds_ = builds;
    ++version_;
  }

 private:
  double skin_;
  std::vector<Pair> pairs_;
  std::vector<Vec3> x_at_build_;
  double le_shift_ = 0.0;  // Lees-Edwards offset travelled since the last build (not wrapped)
  long builds_ = 0;
  std::uint64_t version_ = 0;
  CellList cells_;
};

// The brute-force O(N^2) oracle: every pair i < j in contact (centre distance < R_i + R_j).
std::vector<Pair> brute_force_contacts(const Box& box, const std::vector<Vec3>& x,
                                       const std::vector<double>& radius);

}  // namespace demcheck
