// SPDX-License-Identifier: MIT
#include "core/verify/golden_tolerances.hpp"

#include <cmath>
#include <filesystem>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "core/io/io_error.hpp"
#include "core/util/atomic_file.hpp"
#include "core/util/provenance.hpp"
#include "core/util/yaml_reader.hpp"
#include "core/verify/prediction.hpp"

namespace demcheck {
namespace {

// A tolerance never below these (absolute) floors, whatever the seed spread: the resolution at
// which the numbers mean something for a CI-size run [CHOICE, documented in golden/README.md].
double floor_of(const std::string& metric) {
  if (metric == "c_mu") return 0.01;
  if (metric == "phi_mean") return 0.003;
  if (metric == "mu_mean") return 0.005;
  if (metric == "angle_of_repose") return 0.5;      // degrees: the surface fit's resolution at CI size
  if (metric == "flowing_layer_depth") return 0.25;  // d: half the profile's sampling step
  // cells: a layer whose Pe, M or lambda sits at its threshold goes either way in another sample,
  // which seeds that agree (spread 0) do not show
  if (metric == "n_closed" || metric == "n_valid") return 2.0;
  return 0.0;
}
// The chance that another sample (another seed, compiler, machine, or a core change that sums in
// another order) falls outside one metric's tolerance, were the metric normal. With the 122
// metrics of the eleven regimes, the whole CI check then fails another sample about once in 80.
constexpr double kFalseAlarm = 1e-4;
constexpr double kRelFloor = 0.01;  // and never below 1 % of the reference

std::string seed_list(const std::vector<std::uint64_t>& seeds) {
  bool consecutive = seeds.size() > 2;
  for (std::size_t i = 1; i < seeds.size(); ++i) consecutive = consecutive && seeds[i] == seeds[i - 1] + 1;
  return consecutive ? fmt::format("{}-{}", seeds.front(), seeds.back()) : fmt::format("{}", fmt::join(seeds, ", "));
}

}  // namespace

GoldenTolerance tolerance_from_spread(const std::string& metric, const SeedSpread& s,
                                      const std::vector<std::uint64_t>& seeds) {
  const double t = student_t_quantile(1.0 - 0.5 * kFalseAlarm, int(s.n) - 1);
  const double half = prediction_half_width(int(s.n), s.std, kFalseAlarm);
  GoldenTolerance tol;
  tol.abs = std::max(half, floor_of(metric));
  tol.rel = kRelFloor;
  tol.reason = fmt::format(
      "prediction interval of one new sample from {} seeds {}: t = {:.3g} (Student, {} degrees of freedom, "
      "two-sided {:g}) x sigma {:.3g} x sqrt(1 + 1/{}) = {:.3g}; at least {} absolute and {} of the reference. "
      "Another seed, compiler, machine or summation order is another sample of the same statistics",
      s.n == seeds.size() ? fmt::format("the {}", s.n) : fmt::format("{} of the {} (the others leave it undefined)", s.n, seeds.size()),
      seed_list(seeds), t, s.n - 1, kFalseAlarm, s.std, s.n, half, floor_of(metric), kRelFloor);
  return tol;
}

GoldenTolerance for_mean_of(const std::string& metric, const GoldenTolerance& one, std::size_t n, std::size_t k) {
  if (k <= 1 || one.by_hand || n < 2) return one;
  const double shrink = std::sqrt((1.0 / double(k) + 1.0 / double(n)) / (1.0 + 1.0 / double(n)));
  GoldenTolerance t = one;
  t.abs = std::max(floor_of(metric), one.abs * shrink);
  t.reason = fmt::format("for the mean of {} seeds: max({:.3g} x sqrt((1/{} + 1/{}) / (1 + 1/{})), floor {}) = {:.3g}. {}",
                         k, one.abs, k, n, n, floor_of(metric), t.abs, one.reason);
  return t;
}

ToleranceFile read_tolerance_file(const std::string& path) {
  const YamlDoc doc = YamlDoc::from_file(path);
  const MapReader root = doc.root();
  ToleranceFile out;
  for (const std::string& size : root.keys()) {
    if (size != "ci" && size != "paper")
      throw root.error(size, "expected the sections 'ci' and 'paper' (a file without sections predates 2026-12-22: "
                             "rerun `demcheck golden regen`)");
    const MapReader section = root.map(size);
    for (const std::string& metric : section.keys()) {
      const MapReader t = section.map(metric);
      out[size][metric] = GoldenTolerance{t.nonnegative_or<double>("abs", 0.0), t.nonnegative_or<double>("rel", 0.0),
                                          t.optional<std::string>("reason", ""), t.optional<bool>("by_hand", false)};
    }
  }
  root.finish();
  return out;
}

void write_tolerances(const GoldenRegime& g, const std::string& size, const std::map<std::string, SeedSpread>& stats,
                      const std::function<void(const std::string&)>& log) {
  const std::vector<std::uint64_t>& seeds = g.sizes.at(size).seeds;
  const std::string path = g.dir + "/tolerances.yaml";
  if (seeds.size() < 2) {
    if (log) log(fmt::format("{}: one seed gives no spread; the {} tolerances stay as they are", path, size));
    return;
  }
  ToleranceFile file = std::filesystem::exists(path) ? read_tolerance_file(path) : ToleranceFile{};
  std::map<std::string, GoldenTolerance> fresh;
  for (const auto& [metric, t] : file[size])
    if (t.by_hand) fresh[metric] = t;  // kept, measured or not
  for (const auto& [metric, spread] : stats) {
    if (fresh.count(metric)) continue;
    if (spread.n >= 2) {
      fresh[metric] = tolerance_from_spread(metric, spread, seeds);
    } else {
      GoldenTolerance t;
      t.abs = floor_of(metric);
      t.rel = spread.n == 1 ? kRelFloor : 0.0;
      t.reason = spread.n == 1 ? fmt::format("defined in one seed only: its floor ({}) and {} of the reference",
                                             floor_of(metric), kRelFloor)
                               : "undefined in every seed: a check agrees only where it is undefined too";
      fresh[metric] = t;
    }
  }
  file[size] = fresh;
  YAML::Emitter e;
  e << YAML::Comment(fmt::format("Tolerances of {}, per size; the {} section was written by `demcheck golden regen` "
                                 "on {}. An entry with by_hand: true is kept by regen; write its reason.",
                                 g.name, size, utc_now_iso()));
  e << YAML::BeginMap;
  for (const auto& [sz, section] : file) {
    e << YAML::Key << sz << YAML::Value << YAML::BeginMap;
    for (const auto& [metric, t] : section) {
      e << YAML::Key << metric << YAML::Value << YAML::BeginMap << YAML::Key << "abs" << YAML::Value << t.abs
        << YAML::Key << "rel" << YAML::Value << t.rel << YAML::Key << "reason" << YAML::Value << t.reason;
      if (t.by_hand) e << YAML::Key << "by_hand" << YAML::Value << true;
      e << YAML::EndMap;
    }
    e << YAML::EndMap;
  }
  e << YAML::EndMap;
  write_file_atomically(path, std::string(e.c_str()) + "\n");
  if (log) log("wrote " + path + " (" + size + ")");
}

std::map<std::string, GoldenTolerance> read_tolerances(const GoldenRegime& g, const std::string& size,
                                                       bool* fell_back) {
  const std::string path = g.dir + "/tolerances.yaml";
  const ToleranceFile file = read_tolerance_file(path);
  const bool own = file.count(size) > 0;
  if (!own && !file.count("ci"))
    throw IoError(path + ": no '" + size + "' section" + (size == "ci" ? "" : " nor a 'ci' one") + " (regen it)");
  if (fell_back) *fell_back = !own;
  return file.at(own ? size : "ci");
}

}  // namespace demcheck
