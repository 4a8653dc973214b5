// SPDX-License-Identifier: MIT
// libFuzzer target: scene YAML -> load_scene_text -> build_system.
//
// Expected: InputError from the loader (bad YAML, unknown keys, wrong types, ranges), SceneError
// from build_system (impossible packing, past the stability limit, too many particles). Anything
// else is a finding: a crash, an uncaught exception of another type, a sanitizer report, a hang
// (libFuzzer -timeout), an allocation past -rss_limit_mb / -malloc_limit_mb, or a broken contract
// below.
//
// build_system runs under limits.max_particles <= kMaxParticles, so that a fuzzed count is refused
// before allocating instead of becoming a large allocation or a long packing: the particle limit is
// the scene format's own resource bound, and the target checks that it holds.
//
// Reproducers of past findings (all fixed) are in verification/fuzz/crashes/ and, as regress_*
// seeds, in the corpus, so every run checks them again.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>

#include <fmt/format.h>

#include "core/scene/build.hpp"
#include "core/scene/scene.hpp"
#include "core/util/input_error.hpp"
#include "verification/fuzz/fuzz_support.hpp"

using namespace demcheck;

namespace {

constexpr std::int64_t kMaxParticles = 64;

void check(bool ok, const std::string& what) {
  if (!ok) demcheck_fuzz::contract_broken("fuzz_scene", what);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  Scene sc;
  try {
    sc = load_scene_text(text, "fuzz.yaml");
  } catch (const InputError& e) {
    check(std::string(e.what()).rfind("fuzz.yaml", 0) == 0, std::string("InputError without the file name: ") + e.what());
    return 0;
  }
  check(sc.dimension == 2 || sc.dimension == 3, fmt::format("dimension {} loaded", sc.dimension));
  check(sc.particles.generate.has_value() != !sc.particles.list.empty(), "neither or both of count and list loaded");

  sc.max_particles = std::min(sc.max_particles, kMaxParticles);
  try {
    TimestepInfo info;
    const System s = build_system(sc, &info);
    // The limit bounds the generated particles and each glued wall's grain pool (an explicit list
    // is as long as the file makes it).
    const auto glued = std::count_if(sc.walls.begin(), sc.walls.end(), [](const WallSpec& w) { return w.type == "glued"; });
    check(!sc.particles.generate || static_cast<std::int64_t>(s.particles.size()) <= (1 + glued) * kMaxParticles,
          fmt::format("{} particles built under limits.max_particles = {} with {} glued walls", s.particles.size(),
                      kMaxParticles, glued));
    // What `demcheck run` computes next.
    (void)scene_steps(sc, s.dt);
  } catch (const SceneError& e) {
    check(e.what()[0] != '\0', "SceneError without a message");
  }
  return 0;
}
