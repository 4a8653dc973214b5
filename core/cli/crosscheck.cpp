// SPDX-License-Identifier: MIT
#include "core/cli/crosscheck.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <iostream>

#include "core/integrate/run.hpp"
#include "core/io/checkpoint.hpp"
#include "core/lammps/run_lammps.hpp"
#include "core/scene/embedded.hpp"
#include "core/util/input_error.hpp"

namespace demcheck {

namespace {

Scene load_scene_arg(const std::string& arg) {
  const std::string prefix = "embedded:";
  if (arg.rfind(prefix, 0) != 0) return load_scene_file(arg);
  const std::string name = arg.substr(prefix.size());
  for (const auto& e : embedded_scenes())
    if (e.name == name) return load_scene_text(e.text, arg);
  throw InputError(arg, 0, 0, "", "no embedded scene of that name (demcheck scenes lists them)");
}

int translate_only(const Scene& sc, const CrosscheckOptions& o, const std::string& resume) {
  TranslateOptions to;
  to.allow_approximate = o.allow_approximate;
  to.steps = o.steps;
  LammpsDeck deck;
  if (resume.empty()) {
    deck = translate_to_lammps(sc, to);
  } else {  // the state a core run checkpointed: LAMMPS continues it
    if (checkpoint_scene_text(resume) != sc.text)
      throw SceneError(resume + ": the checkpoint was written by another scene text than " + sc.source +
                       "; translate it with the scene it was written with");
    System s = build_system(sc);
    restore_checkpoint(resume, s);
    deck = translate_state_to_lammps(sc, s, to);
    fmt::print("state of {} at step {} (t = {:.6g})\n", resume, s.step, s.time);
  }
  const std::string dir = o.dir + "/lammps";
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/" + LammpsDeck::kInput) << deck.input;
  std::ofstream(dir + "/" + LammpsDeck::kData) << deck.data;
  std::ofstream(dir + "/" + LammpsDeck::kMasses) << deck.masses;
  fmt::print("wrote {0}/{1}, {0}/{2}, {0}/{3} ({4} translation); run: cd {0} && lmp -in {1}\n", dir, LammpsDeck::kInput,
             LammpsDeck::kData, LammpsDeck::kMasses, deck.exact ? "exact" : "APPROXIMATE");
  for (const std::string& n : deck.notes) fmt::print("  - {}\n", n);
  return 0;
}

}  // namespace

CLI::App* add_crosscheck_command(CLI::App& app, CrosscheckCommand& c) {
  auto* a = app.add_subcommand("crosscheck", "run a scene in the reference core and in LAMMPS and compare them");
  a->add_option("peer", c.peer, "the code to compare with (lammps)")->required()->check(CLI::IsMember({"lammps"}));
  a->add_option("scene", c.scene, "scene YAML file, or embedded:NAME")->required();
  a->add_option("-o,--output", c.opt.dir, "output folder (LAMMPS input, dumps, crosscheck.json)")->capture_default_str();
  a->add_option("--steps", c.opt.steps, "steps both codes run (default: the scene's)")->check(CLI::PositiveNumber);
  a->add_option("--check-step", c.opt.check_step, "particle-level comparison after this many steps (default: 300)")
      ->check(CLI::PositiveNumber);
  a->add_flag("--allow-approximate", c.opt.allow_approximate,
              "translate what LAMMPS can only approximate (e over several m_eff, other sliding rules) instead of refusing");
  a->add_option("--lmp", c.opt.lmp, "the LAMMPS executable")->capture_default_str();
  a->add_flag("--translate-only", c.translate_only,
              "only write the LAMMPS input (DIR/lammps/in.lammps, data.lammps, masses.txt) and print its notes");
  a->add_option("--resume", c.resume,
                 "with --translate-only: translate the state of this checkpoint (demcheck run --checkpoint) so that "
                 "LAMMPS continues it");
  a->add_option("--bulk-min-grains", c.opt.bulk_min_grains, "bulk comparison from this many free grains")
      ->capture_default_str();
  return a;
}

int cmd_crosscheck(CrosscheckCommand& c) {
  c.opt.log = &std::cout;
  CrosscheckReport rep;
  try {
    const Scene sc = load_scene_arg(c.scene);
    if (!c.resume.empty() && !c.translate_only)
      throw std::invalid_argument("--resume needs --translate-only (the side-by-side comparison starts from the scene)");
    if (c.translate_only) return translate_only(sc, c.opt, c.resume);
    rep = crosscheck_lammps(sc, c.opt);
  } catch (const TranslateError& e) {
    fmt::print(stderr, "demcheck: crosscheck: the scene cannot be translated for LAMMPS: {}\n", e.what());
    return 2;
  } catch (const LammpsRunError& e) {  // bad input (InputError, SceneError) goes to main's handlers: exit 2
    fmt::print(stderr, "demcheck: crosscheck: {}\n", e.what());
    return 1;
  } catch (const StabilityError& e) {
    fmt::print(stderr, "demcheck: crosscheck: the core's run stopped: {}\n", e.what());
    return 1;
  }
  fmt::print("\ncross-check of {} against LAMMPS ({}), {} comparison, {}D, {} steps of dt = {:.6g} (dt/t_c = {:.3g})\n",
             rep.scene, rep.lammps_version, rep.kind, rep.dimension, rep.steps, rep.dt, rep.dt / rep.t_contact);
  fmt::print("translation: {}; time schemes: {}\n", rep.exact ? "exact" : "APPROXIMATE",
             rep.same_time_scheme ? "the same algorithm" : "differ (first-order tolerances)");
  fmt::print("run time: core {:.2f} s, LAMMPS {:.2f} s\n\n", rep.core_seconds, rep.lammps_seconds);
  fmt::print("{}", rep.table());
  if (!rep.notes.empty()) {
    fmt::print("\nnotes:\n");
    for (const std::string& n : rep.notes) fmt::print("  - {}\n", n);
  }
  fmt::print("\n{}: {} of {} rows failed; wrote {}/crosscheck.json\n", rep.passed() ? "PASS" : "FAIL", rep.failures(),
             rep.rows.size(), rep.dir);
  return rep.passed() ? 0 : 1;
}

}  // namespace demcheck
