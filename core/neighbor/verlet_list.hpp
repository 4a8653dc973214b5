// SPDX-License-Identifier: MIT
// Half Verlet list with skin: every pair i < j whose surfaces are closer than `skin`, built from a
// cell list. Tangential histories travel with their pair across rebuilds. The list stays valid
// while no particle moved more than skin/2 (Lees-Edwards: plus the change of the image offset).
//
// Inside it, a second level: near(), the indices (ascending) of the listed pairs whose surfaces are
// closer than the thin `near_skin`, refiltered from the list whenever something moved more than
// near_skin/2 since. The contact loop visits only those: every touching pair is in it, in the
// list's order, so the forces are the same bits as a pass over the whole list, at a fraction of
// the pairs (the list's skin is sized for rare cell-list rebuilds; the near skin adapts so that
// the refilters cost what the near pairs that do not touch cost, verlet_list.cpp).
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
  explicit VerletList(double skin = 0.1) : skin_(skin), near_skin_(kNearFraction * skin) {}
  // The near skin: it starts at kNearFraction of the skin and adapts within [kNearMin, kNearMax]
  // of it to balance the per-step test of the near pairs against the refilters
  // (verlet_list.cpp; measured: docs/benchmarks.md). kRefilterCost: the cost of refiltering one
  // listed pair over that of testing one near pair.
  static constexpr double kNearFraction = 0.1, kNearMin = 0.005, kNearMax = 0.25, kRefilterCost = 2.0;

  // Rebuild from positions (must be wrapped into the box) and radii. If `history` is non-null it is
  // carried over: on return it is aligned with pairs(), zero for new pairs.
  // With `brute_force` the candidate pairs come from the plain O(N^2) loop instead of the cells
  // (the reference path; same pairs, same order). With `keep_reference` the positions and offset
  // the skin criterion measures from are left as they were (brute-force mode between rebuilds).
  void build(const Box& box, const std::vector<Vec3>& x, const std::vector<double>& radius,
             int dimension, std::vector<Vec3>* history, bool brute_force = false,
             bool keep_reference = false);

  // True when some pair may have come within contact range since the last build. With `affine`
  // (nothing but the Lees-Edwards images has deformed the box since the build) a Lees-Edwards box
  // measures displacements in the sheared frame (verlet_list.cpp derives the criterion). It also
  // decides whether near() is due for a refilter (refresh_near).
  bool needs_rebuild(const Box& box, const std::vector<Vec3>& x, const std::vector<double>& radius,
                     bool affine = true);

  // After needs_rebuild (and build, if it said so): refilter near() if it is due or the list
  // changed. Listed pairs that leave near() are apart, so their tangential history (if given) is
  // cleared, as the contact loop would have cleared it.
  void refresh_near(const Box& box, const std::vector<Vec3>& x, const std::vector<double>& radius,
                    std::vector<Vec3>* history);
  const std::vector<std::uint32_t>& near() const { return near_; }
  // Whether near() was filtered from the current list (refresh_near after every build).
  bool near_current() const { return near_version_ == version_; }
  // Changes whenever near() may have changed (a cache of per-near-pair data compares against it).
  std::uint64_t near_version() const { return near_stamp_; }
  double near_skin() const { return near_skin_; }
  // The adaptation's state, for checkpoints: steps since the near list's refilter, its pairs
  // that did not touch then, the list's size at its build.
  struct NearAdaptation {
    double near_skin;
    long age, extra, pairs_at_build;
  };
  NearAdaptation near_adaptation() const { return {near_skin_, near_age_, near_extra_, pairs_at_build_}; }
  long near_refreshes() const { return near_refreshes_; }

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
  // The near list's schedule travels too (its reference positions and offset; empty: unknown, the
  // list is then checked in full). Its content restarts as every listed pair, a valid superset
  // until its next refilter, which comes on the same step as in an uninterrupted run.
  const std::vector<Vec3>& near_reference_positions() const { return x_at_near_; }
  double near_reference_offset() const { return le_shift_at_near_; }
  // Without `adaptation` (an older checkpoint) the near skin restarts at kNearFraction.
  void restore(std::vector<Pair> pairs, std::vector<Vec3> x_at_build, double le_shift, long builds,
               std::vector<Vec3> x_at_near = {}, double le_shift_at_near = 0.0, long near_refreshes = 0,
               const NearAdaptation* adaptation = nullptr) {
    pairs_ = std::move(pairs);
    x_at_build_ = std::move(x_at_build);
    le_shift_ = le_shift;
    builds_ = builds;
    ++version_;
    x_at_near_ = std::move(x_at_near);
    le_shift_at_near_ = le_shift_at_near;
    near_builds_ = builds_;
    near_refreshes_ = near_refreshes;
    near_.resize(pairs_.size());
    for (std::size_t k = 0; k < near_.size(); ++k) near_[k] = static_cast<std::uint32_t>(k);
    near_version_ = version_;
    near_due_ = false;
    ++near_stamp_;
    const NearAdaptation fresh{kNearFraction * skin_, 0, 0, static_cast<long>(pairs_.size())};
    const NearAdaptation& a = adaptation ? *adaptation : fresh;
    near_skin_ = a.near_skin;
    near_age_ = a.age;
    near_extra_ = a.extra;
    pairs_at_build_ = a.pairs_at_build;
  }

 private:
  double skin_;
  std::vector<Pair> pairs_;
  std::vector<Vec3> x_at_build_;
  double le_shift_ = 0.0;  // Lees-Edwards offset travelled since the last build (not wrapped)
  long builds_ = 0;
  std::uint64_t version_ = 0;
  CellList cells_;
  double near_skin_;
  std::vector<std::uint32_t> near_;
  std::vector<Vec3> x_at_near_;
  double le_shift_at_near_ = 0.0;
  std::uint64_t near_version_ = ~std::uint64_t{0};  // version_ the near list was filtered from
  long near_builds_ = -1;                           // builds_ at the last refilter of the schedule
  bool near_due_ = true;                            // set by needs_rebuild
  long near_age_ = 0;                               // needs_rebuild calls since the schedule's refilter
  long near_extra_ = 0;                             // near pairs apart at that refilter
  long pairs_at_build_ = 0;                         // pairs_.size() at the last build
  double adapted_near_skin() const;
  long near_refreshes_ = 0;
  std::uint64_t near_stamp_ = 0;                    // near_version()
};

// The brute-force O(N^2) oracle: every pair i < j in contact (centre distance < R_i + R_j).
std::vector<Pair> brute_force_contacts(const Box& box, const std::vector<Vec3>& x,
                                       const std::vector<double>& radius);

}  // namespace demcheck
