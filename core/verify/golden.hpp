// SPDX-License-Identifier: MIT
// Golden datasets (golden/<regime>/): a regime's scenes, the analysis that reduces a run to a few
// numbers, the reference values the core produced and the tolerance of each, with its reason.
//
//   golden.yaml      regime, description, sizes {ci, paper}: {scene, seeds}, analysis options
//   reference.json   per size: per metric the mean, standard deviation and values over the seeds,
//                    and who produced them (command, git revision, date, wall time)
//   tolerances.yaml  per size and metric: abs (and/or rel) and the reason
//
// `regen` runs every seed of a size and writes reference.json and the size's tolerances (the
// prediction interval of one new sample from the seeds' spread, never below a floor:
// core/verify/golden_tolerances.hpp). `check` runs the size's first `check` seeds (or as many
// from another seed on) and compares the mean of each metric with the reference mean.
#pragma once
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/analysis/analyze.hpp"

namespace demcheck {

struct GoldenSize {
  std::string scene;              // path relative to the regime folder
  std::vector<std::uint64_t> seeds;
  // How many seeds `check` runs (the first ones) and averages (golden.yaml `check`, default 1): the
  // tolerance of a mean of k falls as sqrt(1/k + 1/n), so a cheap regime checks more than one.
  std::size_t check = 1;
};

struct GoldenRegime {
  std::string name, dir, description;
  std::map<std::string, GoldenSize> sizes;  // "ci", "paper"
  AnalyzeOptions analysis;                  // inputs are filled in per run
  // `demcheck validate`: largest relative scatter of the closed cells about mu = c_mu sqrt(Pe)
  // that still counts as on the law (golden.yaml `law_max_scatter`).
  double law_max_scatter = 0.15;
};

struct GoldenTolerance {
  double abs = 0.0, rel = 0.0;    // pass when |measured - reference| <= max(abs, rel |reference|)
  std::string reason;
  bool by_hand = false;           // set by hand: regen keeps it, and it is the same for a mean of seeds
};

struct GoldenRow {
  std::string metric;
  double reference = 0, measured = 0, tolerance = 0;
  bool pass = false;
  std::string reason;
};

struct GoldenCheck {
  std::string regime, size;
  std::vector<GoldenRow> rows;
  std::vector<std::uint64_t> seeds;  // the seeds run; the metrics are their mean
  double run_seconds = 0;
  bool pass() const;
};

// Reads golden.yaml of the folder; InputError with file:line:col on bad content.
GoldenRegime load_golden(const std::string& dir);
// The numbers a run is reduced to (over the valid cells of the time-averaged fields).
std::map<std::string, double> golden_metrics(const AnalyzeResult& r);
// Runs one seed of a size (H5MD into work_dir) and reduces it; `log` gets progress lines. The
// trajectory is removed once analysed (a CI-size transport run writes about 0.6 GB of frames)
// unless keep_runs.
std::map<std::string, double> run_golden(const GoldenRegime& g, const std::string& size, std::uint64_t seed,
                                         const std::string& work_dir, const std::function<void(const std::string&)>& log,
                                         double* seconds = nullptr, bool keep_runs = false);
// Every seed of the size; rewrites reference.json and the size's section of tolerances.yaml.
void regen_golden(const GoldenRegime& g, const std::string& size, const std::string& work_dir,
                  const std::function<void(const std::string&)>& log, bool keep_runs = false);
// Metrics (of any run, from any code; or the mean of `samples` runs) against reference.json within
// tolerances.yaml.
GoldenCheck compare_golden(const GoldenRegime& g, const std::string& size, const std::map<std::string, double>& m,
                           std::size_t samples = 1);
// The mean of the size's first `check` seeds (or of `check` seeds from `seed` on: another sample)
// against reference.json within tolerances.yaml.
GoldenCheck check_golden(const GoldenRegime& g, const std::string& size, const std::string& work_dir,
                         const std::function<void(const std::string&)>& log,
                         std::optional<std::uint64_t> seed = std::nullopt, bool keep_runs = false);

}  // namespace demcheck
