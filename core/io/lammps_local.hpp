// SPDX-License-Identifier: MIT
// LAMMPS text `dump local` frames carrying the contact list, as LAMMPS writes them with
// `dump_modify time yes`:
//
//   ITEM: TIME                      (the simulation time, %.17g)
//   ITEM: TIMESTEP
//   ITEM: NUMBER OF ENTRIES
//   ITEM: BOX BOUNDS pp ff pp       (same box lines as the per-atom dump, Lees-Edwards as tilt xz)
//   ITEM: ENTRIES id1 id2 fx fy fz branchx branchy branchz overlap
//
// One row per contact: the two ids (id2 < 0 is a wall, SnapshotContact::j), the force on id1 from
// id2, the branch vector x_id1 - x_id2 (minimum image) and the overlap, all at %.17g so they read
// back exactly. The reader also takes the dumps that real LAMMPS writes with the commands in
// docs/lammps_dumps.md (compute property/local + compute pair/local), reconstructing the branch
// from the per-atom positions of the frame with the same TIMESTEP.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "core/io/io_error.hpp"
#include "core/io/lammps_text.hpp"
#include "core/io/snapshot.hpp"

namespace demcheck {

class LammpsLocalWriter {
 public:
  explicit LammpsLocalWriter(const std::string& path);  // creates (truncates) the file
  ~LammpsLocalWriter();
  LammpsLocalWriter(LammpsLocalWriter&& other) noexcept;
  LammpsLocalWriter& operator=(LammpsLocalWriter&& other) noexcept;
  LammpsLocalWriter(const LammpsLocalWriter&) = delete;
  LammpsLocalWriter& operator=(const LammpsLocalWriter&) = delete;

  void append(const Snapshot& s);  // writes the frame's contacts and flushes; throws IoError
  void close();                    // idempotent; throws IoError if the last write failed

 private:
  lammps_text::OutputFile out_;
};

// Which ENTRIES header names hold which quantity. Each entry lists candidate names; the first one
// present in the header is used. The defaults read both this writer's files and the LAMMPS
// commands of docs/lammps_dumps.md (c_pid = property/local patom1 patom2,
// c_pf = pair/local dist fx fy fz p1 p2 p3).
struct LammpsLocalColumns {
  using Names = std::vector<std::string>;
  Names id1 = {"id1", "c_pid[1]"};  // required
  Names id2 = {"id2", "c_pid[2]"};  // required
  std::array<Names, 3> force = {{{"fx", "c_pf[2]"}, {"fy", "c_pf[3]"}, {"fz", "c_pf[4]"}}};  // required
  // Optional, added to force: the tangential part, which LAMMPS granular pair styles leave out of
  // pair/local fx fy fz and report as p1 p2 p3.
  std::array<Names, 3> force_tangential = {{{"c_pf[5]"}, {"c_pf[6]"}, {"c_pf[7]"}}};
  // Optional; when absent the branch is the minimum image x_id1 - x_id2 of the per-atom frame.
  std::array<Names, 3> branch = {{{"branchx"}, {"branchy"}, {"branchz"}}};
  Names overlap = {"overlap"};      // optional; else r1 + r2 - distance (walls: r1 - |branch|)
  Names distance = {"c_pf[1]"};     // optional centre distance |x_id1 - x_id2|
  // With a distance column, a particle pair whose |branch| differs from it by more than
  // distance_tolerance * max(r1 + r2, distance) is an error (misaligned rows, wrong frame, or
  // positions printed with too few digits). Negative: no check.
  double distance_tolerance = 1e-6;
};

// Reads every frame of a dump local file and fills `frames[k].contacts` (replacing what was
// there) of the per-atom frame with the same TIMESTEP; repeated timesteps pair up in file order.
// Time and box come from the per-atom frame. A local frame without a per-atom frame, a per-atom
// frame without a local frame, an unknown id and malformed input throw IoError
// "<path>:<line>: <what>"; on error `frames` is left unchanged.
void attach_lammps_contacts(std::vector<Snapshot>& frames, const std::string& local_path,
                            const LammpsLocalColumns& columns = {});

// Writes `frames` as a per-atom dump (LammpsDumpWriter) and a dump local file with the contacts.
void export_lammps(const std::vector<Snapshot>& frames, const std::string& atoms_path,
                   const std::string& local_path);

// read_lammps_dump(atoms_path) plus, unless local_path is empty, attach_lammps_contacts.
std::vector<Snapshot> read_lammps(const std::string& atoms_path, const std::string& local_path,
                                  const LammpsLocalColumns& columns = {});

}  // namespace demcheck
