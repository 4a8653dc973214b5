// SPDX-License-Identifier: MIT
// The `analysis:` block shared by golden.yaml and sweep files: which frames, which grid, how many
// time blocks and bootstrap resamples, how the yield metrics bin. Keys: from, to, axes, width,
// spacing, layers, blocks, resamples, yield_bins, yield_min_count, yield_plateau_bins,
// max_fixed_fraction, drum: scene | {center: [x, z], radius: R}.
#pragma once
#include "core/analysis/analyze.hpp"
#include "core/util/yaml_reader.hpp"

namespace demcheck {

// Reads the keys present in `a` into `o` (absent keys keep o's values). InputError on bad values.
void read_analysis_options(const MapReader& a, AnalyzeOptions& o);

}  // namespace demcheck
