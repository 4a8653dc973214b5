// SPDX-License-Identifier: MIT
// The `demcheck` command. Exit codes: 0 success, 1 a run or check failed, 2 bad input.
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <iostream>
#ifdef __GLIBC__
#include <malloc.h>
#endif

#include "core/cli/analyze.hpp"
#include "core/cli/crosscheck.hpp"
#include "core/cli/golden.hpp"
#include "core/cli/main_job.hpp"
#include "core/cli/report.hpp"
#include "core/cli/sweep.hpp"
#include "core/cli/validate.hpp"
#include "core/cli/verify.hpp"
#include "core/integrate/run.hpp"
#include "core/io/io_error.hpp"
#include "core/scene/embedded.hpp"
#include "core/util/input_error.hpp"
#include "core/util/provenance.hpp"
#include "core/util/threads.hpp"

using namespace demcheck;

namespace {

Scene load(const std::string& path_or_embedded) {
  const std::string prefix = "embedded:";
  if (path_or_embedded.rfind(prefix, 0) == 0) {
    const std::string name = path_or_embedded.substr(prefix.size());
    return load_scene_text(embedded_text(embedded_scenes(), name, "scene"), path_or_embedded);
  }
  return load_scene_file(path_or_embedded);
}

void print_result(const Scene& sc, const RunResult& r, const std::string& out, const std::string& scene_path,
                  const std::string& ckpt) {
  fmt::print("{} steps of {} particles in {:.3f} s: {:.4g} particle-steps/s, {} neighbour-list builds ({} near-list refilters)\n",
             r.steps, r.particles, r.wall_seconds, r.particle_steps_per_second, r.neighbor_builds, r.near_refreshes);
  fmt::print("deepest overlap {:.3g} of the smaller radius, at t = {:.6g} (stability.max_overlap_fraction: {:.3g})\n",
             r.deepest_overlap, r.deepest_time, sc.max_overlap_fraction);
  if (r.interrupted) {
    fmt::print("interrupted at step {}: the last frame was written and the files closed.\n", r.steps);
    if (!ckpt.empty())
      fmt::print("to continue: demcheck run {} --resume {} -o NEW.h5 (the frames after step {} go to NEW.h5)\n",
                 scene_path, ckpt, r.steps);
  }
  if (!out.empty()) fmt::print("wrote {} ({} frames){}\n", out, r.frames, sc.xdmf ? " and its .xmf sidecar" : "");
}

struct RunFlags {
  std::string out, checkpoint, resume;
  double checkpoint_every = 0;  // time units
  bool no_progress = false;
  int threads = 1;
  std::int64_t steps = 0;       // > 0: run this many steps instead of the scene's time
};

int cmd_run(const std::string& scene_path, const RunFlags& f) {
  if (f.threads > 1 && !threads_available())
    fmt::print(stderr, "demcheck run: this build has no OpenMP; running on one thread\n");
  set_threads(f.threads);
  Scene sc = load(scene_path);
  if (f.steps > 0) {  // the scene text (stored, checked by --resume) is unchanged
    sc.steps = f.steps;
    sc.duration = 0;
  }
  RunOptions opt;
  opt.output_file = f.out;
  opt.progress = !f.no_progress;
  opt.log = &std::cout;
  opt.resume_from = f.resume;
  // A checkpoint beside the output by default: <output stem>.ckpt.h5, written at the end, on an
  // interruption and every --checkpoint-every.
  const std::string out = f.out.empty() ? sc.output_file : f.out;
  opt.checkpoint_file = f.checkpoint;
  if (opt.checkpoint_file.empty() && !out.empty()) {
    const auto dot = out.rfind('.');
    opt.checkpoint_file = (dot == std::string::npos ? out : out.substr(0, dot)) + ".ckpt.h5";
  }
  if (f.checkpoint_every > 0) {
    TimestepInfo ti;
    const System s = build_system(sc, &ti);
    opt.checkpoint_every = std::max<std::int64_t>(1, std::llround(f.checkpoint_every / s.dt));
  }
  const RunResult r = run_scene(sc, opt);
  print_result(sc, r, out, scene_path, opt.checkpoint_file);
  return r.interrupted ? 130 : 0;
}

}  // namespace

int main(int argc, char** argv) {
#ifdef __GLIBC__
  // Blocks of 4 MiB and more (a large run's particle arrays, pair list and histories) are mapped
  // on allocation and given back when freed. glibc's default threshold rises to the size of each
  // mapped block freed, after which the pair lists a rebuild frees stayed in the heap: 20 MB of
  // the peak RSS of a 1e6-sphere run (483 against 504 bytes a particle, docs/benchmarks.md).
  mallopt(M_MMAP_THRESHOLD, 4 * 1024 * 1024);
#endif
  CLI::App app{"demcheck: a reference DEM core and verification harness.\nWith no subcommand: the main job (a sweep of the 2D dry shear cell, the analytic suite, the "
               "stability map and the report, into reports/out/main)"};
  app.require_subcommand(0, 1);
  bool show_version = false;
  app.add_flag("--version", show_version, "print version and build provenance");

  std::string scene_path;
  RunFlags run_flags;
  auto* run = app.add_subcommand("run", "run a scene file (or embedded:NAME) and write H5MD output");
  run->add_option("scene", scene_path, "scene YAML file, or embedded:NAME")->required();
  run->add_option("-o,--output", run_flags.out, "H5MD output file (overrides output.file)");
  run->add_flag("--no-progress", run_flags.no_progress, "no progress line even on a terminal");
  run->add_option("--checkpoint", run_flags.checkpoint, "checkpoint file (default: <output stem>.ckpt.h5)");
  run->add_option("--checkpoint-every", run_flags.checkpoint_every, "also write the checkpoint every this much time");
  run->add_option("--resume", run_flags.resume, "continue bit-identically from this checkpoint (same scene)");
  run->add_option("--steps", run_flags.steps, "run this many steps in all instead of the scene's time (benchmarks)")
      ->check(CLI::PositiveNumber);
  run->add_option("-j,--threads", run_flags.threads,
                  fmt::format("threads of the force and integration loops (0: all processors); loops over fewer than {} "
                              "particles or pairs stay on one thread, where a fork/join costs more than it saves; the "
                              "output is bit-identical for every count", kParallelMinimum))
      ->check(CLI::NonNegativeNumber);

  std::string check_path;
  auto* check = app.add_subcommand("check", "validate a scene file without running it");
  check->add_option("scene", check_path, "scene YAML file, or embedded:NAME")->required();

  std::string verify_filter, verify_json;
  bool verify_list = false;
  auto* verify = app.add_subcommand("verify", "run the analytic contact suite and print expected, measured, error, tolerance");
  verify->add_option("-f,--filter", verify_filter, "only cases whose name contains this");
  verify->add_option("--json", verify_json, "also write the results as JSON");
  verify->add_flag("--list", verify_list, "list the cases without running them");
  bool verify_wp = false;
  verify->add_flag("--work-precision", verify_wp, "print the error-against-run-time table (t_c/dt = 10..500) instead");
  bool verify_sm = false;
  verify->add_flag("--stability-map", verify_sm, "print the stability map over dt/t_c, stiffness and e instead");

  AnalyzeCommand analyze_cmd;
  auto* analyze = add_analyze_command(app, analyze_cmd);
  CrosscheckCommand crosscheck_cmd;
  auto* crosscheck = add_crosscheck_command(app, crosscheck_cmd);
  ValidateCommand validate_cmd;
  auto* validate = add_validate_command(app, validate_cmd);
  GoldenCommand golden_cmd;
  auto* golden = add_golden_command(app, golden_cmd);
  ReportCommand report_cmd;
  auto* report = add_report_command(app, report_cmd);
  SweepCommand sweep_cmd;
  auto* sweep = add_sweep_command(app, sweep_cmd);

  auto* scenes = app.add_subcommand("scenes", "list the embedded scenes and sweeps");
  std::string show_name;
  auto* show = app.add_subcommand("show", "print an embedded scene's or sweep's YAML");
  show->add_option("name", show_name, "embedded scene name")->required();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 2;
  }
  try {
    if (show_version) {
      for (const auto& [k, v] : provenance()) fmt::print("{}: {}\n", k, v);
      return 0;
    }
    if (*run) return cmd_run(scene_path, run_flags);
    if (*verify) {
      if (verify_sm) return cmd_stability_map(verify_json);
      return verify_wp ? cmd_work_precision(verify_json) : cmd_verify(verify_filter, verify_json, verify_list);
    }
    if (*analyze) return cmd_analyze(analyze_cmd);
    if (*golden) return cmd_golden(golden_cmd);
    if (*sweep) return cmd_sweep(sweep_cmd);
    if (*report) return cmd_report(report_cmd);
    if (*validate) return cmd_validate(validate_cmd);
    if (*crosscheck) return cmd_crosscheck(crosscheck_cmd);
    if (*check) {
      Scene sc = load(check_path);
      TimestepInfo ti;
      System s = build_system(sc, &ti);
      fmt::print("{}: valid; {}D, {} particles, dt = {:.6g}, dt/t_c = {:.4g}\n", check_path, sc.dimension,
                 s.particles.size(), s.dt, ti.dt_over_tc());
      return 0;
    }
    if (*scenes) {
      for (const auto& e : embedded_scenes()) fmt::print("embedded:{}\n", e.name);
      for (const auto& e : embedded_sweeps()) fmt::print("embedded:{}   (a sweep: demcheck sweep embedded:{})\n", e.name, e.name);
      return 0;
    }
    if (*show) {
      for (const auto* list : {&embedded_scenes(), &embedded_sweeps()})
        for (const auto& e : *list)
          if (e.name == show_name) {
            fmt::print("{}", e.text);
            return 0;
          }
      fmt::print(stderr, "demcheck: no embedded scene or sweep '{}' (demcheck scenes lists them)\n", show_name);
      return 2;
    }
    // No subcommand: the main job (sweep, analytic suite, stability map, report).
    return cmd_main_job();
  } catch (const InputError& e) {
    fmt::print(stderr, "demcheck: {}\n", e.what());
    return 2;
  } catch (const SceneError& e) {
    fmt::print(stderr, "demcheck: {}\n", e.what());
    return 2;
  } catch (const IoError& e) {
    fmt::print(stderr, "demcheck: {}\n", e.what());
    return 2;
  } catch (const std::invalid_argument& e) {
    fmt::print(stderr, "demcheck: {}\n", e.what());
    return 2;
  } catch (const StabilityError& e) {
    fmt::print(stderr, "demcheck: run stopped: {}\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    fmt::print(stderr, "demcheck: error: {}\n", e.what());
    return 1;
  }
}
