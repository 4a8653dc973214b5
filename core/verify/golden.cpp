// SPDX-License-Identifier: MIT
#include "core/verify/golden.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/analysis/analysis_yaml.hpp"
#include "core/integrate/run.hpp"
#include "core/io/io_error.hpp"
#include "core/util/atomic_file.hpp"
#include "core/util/provenance.hpp"
#include "core/util/yaml_reader.hpp"
#include "core/verify/golden_tolerances.hpp"

namespace demcheck {
namespace {

nlohmann::json read_json(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw IoError(path + ": cannot open (run `demcheck golden regen` first)");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw IoError(path + ": not valid JSON: " + e.what());
  }
}

}  // namespace

bool GoldenCheck::pass() const {
  for (const GoldenRow& r : rows)
    if (!r.pass) return false;
  return !rows.empty();
}

GoldenRegime load_golden(const std::string& dir) {
  const std::string path = dir + "/golden.yaml";
  const YamlDoc doc = YamlDoc::from_file(path);
  const MapReader root = doc.root();
  GoldenRegime g;
  g.dir = dir;
  g.name = root.required<std::string>("regime");
  g.description = root.optional<std::string>("description", "");
  g.law_max_scatter = root.positive_or<double>("law_max_scatter", g.law_max_scatter);
  const MapReader sizes = root.map("sizes");
  for (const std::string& k : sizes.keys()) {
    if (k != "ci" && k != "paper") throw sizes.error(k, "expected the sizes 'ci' and 'paper'");
    const MapReader s = sizes.map(k);
    GoldenSize gs;
    gs.scene = s.required<std::string>("scene");
    for (std::int64_t seed : s.list<std::int64_t>("seeds")) gs.seeds.push_back(std::uint64_t(seed));
    if (gs.seeds.empty()) throw s.error("seeds", "expected at least one seed");
    gs.check = std::size_t(s.optional<std::int64_t>("check", 1));
    if (gs.check < 1 || gs.check > gs.seeds.size())
      throw s.error("check", fmt::format("expected 1 to {} (the seeds to run and average in a check)", gs.seeds.size()));
    g.sizes[k] = gs;
  }
  if (!g.sizes.count("ci")) throw sizes.error_here("a 'ci' size is required");
  g.analysis.bootstrap.resamples = 200;
  if (auto a = root.optional_map("analysis")) read_analysis_options(*a, g.analysis);
  root.finish();
  return g;
}

std::map<std::string, double> golden_metrics(const AnalyzeResult& r) {
  const Fields& f = r.fields;
  const LocalRheology& lr = r.rheology;
  double phi = 0, mu = 0, pe = 0, in = 0, pzz = 0;
  std::size_t n = 0;
  for (std::size_t k = 0; k < lr.size(); ++k) {
    if (!lr.valid[k]) continue;
    ++n;
    phi += lr.phi[k];
    mu += lr.mu[k];
    pe += lr.pe[k];
    in += lr.inertial[k];
    pzz += f.contact_stress[k](2, 2) + f.kinetic_stress[k](2, 2);
  }
  const double inv = n > 0 ? 1.0 / double(n) : std::nan("");
  std::map<std::string, double> m = {{"c_mu", r.fit.c_mu},        {"phi_mean", phi * inv}, {"mu_mean", mu * inv},
                                      {"pe_mean", pe * inv},       {"i_mean", in * inv},    {"pzz_mean", pzz * inv},
                                      {"n_valid", double(n)},      {"n_closed", double(lr.count_closed())}};
  if (r.transport.present) {  // a run in a flowing fluid: its steady-state balance and its flux
    m["shear_balance_error"] = r.transport.shear_balance_error;
    m["weight_balance_error"] = r.transport.weight_balance_error;
    m["vertical_balance_error"] = r.transport.vertical_balance_error;
    m["flux"] = r.transport.flux;
    // the smallest mu among the valid cells: in saltation it falls below 0.1 under the bed surface
    double mu_min = std::nan("");
    for (std::size_t k = 0; k < lr.size(); ++k)
      if (lr.valid[k] && std::isfinite(lr.mu[k]) && !(lr.mu[k] >= mu_min)) mu_min = lr.mu[k];
    m["mu_min"] = mu_min;
  }
  if (r.drum) {
    m["angle_of_repose"] = r.drum->angle_deg;
    m["flowing_layer_depth"] = r.drum->flowing_layer_depth;
  }
  return m;
}

std::map<std::string, double> run_golden(const GoldenRegime& g, const std::string& size, std::uint64_t seed,
                                         const std::string& work_dir, const std::function<void(const std::string&)>& log,
                                         double* seconds, bool keep_runs) {
  const auto it = g.sizes.find(size);
  if (it == g.sizes.end()) throw std::invalid_argument(g.name + ": no size '" + size + "' in golden.yaml");
  Scene sc = load_scene_file(g.dir + "/" + it->second.scene);
  sc.particles.seed = seed;
  std::filesystem::create_directories(work_dir);
  const std::string out = fmt::format("{}/{}-{}-seed{}.h5", work_dir, g.name, size, seed);
  sc.output_contacts = true;
  sc.xdmf = false;
  sc.lammps_dump.clear();
  RunOptions ro;
  ro.progress = false;
  ro.output_file = out;
  if (log) log(fmt::format("{} ({}): running {} with seed {}", g.name, size, it->second.scene, seed));
  const auto t0 = std::chrono::steady_clock::now();
  const RunResult rr = run_scene(sc, ro);
  if (seconds) *seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (log)
    log(fmt::format("  {} steps of {} particles in {:.1f} s; deepest overlap {:.3g} r at t = {:.4g}", rr.steps,
                    rr.particles, rr.wall_seconds, rr.deepest_overlap, rr.deepest_time));
  AnalyzeOptions o = g.analysis;
  o.inputs = {{out, ""}};
  complete_from_scene(o, sc);  // the drum, the fluid's viscosity, the buoyant gravity
  const std::map<std::string, double> m = golden_metrics(analyze(o));
  if (!keep_runs) {
    std::error_code ignored;  // (a file that is already gone is not an error)
    std::filesystem::remove(out, ignored);
  }
  return m;
}

void regen_golden(const GoldenRegime& g, const std::string& size, const std::string& work_dir,
                  const std::function<void(const std::string&)>& log, bool keep_runs) {
  const GoldenSize& gs = g.sizes.at(size);
  // A bad tolerances.yaml is found before the runs, not after them.
  if (std::filesystem::exists(g.dir + "/tolerances.yaml")) (void)read_tolerance_file(g.dir + "/tolerances.yaml");
  std::map<std::string, std::vector<double>> values;
  double seconds = 0;
  for (std::uint64_t seed : gs.seeds) {
    double s = 0;
    for (const auto& [k, v] : run_golden(g, size, seed, work_dir, log, &s, keep_runs)) values[k].push_back(v);
    seconds += s;
  }
  const std::string ref_path = g.dir + "/reference.json";
  nlohmann::json ref = std::filesystem::exists(ref_path) ? read_json(ref_path) : nlohmann::json::object();
  nlohmann::json& r = ref[size];
  r = nlohmann::json::object();
  r["scene"] = gs.scene;
  r["seeds"] = gs.seeds;
  std::map<std::string, SeedSpread> stats;
  for (const auto& [k, v] : values) {
    // over the seeds that define the metric (a NaN is written as null)
    std::vector<double> defined;
    std::vector<std::uint64_t> undefined;
    for (std::size_t i = 0; i < v.size(); ++i)
      if (std::isnan(v[i])) undefined.push_back(gs.seeds[i]);
      else defined.push_back(v[i]);
    if (!undefined.empty() && !defined.empty() && log)
      log(fmt::format("warning: {} is undefined in seed(s) {}: its reference and tolerance come from the {} others", k,
                      fmt::join(undefined, ", "), defined.size()));
    double mean = defined.empty() ? std::nan("") : 0.0, var = 0;
    for (double x : defined) mean += x / double(defined.size());
    for (double x : defined) var += (x - mean) * (x - mean) / double(std::max<std::size_t>(1, defined.size() - 1));
    stats[k] = {mean, std::sqrt(var), defined.size()};
    r["metrics"][k] = {{"mean", mean}, {"std", std::sqrt(var)}, {"values", v}};
  }
  const auto prov = provenance();
  r["produced_by"] = {{"command", fmt::format("demcheck golden regen {} --size {}", g.name, size)},
                      {"date", utc_now_iso()},
                      {"run_seconds", seconds},
                      {"provenance", prov}};
  write_file_atomically(ref_path, ref.dump(2) + "\n");
  if (log) log("wrote " + ref_path);

  write_tolerances(g, size, stats, log);
}

GoldenCheck compare_golden(const GoldenRegime& g, const std::string& size, const std::map<std::string, double>& m,
                           std::size_t samples) {
  const nlohmann::json ref = read_json(g.dir + "/reference.json");
  if (!ref.contains(size)) throw IoError(g.dir + "/reference.json: no '" + size + "' reference (regen it)");
  bool fell_back = false;
  const std::map<std::string, GoldenTolerance> tols = read_tolerances(g, size, &fell_back);
  // the reference seeds the tolerances were built from (the ci ones where this size borrows them)
  const nlohmann::json& from = fell_back && ref.contains("ci") ? ref["ci"] : ref[size];
  const std::size_t n = from.contains("seeds") ? from["seeds"].size() : 1;
  GoldenCheck c;
  c.regime = g.name;
  c.size = size;
  for (const auto& [k, entry] : ref[size]["metrics"].items()) {
    const auto t = tols.find(k);
    if (t == tols.end())
      throw IoError(g.dir + "/tolerances.yaml: no tolerance for metric '" + k + "' (size " + (fell_back ? "ci" : size) + ")");
    const GoldenTolerance gt = for_mean_of(k, t->second, n, samples);
    GoldenRow row;
    row.metric = k;
    row.reference = entry["mean"].is_number() ? entry["mean"].get<double>() : std::nan("");
    row.measured = m.count(k) ? m.at(k) : std::nan("");
    row.tolerance = std::max(gt.abs, gt.rel * std::fabs(row.reference));
    // Both undefined (e.g. no closed cell at all) agrees; one undefined does not.
    row.pass = (std::isnan(row.reference) && std::isnan(row.measured)) ||
               std::fabs(row.measured - row.reference) <= row.tolerance;
    row.reason = fell_back ? "the ci size's tolerance (this size has no spread of its own): " + gt.reason : gt.reason;
    c.rows.push_back(row);
  }
  return c;
}

GoldenCheck check_golden(const GoldenRegime& g, const std::string& size, const std::string& work_dir,
                         const std::function<void(const std::string&)>& log, std::optional<std::uint64_t> seed,
                         bool keep_runs) {
  const auto it = g.sizes.find(size);
  if (it == g.sizes.end()) throw std::invalid_argument(g.name + ": no size '" + size + "' in golden.yaml");
  const GoldenSize& gs = it->second;
  std::vector<std::uint64_t> seeds(gs.seeds.begin(), gs.seeds.begin() + std::ptrdiff_t(gs.check));
  if (seed)
    for (std::size_t i = 0; i < seeds.size(); ++i) seeds[i] = *seed + i;
  // each metric's mean over the seeds that define it; undefined (NaN) only if none does
  std::map<std::string, double> sum;
  std::map<std::string, std::vector<std::uint64_t>> defined_in, undefined_in;
  double seconds = 0;
  for (std::uint64_t s : seeds) {
    double one = 0;
    for (const auto& [k, v] : run_golden(g, size, s, work_dir, log, &one, keep_runs)) {
      sum[k] += std::isnan(v) ? 0.0 : v;
      (std::isnan(v) ? undefined_in : defined_in)[k].push_back(s);
    }
    seconds += one;
  }
  std::map<std::string, double> mean;
  for (const auto& [k, total] : sum)
    mean[k] = defined_in[k].empty() ? std::nan("") : total / double(defined_in[k].size());
  GoldenCheck c = compare_golden(g, size, mean, seeds.size());
  for (GoldenRow& row : c.rows)
    if (!undefined_in[row.metric].empty() && !defined_in[row.metric].empty())
      row.reason = fmt::format("(undefined in seed(s) {}: the mean of the others) {}", fmt::join(undefined_in[row.metric], ", "),
                               row.reason);
  c.seeds = seeds;
  c.run_seconds = seconds;
  return c;
}

}  // namespace demcheck
