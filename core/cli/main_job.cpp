// SPDX-License-Identifier: MIT
#include "core/cli/main_job.hpp"

#include <chrono>
#include <filesystem>

#include <fmt/format.h>

#include "core/cli/report.hpp"
#include "core/cli/sweep.hpp"
#include "core/cli/verify.hpp"

namespace demcheck {

int cmd_main_job(const std::string& out) {
  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  std::filesystem::create_directories(out);
  fmt::print("demcheck: the main job, into {} (demcheck --help lists the commands)\n"
             "  1. the 2D dry shear cell (1000 disks, CI size) at five shear rates, I = 0.01 ... 0.2\n"
             "  2. the 3D rotating drum (640 spheres, CI size), dry and lubricated at eta_f / (rho_f omega d^2) = "
             "1/160, 1/16, 3/16\n"
             "  3. the shear cell at I = 0.1 at dt/t_c = 0.005 ... 0.05 (bulk mu against run time)\n"
             "  4. the analytic contact suite, its error against run time, and the stability map\n"
             "  5. the report\n\n",
             out);
  SweepCommand rates;
  rates.sweep = "embedded:dry_shear_2d_rates";
  rates.output = out + "/sweep/rates";
  int rc = run_and_collect_sweep(rates, nullptr);
  if (rc == 130) return rc;
  SweepCommand drums;
  drums.sweep = "embedded:drum_3d_viscosity";
  drums.output = out + "/sweep/drums";
  const int rc_drums = run_and_collect_sweep(drums, nullptr);
  if (rc_drums == 130) return rc_drums;
  SweepCommand dt;
  dt.sweep = "embedded:dry_shear_2d_dt";
  dt.output = out + "/sweep/dt";
  const int rc_dt = run_and_collect_sweep(dt, nullptr);
  if (rc_dt == 130) return rc_dt;
  fmt::print("\n[{:.0f} s] analytic contact suite (also: demcheck verify):\n", elapsed());
  const int rc_verify = cmd_verify("", out + "/verify.json", false);
  fmt::print("\n[{:.0f} s] error against run time (also: demcheck verify --work-precision):\n", elapsed());
  cmd_work_precision(out + "/work_precision.json");
  fmt::print("\n[{:.0f} s] stability map (also: demcheck verify --stability-map):\n", elapsed());
  cmd_stability_map(out + "/stability_map.json");

  ReportCommand rep;
  const std::filesystem::path p(out);
  rep.output = p.has_parent_path() ? p.parent_path().string() : ".";
  rep.in.name = p.filename().string();
  rep.in.title = "demcheck main job: 2D dry shear and 3D rotating drums against the Pähtz et al. (2019) rheology, "
                 "and the analytic suite";
  rep.in.sweeps = {rates.output, drums.output};
  rep.in.dt_sweeps = {dt.output};
  rep.in.verify_json = out + "/verify.json";
  rep.in.work_precision_json = out + "/work_precision.json";
  rep.in.stability_map_json = out + "/stability_map.json";
  fmt::print("\n[{:.0f} s] ", elapsed());
  const bool report_ok = make_report(rep);
  fmt::print("main job done in {:.0f} s\n", elapsed());
  if (rc == 0) rc = rc_drums;
  if (rc == 0) rc = rc_dt;
  if (rc == 0) rc = rc_verify;
  if (rc == 0 && !report_ok) rc = 1;
  return rc;
}

}  // namespace demcheck
