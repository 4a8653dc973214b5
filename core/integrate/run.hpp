// SPDX-License-Identifier: MIT
// Runs a scene: builds the system, prints the time-step figures, steps it with progress on a
// terminal, watches stability, and writes H5MD (+ XDMF sidecar, optional LAMMPS dump).
#pragma once
#include <cstdint>
#include <functional>
#include <ostream>
#include <stdexcept>
#include <string>

#include "core/io/snapshot.hpp"
#include "core/scene/build.hpp"

namespace demcheck {

// A run stopped because the numbers went bad; the message names particle, step and likely cause.
class StabilityError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct RunOptions {
  std::string output_file;      // overrides the scene's output.file when non-empty
  bool progress = true;         // a progress line on stderr when it is a terminal
  std::ostream* log = nullptr;  // where the start-up figures go (nullptr: nowhere)
  std::function<void(const Snapshot&)> on_frame;  // called for every output frame
  // Checkpoints (core/io/checkpoint.hpp): written every `checkpoint_every` steps (0: never), at
  // the end of the run and when it is interrupted, when `checkpoint_file` is non-empty.
  std::string checkpoint_file;
  std::int64_t checkpoint_every = 0;
  // Continue a run from this checkpoint (the scene must be the one it was written with): the
  // state is restored, no set-up force pass runs, and frames continue after the checkpoint's step.
  std::string resume_from;
};

struct RunResult {
  std::int64_t steps = 0;
  double wall_seconds = 0;
  double particle_steps_per_second = 0;
  long neighbor_builds = 0;
  long near_refreshes = 0;  // refilters of the near list (VerletList::near), this run
  // The deepest contact of this run (delta over the smaller radius; a wall: the grain's), as the
  // force passes found it, and when: how close the run came to its stability.max_overlap_fraction.
  double deepest_overlap = 0;
  double deepest_time = 0;
  bool interrupted = false;     // SIGINT/SIGTERM: the current frame was finished and files closed
  TimestepInfo timestep;
  std::size_t particles = 0;
  std::size_t frames = 0;
};

RunResult run_scene(const Scene& scene, const RunOptions& options);

// Checks positions/velocities for NaN/inf, overlaps deeper than `max_overlap_fraction` of the
// smaller radius, runaway speeds and free grains that left the box (past a non-periodic bound by
// more than their diameter; the top of z is open); throws StabilityError naming the particle and
// the cause.
void check_stability(const System& sys, double max_overlap_fraction, double speed_limit,
                     const TimestepInfo& info);
// The overlap part alone, from the deepest contact the last force pass recorded (every step).
void check_overlap(const System& sys, double max_overlap_fraction, const TimestepInfo& info);

}  // namespace demcheck
