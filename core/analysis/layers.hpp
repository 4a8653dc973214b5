// SPDX-License-Identifier: MIT
// Horizontal layers of variable thickness (physics.md §2.6): the paper averages its quasi-2D
// transport and gravity-flow data "over horizontal layers of variable thickness depending on the
// particle volume fraction" [PAPER; the rule itself is not given, NOT VERIFIED]. The rule here is
// physics.md's proposal [CHOICE]: each layer holds the same time-averaged solid, integral phi dz =
// `solid` d, so layers are thin where the packing is dense and wide where it is dilute, with the
// thickness kept within [min d, max d]. phi comes from the grains' exact sphere slices (the solid
// volume of each grain between two heights), averaged over the frames, so the rule needs no kernel.
// The layers then carry the usual coarse-graining (coarse_grain.hpp): cell averages of the
// Gaussian-smoothed fields over each layer, the contact stress from the part of each branch vector
// inside it; with a kernel width small against the layers they are the layers' mass-weighted
// averages over the grains' centres.
#pragma once
#include <vector>

#include "core/io/snapshot.hpp"

namespace demcheck {

struct LayerRule {
  double solid = 0.125;  // integral of phi over a layer, in d: d/4 thick where phi = 0.5
  double min = 0.1;      // thinnest layer, in d
  double max = 5.0;      // thickest layer, in d
};

class SolidProfile {
 public:
  // Fine bins of `bin` over [lo, hi] (heights along z).
  SolidProfile(double lo, double hi, double bin);
  void add(const Snapshot& s);  // every grain, glued ones included: the solid phi is made of
  // The time-averaged solid volume fraction of fine bin j.
  double phi(std::size_t j) const;
  std::size_t bins() const { return solid_.size(); }
  // Layer edges from lo to hi by `rule` (lengths in units of d). Throws std::invalid_argument when
  // the rule is not 0 < min <= max, solid > 0, or no frame was added.
  std::vector<double> edges(const LayerRule& rule, double d) const;

 private:
  double lo_, hi_, bin_;
  std::vector<double> solid_;  // solid volume per fine bin, summed over frames
  double area_ = 0;            // L_x L_y of the frames (2D: the slab's y edge)
  double frames_ = 0;
};

}  // namespace demcheck
