// SPDX-License-Identifier: MIT
// `demcheck validate` on a real LAMMPS shear flow: the golden Lees-Edwards cell (dry_shear_2d_le,
// 1000 disks, mu_c = 0.4, e = 0.1, phi = 0.518) is prepared by the core (its box compression is
// not expressible in LAMMPS: fix deform remaps positions or boundary velocities, not both), and from
// t = 40 LAMMPS continues the state for 40 time units (translate_state_to_lammps, 2D: an xy tilt).
// Its raw dumps, read as any LAMMPS user's, must pass the regime's golden reference and the
// paper's law; the same continuation with friction 0 or with the stiffness in wrong units (1/1000)
// must fail, and the validation must name the symptom.
//
// The reference's tolerances are the prediction interval of one new sample from the core's ten CI
// seeds (golden/dry_shear_2d_le/tolerances.yaml, golden/README.md): a LAMMPS run of the same
// physics is another sample. Measured (seed 11, against the three-seed reference of 2026-12-13):
// c_mu 0.434 against 0.421 +- 0.039 (now 0.430 +- 0.081); friction 0: c_mu 0.335 (the paper's mu_c = 0
// value, about 0.3); stiffness / 1000: no valid cell at all (the grains overlap through each
// other). Normal damping off leaves the bulk numbers inside their tolerances, as the paper says
// (c_mu is the same for e = 0.1 and 0.9): it fails on the contact law identified from the dumps
// (core/analysis/contact_law.hpp), whose dashpot is then 1.2e-8 of the regime's.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/integrate/run.hpp"
#include "core/io/checkpoint.hpp"
#include "core/lammps/run_lammps.hpp"
#include "core/lammps/translate.hpp"
#include "core/scene/build.hpp"
#include "verification/lammps/lammps_test_util.hpp"

namespace demcheck {
namespace {

using namespace testing_lammps;

struct Prepared {
  Scene scene;
  LammpsDeck deck;
};

// The core runs the golden cell to t = 40 (compression over by t = 20); the deck continues it.
Prepared prepare(const ScratchDir& dir) {
  Scene sc = load_scene_file(std::string(DEMCHECK_SOURCE_DIR) + "/golden/dry_shear_2d_le/scene_ci.yaml");
  sc.duration = 40;
  sc.output_file.clear();
  RunOptions ro;
  ro.progress = false;
  ro.checkpoint_file = dir.file("t40.ckpt.h5");
  run_scene(sc, ro);
  System s = build_system(sc);
  restore_checkpoint(ro.checkpoint_file, s);
  TranslateOptions to;
  to.allow_approximate = true;  // restitution over polydisperse pairs, the core's sliding rule, the histories
  to.steps = std::llround(40.0 / s.dt);
  to.dump_every = std::llround(0.5 / s.dt);
  return {sc, translate_state_to_lammps(sc, s, to)};
}

struct Verdict {
  int exit_code = -1;
  nlohmann::json report;
  std::string output;
};

Verdict validate_lammps(const LammpsDeck& deck, const ScratchDir& dir, const std::string& name) {
  const LammpsRun run = run_lammps(deck, dir.file(name), kLmp);
  const std::string out = dir.file(name + "_validation"), log = dir.file(name + ".log");
  const std::string cmd = std::string(DEMCHECK_BINARY) + " validate dry_shear_2d_le " + run.atoms + " --contacts " +
                          run.contacts + " --dimension 2 --plane-xy --le-shear-rate 0.1 --from 5 -o " + out + " > " +
                          log + " 2>&1";
  Verdict v;
  v.exit_code = WEXITSTATUS(std::system(cmd.c_str()));
  v.output = slurp(log);
  std::ifstream in(out + "/validation.json");
  if (in) v.report = nlohmann::json::parse(in);
  std::cout << v.output;
  return v;
}

// Sets coefficient k (0 kn, 1 kt, 2 gamman, 3 gammat, 4 xmu) of `pair_style gran/hooke/history`:
// what a LAMMPS user mistypes.
void set_pair_coefficient(LammpsDeck& deck, int k, const std::string& value) {
  const std::string key = "pair_style gran/hooke/history ";
  const std::size_t at = deck.input.find(key);
  ASSERT_NE(at, std::string::npos) << deck.input;
  const std::size_t end = deck.input.find('\n', at);
  std::istringstream line(deck.input.substr(at + key.size(), end - at - key.size()));
  std::vector<std::string> c{std::istream_iterator<std::string>(line), std::istream_iterator<std::string>()};
  ASSERT_GT(c.size(), std::size_t(k)) << deck.input.substr(at, end - at);
  c[k] = value;
  std::string out;
  for (const std::string& t : c) out += (out.empty() ? "" : " ") + t;
  deck.input.replace(at + key.size(), end - at - key.size(), out);
}

double measured(const Verdict& v, const std::string& check) {
  for (const auto& row : v.report["checks"])
    if (row["check"] == check) return row["measured"].get<double>();
  ADD_FAILURE() << "no row " << check << " in " << v.report.dump();
  return std::nan("");
}

std::string symptoms(const Verdict& v) { return v.report.value("symptoms", nlohmann::json::array()).dump(); }

TEST(ValidateLammps, ARealLammpsShearFlowPassesAndWrongInputsFailNamingTheSymptom) {
  if (!have_lmp()) GTEST_SKIP() << kLmp << " not installed";
  ScratchDir dir;
  Prepared p = prepare(dir);
  const std::string kn = "2000 1000 ";
  ASSERT_NE(p.deck.input.find("pair_style gran/hooke/history " + kn), std::string::npos) << p.deck.input;
  ASSERT_NE(p.deck.data.find(" xy xz yz"), std::string::npos);

  const Verdict good = validate_lammps(p.deck, dir, "lammps");
  EXPECT_EQ(good.exit_code, 0) << good.output;
  EXPECT_TRUE(good.report.value("pass", false));
  EXPECT_EQ(symptoms(good), "[]");

  // the contact law as LAMMPS's dumps show it is the regime's
  // (measured a = 1.0002, b = 1.0023; the half-step velocity of LAMMPS's dashpot and its one
  // gamman for all pair sizes are each below 1 %, so 0.02 is a bound with room)
  EXPECT_NEAR(measured(good, "contact_stiffness_ratio"), 1.0, 0.02);
  EXPECT_NEAR(measured(good, "contact_damping_ratio"), 1.0, 0.02);

  // friction 0 (xmu = 0): c_mu falls to the paper's mu_c = 0 value
  LammpsDeck frictionless = p.deck;
  set_pair_coefficient(frictionless, 4, "0");
  const Verdict f = validate_lammps(frictionless, dir, "frictionless");
  EXPECT_EQ(f.exit_code, 1) << f.output;
  EXPECT_NE(symptoms(f).find("too little friction"), std::string::npos) << symptoms(f);
  EXPECT_LT(measured(f, "c_mu"), 0.38);

  // the stiffness in wrong units (1/1000): the grains overlap through each other
  LammpsDeck soft = p.deck;
  set_pair_coefficient(soft, 0, "2");
  set_pair_coefficient(soft, 1, "1");
  const Verdict s = validate_lammps(soft, dir, "soft");
  EXPECT_EQ(s.exit_code, 1) << s.output;
  EXPECT_NE(symptoms(s).find("stiffness"), std::string::npos) << symptoms(s);

  // the normal damping off (gamman = 0): the bulk numbers barely move (c_mu does not depend on e,
  // the paper), the contact law names it
  LammpsDeck elastic = p.deck;
  set_pair_coefficient(elastic, 2, "0");
  const Verdict e = validate_lammps(elastic, dir, "undamped");
  EXPECT_EQ(e.exit_code, 1) << e.output;
  EXPECT_NE(symptoms(e).find("damping"), std::string::npos) << symptoms(e);
  EXPECT_LT(std::fabs(measured(e, "contact_damping_ratio")), 0.01);  // measured 1.2e-8
}

}  // namespace
}  // namespace demcheck
