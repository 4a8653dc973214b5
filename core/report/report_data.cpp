// SPDX-License-Identifier: MIT
#include "core/report/report_data.hpp"

#include <sys/utsname.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>
#include <thread>

#include <fmt/format.h>

#include "core/io/io_error.hpp"
#include "core/util/provenance.hpp"
#include "core/verify/stability_map.hpp"
#include "core/verify/work_precision.hpp"
#include "core/util/json_number.hpp"

namespace demcheck {
namespace {

nlohmann::json read_json_file(const std::string& path, const std::string& made_by) {
  std::ifstream in(path);
  if (!in) throw IoError(path + ": cannot open (" + made_by + " writes it)");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw IoError(path + ": not valid JSON: " + e.what());
  }
}

double get(const nlohmann::json& j, const char* key) {
  const auto it = j.find(key);
  return it != j.end() && it->is_number() ? it->get<double>() : NAN;
}
nlohmann::json num(double v) { return json_number(v); }

std::string first_line_of(const std::string& command) {
  std::string out;
  if (FILE* p = ::popen(command.c_str(), "r")) {
    char buf[512];
    while (std::fgets(buf, sizeof buf, p)) {
      std::string line(buf);
      while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.pop_back();
      if (!line.empty()) {
        out = line;
        break;
      }
    }
    ::pclose(p);
  }
  return out;
}

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  return "unknown";
}

}  // namespace

nlohmann::json report_provenance(const std::vector<nlohmann::json>& sweeps) {
  nlohmann::json p = nlohmann::json::object();
  for (const auto& [k, v] : provenance()) p[k] = v;
  // Debian's lmp prints its version in the first lines of -h ("LAMMPS (29 Sep 2021 - Update 2)").
  std::string lmp = first_line_of("lmp -h 2>/dev/null | grep -m1 -o 'LAMMPS ([^)]*)'");
  p["lammps_version"] = lmp.empty() ? "not found (no lmp on PATH)" : lmp;
  utsname u{};
  if (::uname(&u) == 0) p["machine"] = fmt::format("{} {} {}, {} ({} cores)", u.sysname, u.release, u.machine, cpu_model(),
                                                   std::thread::hardware_concurrency());
  std::set<std::string> seeds;
  for (const nlohmann::json& s : sweeps)
    for (const auto& m : s.value("members", nlohmann::json::array()))
      if (m.contains("seed") && m["seed"].is_number()) seeds.insert(std::to_string(m["seed"].get<std::int64_t>()));
  std::string seed_list;
  for (const std::string& s : seeds) seed_list += (seed_list.empty() ? "" : ", ") + s;
  p["seeds"] = seed_list.empty() ? "none recorded" : seed_list;
  p["threads"] = "1 per member process (sweep members run as parallel processes; `demcheck run -j N` splits one run's "
                 "loops with bit-identical results)";
  p["bootstrap_seed"] = "48001 (std::mt19937_64; the c_mu intervals are reproducible)";
  return p;
}

nlohmann::json regime_block(const nlohmann::json& sweep) {
  const nlohmann::json& pooled = sweep.at("pooled");
  nlohmann::json r;
  r["name"] = sweep.value("sweep", "sweep");
  r["label"] = sweep.value("label", r["name"].get<std::string>());
  const int dim = pooled.value("dimension", 3);
  r["dimension"] = dim;
  for (const char* k : {"c_mu", "mu_s", "mu_s_stderr", "mu_s_slope", "mu_s_star", "pe_leave", "m_leave",
                        "inv_m_peak_mu_over_mu_s_star", "pxx_over_pzz_minus_cY_mean", "c_Y", "closed_pe", "closed_m",
                        "c_mu_scatter_rel", "n_closed", "n_valid", "yield_notes", "mu_s_note"})
    r[k] = pooled.contains(k) ? pooled[k] : nlohmann::json(nullptr);
  r["c_mu_ci95"] = pooled.value("c_mu_ci95", nlohmann::json::array({nullptr, nullptr}));
  // physics.md §6.1: mu_s 0.277 (2D, Trulsson 2012) / 0.382 (3D); the yield transition at
  // Pe ~ 0.49 and M ~ 0.7; the M^-1 peak at mu ~ mu_s*; P_xx/P_zz -> c_Y at yield. c_mu for the 2D
  // uniform flows with mu_c = 0.4 is derived, mu_s / sqrt(0.5) ~ 0.39, not printed in the paper.
  const double mu_s_paper = dim == 2 ? 0.277 : 0.382;
  r["paper"] = {{"c_mu", dim == 2 ? nlohmann::json(0.39) : nlohmann::json(nullptr)},
                {"mu_s", mu_s_paper},
                {"pe_yield", 0.49},
                {"m_yield", 0.7},
                {"inv_m_peak_mu_over_mu_s_star", 1.0},
                {"pxx_over_pzz_minus_cY_mean", 0.0}};
  r["paper_notes"] = {{"c_mu", dim == 2 ? "derived: mu_s / sqrt(Pe_yield) with Pe_yield ~ 0.5 (physics.md 6.1)"
                                        : "not given by the paper for this regime"},
                      {"mu_s", dim == 2 ? "Trulsson et al. 2012, quoted by the paper" : "Chialvo & Sundaresan 2013"}};
  r["members"] = nlohmann::json::array();
  for (const auto& m : sweep.at("members")) {
    if (!m.contains("c_mu")) continue;  // not analysed: listed in sweep.json with its status
    nlohmann::json x;
    for (const char* k : {"name", "overrides", "c_mu", "c_mu_ci95", "mu_bulk", "mu_bulk_stderr", "I_bulk", "phi_bulk",
                          "n_closed", "n_valid", "particles", "steps", "run_wall_seconds", "particle_steps_per_second",
                          "dt_over_tc", "seed", "fluid_viscosity", "angle_of_repose_deg", "flowing_layer_depth"})
      if (m.contains(k)) x[k] = m[k];
    // A drum member: its profile across the flowing layer, from the member's own summary.json.
    if (m.contains("angle_of_repose_deg") && m.contains("dir")) {
      std::ifstream in(m["dir"].get<std::string>() + "/summary.json");
      try {
        const nlohmann::json summary = nlohmann::json::parse(in);
        if (summary.contains("drum")) x["drum_profile"] = summary["drum"].value("profile", nlohmann::json::array());
      } catch (const nlohmann::json::exception&) {
        // unreadable: the member row keeps its angle; the profile plot leaves the member out
      }
    }
    r["members"].push_back(x);
  }
  r["points"] = sweep.at("points");
  return r;
}

nlohmann::json bulk_work_precision_block(const nlohmann::json& sweep) {
  struct P { double dt, mu, se, wall, pss; };
  std::vector<P> pts;
  for (const auto& m : sweep.at("members")) {
    const double dt = get(m, "dt_over_tc"), mu = get(m, "mu_bulk");
    if (!std::isfinite(dt) || !std::isfinite(mu)) continue;
    pts.push_back({dt, mu, get(m, "mu_bulk_stderr"), get(m, "run_wall_seconds"), get(m, "particle_steps_per_second")});
  }
  std::sort(pts.begin(), pts.end(), [](const P& a, const P& b) { return a.dt < b.dt; });
  nlohmann::json b;
  b["regime"] = sweep.value("sweep", "sweep");
  b["points"] = nlohmann::json::array();
  if (pts.size() < 2) {
    b["note"] = "fewer than two members with a bulk mu: nothing to compare";
    return b;
  }
  const P& ref = pts.front();
  b["reference_dt_over_tc"] = ref.dt;
  b["reference_mu_bulk"] = ref.mu;
  // Order: slope of log |error| against log dt over the points whose error stands out of the
  // statistical noise (more than 3 combined standard errors: with several comparisons, 2 would
  // pass by chance); null when fewer than two do, or when the errors do not grow with dt (then
  // they are not a time-step error).
  std::vector<std::pair<double, double>> resolved;
  for (std::size_t k = 0; k < pts.size(); ++k) {
    const P& p = pts[k];
    const double err = std::fabs(p.mu - ref.mu);
    const double se = std::sqrt(p.se * p.se + ref.se * ref.se);
    b["points"].push_back({{"dt_over_tc", p.dt}, {"mu_bulk", p.mu}, {"mu_bulk_stderr", num(p.se)},
                           {"error", k == 0 ? nlohmann::json(nullptr) : num(err)},
                           {"error_stderr", k == 0 ? nlohmann::json(nullptr) : num(se)}, {"wall_seconds", num(p.wall)},
                           {"particle_steps_per_second", num(p.pss)}, {"reference", k == 0}});
    if (k > 0 && std::isfinite(se) && err > 3 * se && err > 0) resolved.emplace_back(std::log(p.dt), std::log(err));
  }
  if (resolved.size() >= 2) {
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (const auto& [x, y] : resolved) sx += x, sy += y, sxx += x * x, sxy += x * y;
    const double n = double(resolved.size());
    const double order = (n * sxy - sx * sy) / (n * sxx - sx * sx);
    if (order > 0) {
      b["order"] = order;
      b["note"] = fmt::format("order fitted over the {} points whose error exceeds 3 standard errors", resolved.size());
    } else {
      b["order"] = nullptr;
      b["note"] = fmt::format("the resolved differences do not grow with dt (fitted slope {:.2f}): they are sampling "
                              "noise (the standard error from time blocks underestimates it), not a time-step error",
                              order);
    }
  } else {
    b["order"] = nullptr;
    b["note"] = "the bulk-mu differences are within 3 standard errors: the time-step error is below "
                "the sampling noise of these runs, so no order can be fitted";
  }
  return b;
}

nlohmann::json gather_report_data(const ReportInputs& in) {
  nlohmann::json d;
  d["name"] = in.name;
  d["title"] = in.title.empty() ? "demcheck report: " + in.name : in.title;
  d["created"] = utc_now_iso();
  std::vector<nlohmann::json> sweeps;
  d["regimes"] = nlohmann::json::array();
  for (const std::string& dir : in.sweeps) {
    sweeps.push_back(read_json_file(dir + "/sweep.json", "demcheck sweep"));
    d["regimes"].push_back(regime_block(sweeps.back()));
  }
  d["bulk_work_precision"] = nlohmann::json::array();
  for (const std::string& dir : in.dt_sweeps) {
    sweeps.push_back(read_json_file(dir + "/sweep.json", "demcheck sweep"));
    d["bulk_work_precision"].push_back(bulk_work_precision_block(sweeps.back()));
  }
  if (in.dt_sweeps.empty()) d.erase("bulk_work_precision");
  if (in.sweeps.empty()) d.erase("regimes");
  if (!in.verify_json.empty()) d["analytic"] = read_json_file(in.verify_json, "demcheck verify --json");
  // Every report states error against run time and the stability map: computed here (about 5 s)
  // when no file is given.
  if (!in.work_precision_json.empty()) {
    d["work_precision"] = read_json_file(in.work_precision_json, "demcheck verify --work-precision --json");
  } else {
    nlohmann::json series = nlohmann::json::array();
    for (const char* law : {"linear", "hertz"})
      for (ContactScheme scheme : {ContactScheme::Consistent, ContactScheme::Lammps})
        series.push_back(work_precision(law, scheme, 0.9, kWorkPrecisionSteps));
    d["work_precision"] = {{"series", series}, {"computed_by", "demcheck report"}};
  }
  if (!in.stability_map_json.empty()) {
    d["stability_map"] = read_json_file(in.stability_map_json, "demcheck verify --stability-map --json");
  } else {
    d["stability_map"] = stability_map_json(stability_map(kStabilityMapDt, kStabilityMapStiffness, kStabilityMapRestitution));
    d["stability_map"]["computed_by"] = "demcheck report";
  }
  if (!in.benchmark_json.empty())
    d["benchmarks"] = read_json_file(in.benchmark_json, "demcheck_bench --benchmark_format=json");
  d["provenance"] = report_provenance(sweeps);
  return d;
}

}  // namespace demcheck
