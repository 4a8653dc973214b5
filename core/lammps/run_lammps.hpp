// SPDX-License-Identifier: MIT
// Runs a translated deck with the LAMMPS binary and reads its dumps back in the core's terms.
#pragma once
#include <stdexcept>
#include <string>
#include <vector>

#include "core/io/snapshot.hpp"
#include "core/lammps/translate.hpp"

namespace demcheck {

// LAMMPS could not be started or stopped with an error; the message carries the exit status and
// the last lines of log.lammps (or of its stdout/stderr when there is no log).
class LammpsRunError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct LammpsRun {
  std::string dir;
  std::string version;      // "29 Sep 2021 - Update 2", from the log's first line ("unknown" if absent)
  std::string log;          // paths; contacts/check are empty when the deck writes none
  std::string atoms, contacts, check;
  double wall_seconds = 0;
};

// Writes deck.input/data/masses into `dir` (created), runs
//   <executable> -in in.lammps -log log.lammps -screen none
// there as a subprocess (no mpirun, OMP_NUM_THREADS=1, stdout/stderr to lmp.out) and returns the
// dumps' paths. Throws LammpsRunError on failure.
LammpsRun run_lammps(const LammpsDeck& deck, const std::string& dir, const std::string& executable = "lmp");

// "29 Sep 2021 - Update 2" from a log text starting "LAMMPS (29 Sep 2021 - Update 2)"; "" if absent.
std::string lammps_version_from_log(const std::string& log_text);

// The dumps of a run of `deck` as the core would have written them: ids back to the core's
// (LAMMPS id - 1), 2D mapped to x-z (lammps_xy_to_xz; a 2D Lees-Edwards xy tilt becomes the offset),
// the Lees-Edwards offset of each frame set to the one its positions and contact forces belong to
// (LAMMPS's dumped tilt is one step ahead of the ghosts the forces saw, see translate_deck.cpp)
// and folded into [0, Lx), le_velocity set; contacts attached (branches from the mapped positions).
// `contacts_path` may be empty. Throws IoError.
std::vector<Snapshot> read_lammps_output(const LammpsDeck& deck, const std::string& atoms_path,
                                         const std::string& contacts_path);

}  // namespace demcheck
