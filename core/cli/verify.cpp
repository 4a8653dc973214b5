// SPDX-License-Identifier: MIT
// `demcheck verify`: the analytic suite as a table; exit 0 only if every check passes.
#include "core/cli/verify.hpp"

#include <fmt/format.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "core/util/atomic_file.hpp"
#include "core/util/provenance.hpp"
#include "core/verify/analytic_suite.hpp"
#include "core/verify/stability_map.hpp"
#include "core/verify/work_precision.hpp"

namespace demcheck {

int cmd_verify(const std::string& filter, const std::string& json_path, bool list_only) {
  nlohmann::json j;
  j["provenance"] = provenance();
  j["checks"] = nlohmann::json::array();
  int failed = 0, total = 0;
  fmt::print("{:<52} {:>14} {:>14} {:>10} {:>9} {:>7}\n", "check", "expected", "measured", "error", "tolerance", "verdict");
  for (const AnalyticCase& c : analytic_cases()) {
    if (!filter.empty() && c.name.find(filter) == std::string::npos) continue;
    if (list_only) {
      fmt::print("{:<24} {}\n", c.name, c.what);
      continue;
    }
    for (const AnalyticCheck& k : c.run()) {
      ++total;
      const bool ok = k.pass();
      failed += !ok;
      fmt::print("{:<52} {:>14.8g} {:>14.8g} {:>10.3g} {:>9.3g}{} {:>7}\n", k.name, k.expected, k.measured, k.error(),
                 k.tolerance, k.relative ? "r" : " ", ok ? "pass" : "FAIL");
      j["checks"].push_back({{"case", c.name}, {"check", k.name}, {"expected", k.expected}, {"measured", k.measured},
                             {"error", k.error()}, {"tolerance", k.tolerance}, {"relative", k.relative},
                             {"why", k.why}, {"wall_seconds", k.wall_seconds}, {"pass", ok}});
    }
  }
  if (list_only) return 0;
  fmt::print("(r: relative error)\n{} passed, {} failed\n", total - failed, failed);
  if (!json_path.empty()) write_file_atomically(json_path, j.dump(2) + "\n");
  return failed == 0 ? 0 : 1;
}

namespace {
// Debian LAMMPS (29 Sep 2021) on the same impact, lammps.md "Accuracy against time step":
// relative errors of e and t_c for Hooke (e = 0.9) and for its Tsuji-Hertz, at N = t_c/dt.
struct LammpsRow { double n, hooke_e, hooke_tc, hertz_e, hertz_tc; };
const LammpsRow kLammps[] = {{10, 6.09e-3, 9.64e-3, 7.92e-4, 9.19e-3}, {20, 1.43e-3, 3.68e-3, 8.41e-4, 3.04e-3},
                             {50, 3.14e-4, 1.22e-3, 1.80e-4, 8.28e-4},  {100, 1.80e-4, 5.68e-4, 9.95e-5, 3.91e-4},
                             {200, 8.15e-5, 2.73e-4, 3.28e-5, 1.71e-4}, {500, 3.28e-5, 1.07e-4, 4.7e-6, 6.6e-5}};
}  // namespace

int cmd_work_precision(const std::string& json_path) {
  const std::vector<double>& ns = kWorkPrecisionSteps;
  nlohmann::json j;
  j["provenance"] = provenance();
  j["series"] = nlohmann::json::array();
  for (const char* law : {"linear", "hertz"}) {
    const WorkPrecisionSeries c = work_precision(law, ContactScheme::Consistent, 0.9, ns);
    const WorkPrecisionSeries l = work_precision(law, ContactScheme::Lammps, 0.9, ns);
    fmt::print("\n{} law, e = 0.9, binary head-on impact; reference: {}\n", law, c.reference);
    fmt::print("{:>6} | {:>10} {:>6} {:>10} {:>6} {:>9} | {:>10} {:>10} {:>9} | {:>10} {:>10}\n", "t_c/dt", "consist. |de|",
               "order", "|dt_c|/t_c", "order", "wall [s]", "lammps |de|", "|dt_c|/t_c", "wall [s]", "LAMMPS |de|", "|dt_c|/t_c");
    for (std::size_t k = 0; k < ns.size(); ++k) {
      const auto& a = c.points[k];
      const auto& b = l.points[k];
      const LammpsRow& r = kLammps[k];
      // LAMMPS's table gives relative e errors; |de| = e * rel.
      const double le = (std::string(law) == "linear" ? r.hooke_e * 0.9 : r.hertz_e * 0.928355);
      const double lt = std::string(law) == "linear" ? r.hooke_tc : r.hertz_tc;
      fmt::print("{:>6g} | {:>10.3e} {:>6.2f} {:>10.3e} {:>6.2f} {:>9.2e} | {:>10.3e} {:>10.3e} {:>9.2e} | {:>10.3e} {:>10.3e}\n",
                 a.steps_per_contact, a.e_error, a.order_e, a.tc_error, a.order_tc, a.wall_seconds, b.e_error, b.tc_error,
                 b.wall_seconds, le, lt);
    }
    j["series"].push_back(c);
    j["series"].push_back(l);
  }
  fmt::print("\nLAMMPS columns: Debian lmp 29 Sep 2021 on the same impact (lammps.md); its Hertz is pair granular "
             "tsuji, whose exact e is 0.928355, not this core's LIGGGHTS Hertz: compare orders, not values.\n");
  if (!json_path.empty()) write_file_atomically(json_path, j.dump(2) + "\n");
  return 0;
}

int cmd_stability_map(const std::string& json_path) {
  const StabilityMap m = stability_map(kStabilityMapDt, kStabilityMapStiffness, kStabilityMapRestitution);
  fmt::print("stability map: binary impact (accuracy, tolerance {} relative on e and t_c) and a sheared 2D pack of "
             "300 disks (stability), linear law, dt set past the run-time guard dt*omega <= 0.5\n",
             m.tolerance);
  for (double e : m.restitution) {
    fmt::print("\ne = {}   {:>10}", e, "k \\ dt/t_c");
    for (double dt : m.dt_over_tc) fmt::print(" {:>10g}", dt);
    fmt::print("\n");
    for (double k : m.stiffness) {
      fmt::print("         {:>10g}", k);
      for (const StabilityCell& c : m.cells)
        if (c.restitution == e && c.stiffness == k) fmt::print(" {:>10}", c.status);
      fmt::print("\n");
    }
  }
  std::size_t n_stable = 0, n_inacc = 0, n_unst = 0;
  for (const StabilityCell& c : m.cells)
    (c.status == "stable" ? n_stable : c.status == "inaccurate" ? n_inacc : n_unst) += 1;
  fmt::print("\n{} cells: {} stable, {} inaccurate, {} unstable\n", m.cells.size(), n_stable, n_inacc, n_unst);
  if (!json_path.empty()) {
    nlohmann::json j = stability_map_json(m);
    j["provenance"] = provenance();
    write_file_atomically(json_path, j.dump(2) + "\n");
  }
  return 0;
}

}  // namespace demcheck
