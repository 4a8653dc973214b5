// SPDX-License-Identifier: MIT
// libFuzzer target: bytes -> a scratch file (memfd) -> read_lammps_dump (LAMMPS text `dump custom`).
//
// Expected: IoError "<path>:<line>: <what>". Anything else is a finding: a crash, an uncaught
// exception of another type (std::bad_alloc, std::length_error, ...), a sanitizer report, a hang,
// an allocation past -malloc_limit_mb, or a snapshot whose per-particle arrays differ in length.
//
// Reproducers of past findings (all fixed) are in verification/fuzz/crashes/ and, as regress_*
// seeds, in the corpus, so every run checks them again.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "core/io/io_error.hpp"
#include "core/io/lammps_dump.hpp"
#include "verification/fuzz/fuzz_support.hpp"

using namespace demcheck;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static demcheck_fuzz::ScratchFile file("fuzz_lammps_dump");
  const std::string& path = file.write(data, size);
  try {
    const std::vector<Snapshot> frames = read_lammps_dump(path);
    for (std::size_t k = 0; k < frames.size(); ++k) {
      const Snapshot& s = frames[k];
      const std::size_t n = s.size();
      if (s.position.size() != n || s.velocity.size() != n || s.omega.size() != n || s.radius.size() != n ||
          s.mass.size() != n || s.fixed.size() != n || !s.contacts.empty() || s.dimension != 3)
        demcheck_fuzz::contract_broken("fuzz_lammps_dump",
                                       fmt::format("frame {} (step {}): arrays differ in length from id ({})", k,
                                                   s.step, n));
    }
  } catch (const IoError& e) {
    if (std::string(e.what()).rfind(path, 0) != 0)
      demcheck_fuzz::contract_broken("fuzz_lammps_dump", std::string("IoError without the path: ") + e.what());
  }
  return 0;
}
