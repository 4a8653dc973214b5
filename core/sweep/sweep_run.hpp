// SPDX-License-Identifier: MIT
// Runs a sweep's members as parallel processes (fork; one member per process, `jobs` at a time).
// Each member gets OUT/members/NAME/: scene.yaml (the scene it ran), trajectory.h5, run.log (its
// output) and done.json (written only when it finished: provenance hash, steps, particles, wall
// time). A member whose done.json holds the same provenance hash (its scene text plus this
// binary's version, git revision, compiler, flags and build type) is skipped; a changed hash
// reruns it. Ctrl-C: no new member starts, the running ones finish their frame and stop.
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/sweep/sweep_spec.hpp"

namespace demcheck {

struct SweepRunOptions {
  std::string out_dir;                       // OUT
  int jobs = 0;                              // 0: the spec's, else the machine's cores
  bool force = false;                        // rerun members already done
  std::function<void(const std::string&)> log;  // one line per event; may be empty
};

struct MemberRun {
  std::string name, dir, scene_file, trajectory, log_file;
  std::string provenance_hash;
  enum class Status { Done, Skipped, Failed, Interrupted } status = Status::Failed;
  std::string message;                       // why it failed (the last line of its run.log)
  std::int64_t steps = 0;
  std::size_t particles = 0;
  double wall_seconds = 0, particle_steps_per_second = 0, dt_over_tc = 0;
  bool ok() const { return status == Status::Done || status == Status::Skipped; }
};

// The hash a member is skipped by: FNV-1a 64 of the scene text and the build provenance, in hex.
std::string member_provenance_hash(const std::string& scene_text);

// Checks every member's scene first (InputError naming the member, before anything runs), then
// runs those not done. Returns one MemberRun per member, in the spec's order.
std::vector<MemberRun> run_sweep(const SweepSpec& spec, const SweepRunOptions& opt);

}  // namespace demcheck
