// SPDX-License-Identifier: MIT
// A sweep across machines: `mpirun -np N demcheck sweep SWEEP.yaml -o DIR` (Debian's OpenMPI).
// Rank 0 prepares the members (scenes checked, done ones skipped, as run_sweep does) and hands
// them out one at a time to whichever rank asks, running members itself between requests; each
// rank runs one member at a time as a child process. DIR must be on a file system every rank
// sees. Only rank 0 gets the members' statuses back (and collects them); the other ranks get an
// empty list.
#pragma once
#include <vector>

#include "core/sweep/sweep_run.hpp"

namespace demcheck {

// Built with MPI (CMake found it; DEMCHECK_WITH_MPI).
bool sweep_mpi_available();
// Started by an MPI launcher with more than one rank (OMPI_COMM_WORLD_SIZE, PMI_SIZE or
// PMIX_SIZE greater than 1 in the environment).
bool sweep_mpi_launched();

struct MpiSweepResult {
  int rank = 0, size = 1;
  std::vector<MemberRun> runs;  // rank 0 only
};
// std::runtime_error when demcheck was built without MPI.
MpiSweepResult run_sweep_mpi(const SweepSpec& spec, const SweepRunOptions& opt);

}  // namespace demcheck
