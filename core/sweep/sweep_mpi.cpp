// SPDX-License-Identifier: MIT
#include "core/sweep/sweep_mpi.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <optional>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

#include "core/sweep/sweep_process.hpp"

#ifdef DEMCHECK_WITH_MPI
// The C API only: OpenMPI's mpi.h otherwise pulls in the deprecated C++ bindings (libmpi_cxx).
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>
#endif

namespace demcheck {

bool sweep_mpi_available() {
#ifdef DEMCHECK_WITH_MPI
  return true;
#else
  return false;
#endif
}

bool sweep_mpi_launched() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE"})
    if (const char* s = std::getenv(v); s && std::atoi(s) > 1) return true;
  return false;
}

#ifndef DEMCHECK_WITH_MPI
MpiSweepResult run_sweep_mpi(const SweepSpec&, const SweepRunOptions&) {
  throw std::runtime_error("this demcheck was built without MPI (install libopenmpi-dev and rebuild): "
                           "run the sweep without mpirun, its members then run as local processes");
}
#else
namespace {

constexpr int kTagRequest = 1;  // worker -> 0: {member it finished or -1, its exit code}
constexpr int kTagAssign = 2;   // 0 -> worker: member index, or -1: no more work

}  // namespace

MpiSweepResult run_sweep_mpi(const SweepSpec& spec, const SweepRunOptions& opt) {
  using namespace sweep_detail;
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SINGLE, &provided);
  MpiSweepResult res;
  MPI_Comm_rank(MPI_COMM_WORLD, &res.rank);
  MPI_Comm_size(MPI_COMM_WORLD, &res.size);
  const StopGuard stop;
  std::vector<MemberRun> runs;
  if (res.rank != 0) {
    // Worker: paths only (rank 0 owns the files), then ask, run, report, until told to stop.
    SweepRunOptions quiet = opt;
    quiet.log = nullptr;
    prepare_members(spec, quiet, runs, false);
    int msg[2] = {-1, 0};
    for (;;) {
      MPI_Send(msg, 2, MPI_INT, 0, kTagRequest, MPI_COMM_WORLD);
      int index = -1;
      MPI_Recv(&index, 1, MPI_INT, 0, kTagAssign, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      if (index < 0 || std::size_t(index) >= runs.size()) break;
      const pid_t pid = launch_member(runs[std::size_t(index)]);
      int st = 0;
      bool forwarded = false;
      while (::waitpid(pid, &st, 0) < 0 && errno == EINTR)
        if (stop.requested() && !forwarded) ::kill(pid, SIGTERM), forwarded = true;  // mpirun signals the rank only
      msg[0] = index;
      msg[1] = exit_code(st);
    }
    MPI_Finalize();
    return res;
  }
  const auto log = [&](const std::string& line) {
    if (opt.log) opt.log(line);
  };
  std::deque<std::size_t> queue = prepare_members(spec, opt, runs, true);
  const std::size_t to_run = queue.size();
  log(fmt::format("running {} of {} members over {} MPI ranks, one member per rank at a time", to_run, runs.size(),
                  res.size));
  std::size_t finished = 0;
  int workers = res.size - 1;
  std::optional<std::pair<pid_t, std::size_t>> local;  // rank 0's own member
  auto start_local = [&] {
    if (local || queue.empty() || stop.requested()) return;
    const std::size_t i = queue.front();
    queue.pop_front();
    local = std::make_pair(launch_member(runs[i]), i);
    log(fmt::format("{}: started on rank 0 (log: {})", runs[i].name, runs[i].log_file));
  };
  start_local();
  bool forwarded = false;
  while (workers > 0 || local) {
    bool busy = false;
    if (stop.requested() && local && !forwarded) {
      ::kill(local->first, SIGTERM);  // mpirun forwards a signal to the rank, not to its children
      forwarded = true;
    }
    int flag = 0;
    MPI_Status status;
    MPI_Iprobe(MPI_ANY_SOURCE, kTagRequest, MPI_COMM_WORLD, &flag, &status);
    if (flag) {
      busy = true;
      int msg[2];
      MPI_Recv(msg, 2, MPI_INT, status.MPI_SOURCE, kTagRequest, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      if (msg[0] >= 0 && std::size_t(msg[0]) < runs.size())
        finish_member(runs[std::size_t(msg[0])], msg[1], ++finished, to_run, opt.log);
      int index = -1;
      if (!queue.empty() && !stop.requested()) {
        index = int(queue.front());
        queue.pop_front();
        log(fmt::format("{}: started on rank {} (log: {})", runs[std::size_t(index)].name, status.MPI_SOURCE,
                        runs[std::size_t(index)].log_file));
      } else {
        --workers;
      }
      MPI_Send(&index, 1, MPI_INT, status.MPI_SOURCE, kTagAssign, MPI_COMM_WORLD);
    }
    if (local) {
      int st = 0;
      const pid_t p = ::waitpid(local->first, &st, WNOHANG);
      if (p == local->first) {
        busy = true;
        finish_member(runs[local->second], exit_code(st), ++finished, to_run, opt.log);
        local.reset();
        start_local();
      }
    }
    if (!busy) ::usleep(20000);  // 50 polls a second: members take seconds to hours
  }
  for (std::size_t i : queue) {
    runs[i].status = MemberRun::Status::Interrupted;
    runs[i].message = "not started: the sweep was interrupted";
  }
  MPI_Finalize();
  res.runs = std::move(runs);
  return res;
}
#endif

}  // namespace demcheck
