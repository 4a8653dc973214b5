// SPDX-License-Identifier: MIT
// translate_state_to_lammps at particle level: the core runs a sheared Lees-Edwards box 700 steps
// (its image offset is then far from 0), LAMMPS continues that state 300 steps, and the core goes
// on 300 steps too: without tangential history and without dashpots (LAMMPS's set-up pass would
// give them the full-step velocities where the core's next kick uses its last step's forces: a
// first-order difference, measured 6e-7 d after 300 steps with gamman = 60) the two end states agree
// to round-off grown by the contacts (measured 1.2e-13 d), within the rows' 1e-8 bound. A
// wrong tilt in the data file or the deck's tilt variable puts the images elsewhere and parts
// them at the first contact through the z face (the test's can-fail case: the first version of the
// deck added the starting tilt in the tilt variable as well, where fix deform's variable style
// already starts from the data file's tilt, and was off by that offset).
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <iostream>

#include "core/integrate/verlet.hpp"
#include "core/system/snapshot.hpp"
#include "core/lammps/compare.hpp"
#include "core/lammps/run_lammps.hpp"
#include "core/lammps/translate.hpp"
#include "core/scene/build.hpp"
#include "verification/lammps/lammps_test_util.hpp"

namespace demcheck {
namespace {

using namespace testing_lammps;

const char* kBox = R"(
scene: le-state
dimension: 3
domain: {size: [7, 7, 7], periodic: [x, y, z], lees_edwards: {shear_rate: 0.5}}
particles:
  count: 200
  diameter: {mean: 1.0, spread: 0.1}
  seed: 7
  initial_velocity: {affine_shear: true, temperature: 0.05}
contact:
  normal: {law: linear, stiffness: 20000, damping: none}
time: {dt_over_tc: 0.02, steps: 1000, scheme: lammps}
)";

StateDifference continue_in_lammps(const ScratchDir& dir, double tilt_error) {
  const Scene sc = scene(kBox);
  System s = build_system(sc);
  VelocityVerlet vv(s);
  vv.setup();
  for (int k = 0; k < 700; ++k) vv.step();
  EXPECT_GT(s.box.le_offset, 0.2);  // the images have moved: the tilt matters
  TranslateOptions to;
  to.steps = 300;
  LammpsDeck deck = translate_state_to_lammps(sc, s, to);
  EXPECT_TRUE(deck.exact) << deck.notes.back();
  if (tilt_error != 0) {  // the mutation: the tilt variable adds a starting offset (fix deform already has it)
    const std::size_t at = deck.input.find("variable le_tilt equal ");
    deck.input.insert(at + 23, fmt::format("{}+", tilt_error));
  }
  const LammpsRun run = run_lammps(deck, dir.file("lammps"), kLmp);
  const std::vector<Snapshot> lf = read_lammps_output(deck, run.atoms, "");
  for (int k = 0; k < 300; ++k) vv.step();
  const Snapshot core = take_snapshot(s);
  const StateDifference d = compare_states(core, lf.back());
  std::cout << "dx " << d.dx << " (id " << d.worst_x << "), dv " << d.dv << ", core offset " << core.box.le_offset
            << ", LAMMPS " << lf.back().box.le_offset << ", steps " << core.step << " / " << lf.back().step << "\n";
  return d;
}

TEST(TranslateState, LammpsContinuesALeesEdwardsStateToRoundOff) {
  if (!have_lmp()) GTEST_SKIP() << kLmp << " not installed";
  ScratchDir dir;
  const StateDifference d = continue_in_lammps(dir, 0.0);
  EXPECT_EQ(d.missing, 0u);
  EXPECT_LT(d.dx, 1e-8);
  EXPECT_LT(d.dv, 1e-8);
}

TEST(TranslateState, AWrongStartingTiltIsCaught) {
  if (!have_lmp()) GTEST_SKIP() << kLmp << " not installed";
  ScratchDir dir;
  EXPECT_GT(continue_in_lammps(dir, 0.478).dx, 1e-6);
}

}  // namespace
}  // namespace demcheck
