// SPDX-License-Identifier: MIT
// The pieces of running sweep members that the local process pool (sweep_run.cpp) and the MPI
// scheduler (sweep_mpi.cpp) share. Internal to core/sweep/.
#pragma once
#include <sys/types.h>

#include <csignal>
#include <deque>
#include <functional>
#include <string>
#include <vector>

#include "core/sweep/sweep_run.hpp"

namespace demcheck::sweep_detail {

// Every member's MemberRun (paths, provenance hash), its scene checked (InputError naming the
// member). With `touch_files`: folders and scene.yaml written, done members marked Skipped, and
// the indices of the members still to run returned (in order); without, nothing is touched.
std::deque<std::size_t> prepare_members(const SweepSpec& spec, const SweepRunOptions& opt, std::vector<MemberRun>& runs,
                                        bool touch_files);
// Forks a process that runs the member (its output into run.log, done.json when it finished)
// and exits with 0, 1 (failed), 2 (bad input) or 130 (interrupted).
pid_t launch_member(const MemberRun& m);
// The member's status from its process's exit code; one log line ("[finished/to_run] ...").
void finish_member(MemberRun& r, int rc, std::size_t finished, std::size_t to_run,
                   const std::function<void(const std::string&)>& log);
// The exit code of a waitpid status (128 + signal when it was killed).
int exit_code(int wait_status);

// SIGINT/SIGTERM set a flag while this lives (no SA_RESTART, so waitpid returns).
class StopGuard {
 public:
  StopGuard();
  ~StopGuard();
  StopGuard(const StopGuard&) = delete;
  StopGuard& operator=(const StopGuard&) = delete;
  bool requested() const;

 private:
  struct sigaction old_int_ {}, old_term_{};
};

}  // namespace demcheck::sweep_detail
