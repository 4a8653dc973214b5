// SPDX-License-Identifier: MIT
#include "core/analysis/analysis_yaml.hpp"

namespace demcheck {

void read_analysis_options(const MapReader& a, AnalyzeOptions& o) {
  o.t_from = a.optional<double>("from", o.t_from);
  o.t_to = a.optional<double>("to", o.t_to);
  if (a.has("axes")) {
    const std::string axes = a.choice("axes", {"z", "x", "xz", "xy", "yz", "xyz"});
    o.axes = {axes.find('x') != std::string::npos, axes.find('y') != std::string::npos,
              axes.find('z') != std::string::npos};
  }
  if (a.has("width")) o.width = {a.positive<double>("width")};
  if (a.has("spacing")) o.spacing = {a.positive<double>("spacing")};
  if (auto l = a.optional_map("layers")) {  // variable layers (layers.hpp): {solid, min, max} in d
    o.variable_layers = true;
    o.layer_rule.solid = l->positive_or<double>("solid", o.layer_rule.solid);
    o.layer_rule.min = l->positive_or<double>("min", o.layer_rule.min);
    o.layer_rule.max = l->positive_or<double>("max", o.layer_rule.max);
    if (o.layer_rule.max < o.layer_rule.min) throw l->error("max", "the thickest layer must not be thinner than 'min'");
    l->finish();
  }
  o.blocks = std::size_t(a.positive_or<std::int64_t>("blocks", std::int64_t(o.blocks)));
  o.bootstrap.resamples = std::size_t(a.positive_or<std::int64_t>("resamples", std::int64_t(o.bootstrap.resamples)));
  // Yield-metric binning (docs/summary_keys.md): coarser for small data sets.
  o.yield.nbins = std::size_t(a.positive_or<std::int64_t>("yield_bins", std::int64_t(o.yield.nbins)));
  o.yield.min_count = std::size_t(a.positive_or<std::int64_t>("yield_min_count", std::int64_t(o.yield.min_count)));
  o.yield.plateau_bins =
      std::size_t(a.positive_or<std::int64_t>("yield_plateau_bins", std::int64_t(o.yield.plateau_bins)));
  // A cell with more of its density from glued grains is wall, not flow (RheologyOptions).
  o.rheology.max_fixed_fraction = a.optional<double>("max_fixed_fraction", o.rheology.max_fixed_fraction);
  if (!(o.rheology.max_fixed_fraction >= 0 && o.rheology.max_fixed_fraction <= 1))
    throw a.error("max_fixed_fraction", "a share of the density, from 0 to 1");
  if (a.has("drum") && !a.has_map("drum")) {
    if (a.required<std::string>("drum") != "scene")
      throw a.error("drum", "expected 'scene' (the drum of the scene that is analysed) or {center: [x, z], radius: R}");
    o.drum_from_scene = true;
  } else if (auto d = a.optional_map("drum")) {
    const std::vector<double> c = d->list<double>("center", 2);
    DrumGeometry g;
    g.center_x = c[0];
    g.center_z = c[1];
    g.radius = d->positive<double>("radius");
    d->finish();
    o.drum = g;
  }
}

}  // namespace demcheck
