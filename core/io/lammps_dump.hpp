// SPDX-License-Identifier: MIT
// LAMMPS text `dump custom` frames, as LAMMPS writes them with `dump_modify time yes`:
//
//   ITEM: TIME                      (the simulation time, %.17g)
//   ITEM: TIMESTEP
//   ITEM: NUMBER OF ATOMS
//   ITEM: BOX BOUNDS pp ff pp       (pp periodic, ff fixed, per axis; bounds at %1.16e)
//   ITEM: ATOMS id type radius mass x y z vx vy vz omegax omegay omegaz
//
// type is 1 for free and 2 for fixed particles; numbers are printed with 17 significant digits
// (%.17g), so they read back exactly. A Lees-Edwards box (le_offset != 0) is written as the LAMMPS
// triclinic box with tilt xz = le_offset (xy = yz = 0): `ITEM: BOX BOUNDS xy xz yz pp pp pp` and
// lines "xlo_bound xhi_bound xy", "ylo_bound yhi_bound xz", "zlo_bound zhi_bound yz", where
// xlo_bound = xlo + min(0, xy, xz, xy + xz), xhi_bound = xhi + max(0, xy, xz, xy + xz),
// ylo_bound = ylo + min(0, yz), yhi_bound = yhi + max(0, yz).
#pragma once
#include <string>
#include <vector>

#include "core/io/io_error.hpp"
#include "core/io/lammps_text.hpp"
#include "core/io/snapshot.hpp"

namespace demcheck {

class LammpsDumpWriter {
 public:
  explicit LammpsDumpWriter(const std::string& path);  // creates (truncates) the file
  ~LammpsDumpWriter();
  LammpsDumpWriter(LammpsDumpWriter&& other) noexcept;
  LammpsDumpWriter& operator=(LammpsDumpWriter&& other) noexcept;
  LammpsDumpWriter(const LammpsDumpWriter&) = delete;
  LammpsDumpWriter& operator=(const LammpsDumpWriter&) = delete;

  void append(const Snapshot& s);  // writes one frame and flushes; throws IoError
  void close();                    // idempotent; throws IoError if the last write failed

 private:
  lammps_text::OutputFile out_;
};

// Reads every frame of a text dump. Columns are mapped by their header names, in any order:
// required id and x y z (or xu yu zu); optional type (2 -> fixed), radius, mass, vx vy vz,
// omegax omegay omegaz (absent ones read as 0); other columns are ignored. Triclinic boxes with
// xy = yz = 0 give le_offset = xz; le_velocity, contacts and fluid forces are not in a dump and
// read as zero/empty; dimension is set to 3 (a dump does not say). Malformed input throws IoError
// "<path>:<line>: <what>".
std::vector<Snapshot> read_lammps_dump(const std::string& path);

}  // namespace demcheck
