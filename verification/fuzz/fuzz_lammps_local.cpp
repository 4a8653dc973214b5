// SPDX-License-Identifier: MIT
// libFuzzer target: a fixed, valid per-atom dump (read once) plus the fuzzed bytes as its `dump
// local` companion -> attach_lammps_contacts.
//
// The per-atom dump has three frames: TIMESTEP 0 in an orthogonal box periodic in x and z,
// TIMESTEP 100 twice (repeated steps pair up in file order) in the Lees-Edwards triclinic box
// (tilt xz = 0.5), so the minimum-image branch reconstruction is reached. Ids 1..4, radius 0.5.
//
// Expected: IoError "<path>:<line>: <what>", after which the frames must be unchanged (the
// documented contract). Anything else is a finding: a crash, an uncaught exception of another type,
// a sanitizer report, a hang, an allocation past -malloc_limit_mb, a changed frame after an error,
// or an attached contact whose ids are not the frame's.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "core/io/io_error.hpp"
#include "core/io/lammps_dump.hpp"
#include "core/io/lammps_local.hpp"
#include "verification/fuzz/fuzz_support.hpp"

using namespace demcheck;

namespace {

const char kAtoms[] =
    "ITEM: TIME\n0\nITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n4\nITEM: BOX BOUNDS pp ff pp\n"
    "0 4\n-0.5 0.5\n0 4\n"
    "ITEM: ATOMS id type radius mass x y z vx vy vz omegax omegay omegaz\n"
    "1 1 0.5 0.5236 0.5 0 0.5 0 0 0 0 0 0\n"
    "2 1 0.5 0.5236 1.45 0 0.5 0 0 0 0 0 0\n"
    "3 1 0.5 0.5236 3.6 0 0.5 0 0 0 0 0 0\n"
    "4 2 0.5 0.5236 0.5 0 3.55 0 0 0 0 0 0\n"
    "ITEM: TIME\n1\nITEM: TIMESTEP\n100\nITEM: NUMBER OF ATOMS\n4\nITEM: BOX BOUNDS xy xz yz pp pp pp\n"
    "0 4.5 0\n-0.5 0.5 0.5\n0 4 0\n"
    "ITEM: ATOMS id type radius mass x y z vx vy vz omegax omegay omegaz\n"
    "1 1 0.5 0.5236 0.5 0 0.2 0 0 0 0 0 0\n"
    "2 1 0.5 0.5236 1.1 0 3.8 0 0 0 0 0 0\n"
    "3 1 0.5 0.5236 3.9 0 2 0 0 0 0 0 0\n"
    "4 2 0.5 0.5236 2.9 0 2 0 0 0 0 0 0\n"
    "ITEM: TIME\n1\nITEM: TIMESTEP\n100\nITEM: NUMBER OF ATOMS\n4\nITEM: BOX BOUNDS xy xz yz pp pp pp\n"
    "0 4.5 0\n-0.5 0.5 0.5\n0 4 0\n"
    "ITEM: ATOMS id x y z radius\n"
    "4 2.9 0 2 0.5\n"
    "3 3.9 0 2 0.5\n"
    "2 1.1 0 3.8 0.5\n"
    "1 0.5 0 0.2 0.5\n";

const std::vector<Snapshot>& atoms() {
  static const std::vector<Snapshot> frames = [] {
    demcheck_fuzz::ScratchFile f("fuzz_lammps_local_atoms");
    const std::vector<Snapshot> s =
        read_lammps_dump(f.write(reinterpret_cast<const std::uint8_t*>(kAtoms), sizeof kAtoms - 1));
    if (s.size() != 3) {
      std::fprintf(stderr, "fuzz_lammps_local: the fixed per-atom dump gave %zu frames\n", s.size());
      std::abort();
    }
    return s;
  }();
  return frames;
}

bool same_particles(const Snapshot& a, const Snapshot& b) {
  return a.step == b.step && a.id == b.id && a.position == b.position && a.radius == b.radius;
}

void check(bool ok, const std::string& what) {
  if (!ok) demcheck_fuzz::contract_broken("fuzz_lammps_local", what);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static demcheck_fuzz::ScratchFile file("fuzz_lammps_local");
  const std::vector<Snapshot>& base = atoms();
  std::vector<Snapshot> frames = base;
  const std::string& path = file.write(data, size);
  try {
    attach_lammps_contacts(frames, path);
  } catch (const IoError& e) {
    check(std::string(e.what()).rfind(path, 0) == 0, std::string("IoError without the path: ") + e.what());
    for (std::size_t k = 0; k < frames.size(); ++k)
      check(frames[k].contacts.empty() && same_particles(frames[k], base[k]),
            fmt::format("frame {} changed by a failed attach_lammps_contacts ({} contacts)", k,
                        frames[k].contacts.size()));
    return 0;
  }
  check(frames.size() == base.size(), "attach_lammps_contacts changed the number of frames");
  for (std::size_t k = 0; k < frames.size(); ++k) {
    check(same_particles(frames[k], base[k]), fmt::format("frame {}: particles changed", k));
    for (const SnapshotContact& c : frames[k].contacts)
      check(c.i >= 1 && c.i <= 4 && (c.j < 0 || (c.j >= 1 && c.j <= 4)),
            fmt::format("frame {}: contact {} {} names an id that is not a particle", k, c.i, c.j));
  }
  return 0;
}
