// SPDX-License-Identifier: MIT
// Binary impacts, the core against the real LAMMPS (/usr/bin/lmp): with the core's LAMMPS
// parameterisation (scheme lammps, convention lammps, lammps_gamman) both run the same algorithm,
// so rebound velocities, e and t_c agree to round-off; with scheme consistent they differ at first
// order in dt/t_c; a deliberately wrong LAMMPS input is caught and its symptom named.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "core/lammps/compare.hpp"
#include "core/lammps/run_lammps.hpp"
#include "verification/lammps/lammps_test_util.hpp"

namespace demcheck {
namespace {

using namespace testing_lammps;

double rel(const CrosscheckRow& r) { return r.difference / std::max(std::fabs(r.core), 1e-300); }

CrosscheckReport run(const std::string& yaml, const ScratchDir& dir,
                     std::function<void(LammpsDeck&)> edit = nullptr) {
  CrosscheckOptions o;
  o.dir = dir.str();
  o.lmp = kLmp;
  o.edit_deck = std::move(edit);
  CrosscheckReport r = crosscheck_lammps(scene(yaml), o);
  std::cout << r.table();
  return r;
}

// Two unequal spheres head-on, contact start not commensurate with dt.
const char* kHeadOn = R"(
scene: head-on
dimension: 3
domain: {size: [6, 6, 6], origin: [-3, -3, -3]}
particles:
  density: 1.909859317102744
  list:
    - {position: [-0.5503, 0, 0], velocity: [0.5, 0, 0], radius: 0.5}
    - {position: [0.55, 0, 0], velocity: [-0.7, 0, 0], radius: 0.45}
contact:
  normal: {law: linear, stiffness: 10000, damping: lammps_gamman, gamman: 30}
time: {dt_over_tc: 0.01, duration: 0.25, scheme: lammps}
)";

// Oblique, spinning, with friction (sliding then sticking) and LAMMPS's own sliding rule.
const char* kOblique = R"(
scene: oblique-friction
dimension: 3
domain: {size: [6, 6, 6], origin: [-3, -3, -3]}
particles:
  density: 1.909859317102744
  list:
    - {position: [-0.6, 0.31, 0.05], velocity: [1.0, -0.2, 0.1], omega: [0, 0, 3], radius: 0.5}
    - {position: [0.6, -0.1, 0], velocity: [-0.8, 0.3, 0], omega: [1, 0, 0], radius: 0.55}
contact:
  normal: {law: linear, stiffness: 20000, damping: lammps_gamman, gamman: 40}
  tangential: {law: history, friction: 0.3, stiffness_ratio: 0.2857142857142857, damping: lammps_gammat, gammat: 20, convention: lammps}
time: {dt_over_tc: 0.02, duration: 0.6, scheme: lammps}
)";

TEST(CrosscheckImpact, HeadOnSameAlgorithmAgreesToRoundOff) {
  if (!have_lmp()) GTEST_SKIP() << kLmp << " not installed";
  ScratchDir dir;
  const CrosscheckReport r = run(kHeadOn, dir);
  EXPECT_EQ(r.lammps_version, "29 Sep 2021 - Update 2");
  EXPECT_EQ(r.kind, "impact");
  EXPECT_TRUE(r.passed()) << r.table();
  EXPECT_LT(rel(find_row(r, "normal restitution")), 1e-13);
  EXPECT_LT(rel(find_row(r, "rebound velocity of grain 0")), 1e-13);
  EXPECT_LT(rel(find_row(r, "rebound velocity of grain 1")), 1e-13);
  EXPECT_LT(rel(find_row(r, "contact duration")), 1e-12);
  // the force-time curve, step by step (measured 5.8e-13 of the peak force: a difference of
  // velocities over dt, so the velocities' round-off times t_c / dt)
  EXPECT_LT(find_row(r, "force-time curve").difference, 1e-11);
  // the json names the version
  EXPECT_NE(slurp(dir.file("crosscheck.json")).find("\"lammps_version\": \"29 Sep 2021 - Update 2\""), std::string::npos);
}

TEST(CrosscheckImpact, ObliqueWithFrictionAgreesToRoundOff) {
  if (!have_lmp()) GTEST_SKIP() << kLmp << " not installed";
  ScratchDir dir;
  const CrosscheckReport r = run(kOblique, dir);
  EXPECT_TRUE(r.passed()) << r.table();
  EXPECT_LT(rel(find_row(r, "tangential rebound")), 1e-12);
  EXPECT_LT(rel(find_row(r, "rebound angular velocity of grain 0")), 1e-12);
  EXPECT_LT(rel(find_row(r, "rebound velocity of grain 1")), 1e-12);
  const CrosscheckRow& t = find_row(r, "tangential rebound");
  EXPECT_GT(std::fabs(t.core - 1.0), 0.05) << "friction must act";
}

// A sphere onto the plane z = 0 at an angle, with spin: fix wall/gran (m_eff = m).
TEST(CrosscheckImpact, WallImpactWithFrictionAgreesToRoundOff) {
  if (!have_lmp()) GTEST_SKIP() << kLmp << " not installed";
  ScratchDir dir;
  const CrosscheckReport r = run(R"(
scene: wall-impact
dimension: 3
domain: {size: [4, 4, 4], origin: [-2, -2, 0]}
particles:
  density: 2.0
  list:
    - {position: [0, 0, 0.53], velocity: [0.6, 0.2, -1.0], omega: [0, 2, 0], radius: 0.5}
contact:
  normal: {law: linear, stiffness: 5000, restitution: 0.7}
  tangential: {law: history, friction: 0.4, stiffness_ratio: 0.4, convention: lammps}
walls:
  - {type: plane, normal: [0, 0, 1], point: [0, 0, 0], velocity: [0.25, 0, 0]}
time: {dt_over_tc: 0.02, duration: 0.3, scheme: lammps}
)", dir);
  EXPECT_TRUE(r.exact) << "one grain: restitution maps exactly (m_eff = m)";
  EXPECT_TRUE(r.passed()) << r.table();
  EXPECT_NEAR(find_row(r, "normal restitution").core, 0.7, 0.02);
  EXPECT_LT(rel(find_row(r, "normal restitution")), 1e-12);
  EXPECT_LT(rel(find_row(r, "rebound angular velocity of grain 0")), 1e-12);
}

// 2D: the core's x-z plane is LAMMPS's x-y; omega about the core's y is about LAMMPS's -z. The
// spin after an oblique impact with friction tests the sign of the reflection.
TEST(CrosscheckImpact, Oblique2dMapsThePlaneAndTheSpinSign) {
  if (!have_lmp()) GTEST_SKIP() << kLmp << " not installed";
  ScratchDir dir;
  const CrosscheckReport r = run(R"(
scene: oblique-2d
dimension: 2
domain: {size: [6, 6], origin: [-3, -3]}
particles:
  density: 1.0
  list:
    - {position: [-0.55, 0.3], velocity: [1.0, 0.0], omega: 2.0, radius: 0.5}
    - {position: [0.55, 0.0], velocity: [-1.0, 0.1], radius: 0.5}
contact:
  normal: {law: linear, stiffness: 10000, damping: lammps_gamman, gamman: 20}
  tangential: {law: history, friction: 0.5, stiffness_ratio: 0.5, damping: lammps_gammat, gammat: 10, convention: lammps}
time: {dt_over_tc: 0.02, duration: 0.4, scheme: lammps}
)", dir);
  EXPECT_TRUE(r.passed()) << r.table();
  EXPECT_LT(rel(find_row(r, "rebound angular velocity of grain 1")), 1e-12);
}

// 2D onto a plane wall: the core's z wall is LAMMPS's yplane; gravity along the core's -z.
TEST(CrosscheckImpact, WallImpact2dWithGravity) {
  if (!have_lmp()) GTEST_SKIP() << kLmp << " not installed";
  ScratchDir dir;
  const CrosscheckReport r = run(R"(
scene: wall-2d
dimension: 2
domain: {size: [4, 4], origin: [-2, 0]}
particles:
  density: 1.0
  list: [{position: [0, 0.6], velocity: [0.5, -1.0], omega: -3.0, radius: 0.5}]
contact:
  normal: {law: linear, stiffness: 4000, restitution: 0.6}
  tangential: {law: history, friction: 0.3, stiffness_ratio: 0.5, convention: lammps}
walls: [{type: plane, normal: [0, 1], point: [0, 0], velocity: [-0.2, 0]}]
forces: [{gravity: [0, -1]}]
time: {dt_over_tc: 0.02, duration: 0.3, scheme: lammps}
)", dir);
  EXPECT_TRUE(r.passed()) << r.table();
  EXPECT_LT(rel(find_row(r, "rebound angular velocity of grain 0")), 1e-12);
  EXPECT_LT(rel(find_row(r, "tangential rebound")), 1e-12);
}

// Hertz with the LAMMPS parameterisation maps exactly to gran/hertz/history (kn = (4/3) Y*, kt = 8 G*,
// both in pressure units): a sphere onto a wall and onto another sphere, oblique, with friction.
TEST(CrosscheckImpact, HertzHistoryAgreesToRoundOff) {
  if (!have_lmp()) GTEST_SKIP() << kLmp << " not installed";
  for (const char* walls : {"", "walls: [{type: plane, normal: [0, 0, 1], point: [0, 0, -0.5]}]\n"}) {
    SCOPED_TRACE(walls);
    ScratchDir dir;
    const std::string second = *walls ? "" : "    - {position: [0.3, 0, -0.95], velocity: [0, 0, 0.5], radius: 0.45}\n";
    const CrosscheckReport r = run(std::string(R"(
scene: hertz-impact
dimension: 3
domain: {size: [6, 6, 6], origin: [-3, -3, -3]}
particles:
  density: 2.0
  list:
    - {position: [0, 0, 0.03], velocity: [0.4, 0.1, -1.0], omega: [0, 1, 0], radius: 0.5}
)") + second + R"(contact:
  normal: {law: hertz, youngs_modulus: 100000, poisson_ratio: 0.3, damping: lammps_gamman, gamman: 40}
  tangential: {law: history, friction: 0.4, damping_ratio: 0.5, convention: lammps}
)" + walls + "time: {dt: 4e-5, duration: 0.2, scheme: lammps}\n", dir);
    EXPECT_EQ(r.params.pair_style, "gran/hertz/history");
    EXPECT_TRUE(r.passed()) << r.table();
    EXPECT_LT(rel(find_row(r, "normal restitution")), 1e-12);
    EXPECT_LT(rel(find_row(r, "rebound angular velocity of grain 0")), 1e-12);
  }
}

// scheme consistent: LAMMPS's dashpot sees v(n+1/2): a first-order difference, inside the
// first-order tolerance but far above round-off.
TEST(CrosscheckImpact, ConsistentSchemeDiffersAtFirstOrder) {
  if (!have_lmp()) GTEST_SKIP() << kLmp << " not installed";
  ScratchDir dir;
  std::string yaml = kHeadOn;
  yaml.replace(yaml.find("scheme: lammps"), 14, "scheme: consistent");
  const CrosscheckReport r = run(yaml, dir);
  EXPECT_FALSE(r.same_time_scheme);
  EXPECT_TRUE(r.passed()) << r.table();
  const CrosscheckRow& e = find_row(r, "normal restitution");
  EXPECT_GT(e.difference, 1e-6) << "the schemes differ at first order";
  EXPECT_LT(e.difference, e.tolerance);
}

// ---- deliberately wrong LAMMPS inputs: caught, and the symptom named ------------------------------

std::string replace_pair_coefficient(std::string input, int index, const std::string& value) {
  const std::size_t a = input.find("pair_style gran/hooke/history ");
  const std::size_t e = input.find('\n', a);
  std::istringstream w(input.substr(a, e - a));
  std::vector<std::string> words{std::istream_iterator<std::string>(w), std::istream_iterator<std::string>()};
  words.at(static_cast<std::size_t>(2 + index)) = value;
  std::string line;
  for (const std::string& x : words) line += (line.empty() ? "" : " ") + x;
  return input.replace(a, e - a, line);
}

TEST(CrosscheckWrongInput, DampingOffIsCaughtAsElasticImpact) {
  if (!have_lmp()) GTEST_SKIP() << kLmp << " not installed";
  ScratchDir dir;
  const CrosscheckReport r = run(kHeadOn, dir, [](LammpsDeck& d) { d.input = replace_pair_coefficient(d.input, 2, "0"); });
  EXPECT_FALSE(r.passed());
  const CrosscheckRow& e = find_row(r, "normal restitution");
  EXPECT_EQ(e.verdict, "FAIL");
  EXPECT_NEAR(e.lammps, 1.0, 1e-3);
  EXPECT_NE(e.hint.find("normal damping is off"), std::string::npos) << e.hint;
}

TEST(CrosscheckWrongInput, StiffnessInWrongUnitsIsCaughtByTheContactDuration) {
  if (!have_lmp()) GTEST_SKIP() << kLmp << " not installed";
  ScratchDir dir;
  // kn given 4x too stiff (e.g. a unit slip): t_c halves
  const CrosscheckReport r = run(kHeadOn, dir, [](LammpsDeck& d) { d.input = replace_pair_coefficient(d.input, 0, "40000"); });
  const CrosscheckRow& t = find_row(r, "contact duration");
  EXPECT_EQ(t.verdict, "FAIL");
  const std::string lead = "stiffness is about ";
  const auto at = t.hint.find(lead);
  ASSERT_NE(at, std::string::npos) << t.hint;
  const std::string rest = t.hint.substr(at + lead.size());
  ASSERT_NE(rest.find(" times"), std::string::npos) << t.hint;
  EXPECT_NEAR(std::stod(rest), 4.0, 0.1) << t.hint;
  // and the force-time curves part: a stiffer spring peaks higher and earlier
  EXPECT_EQ(find_row(r, "force-time curve").verdict, "FAIL");
  EXPECT_GT(find_row(r, "force-time curve").lammps, 1.5 * find_row(r, "force-time curve").core);
}

TEST(CrosscheckWrongInput, FrictionZeroIsCaughtByTheTangentialRebound) {
  if (!have_lmp()) GTEST_SKIP() << kLmp << " not installed";
  ScratchDir dir;
  const CrosscheckReport r = run(kOblique, dir, [](LammpsDeck& d) { d.input = replace_pair_coefficient(d.input, 4, "0"); });
  const CrosscheckRow& t = find_row(r, "tangential rebound");
  EXPECT_EQ(t.verdict, "FAIL");
  EXPECT_NE(t.hint.find("no tangential force in LAMMPS"), std::string::npos) << t.hint;
}

TEST(RunLammps, AFailingInputThrowsWithTheLogTail) {
  if (!have_lmp()) GTEST_SKIP() << kLmp << " not installed";
  ScratchDir dir;
  LammpsDeck deck = translate_to_lammps(scene(kHeadOn));
  deck.input += "fix broken all no_such_style\n";
  try {
    run_lammps(deck, dir.str(), kLmp);
    FAIL() << "expected LammpsRunError";
  } catch (const LammpsRunError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("exit status 1"), std::string::npos) << what;
    EXPECT_NE(what.find("ERROR"), std::string::npos) << what;
    EXPECT_NE(what.find("no_such_style"), std::string::npos) << what;
  }
  EXPECT_THROW(run_lammps(deck, dir.str(), "/nonexistent/lmp"), LammpsRunError);
}

}  // namespace
}  // namespace demcheck

namespace demcheck {
namespace {

using namespace testing_lammps;

// Two spheres meeting through the Lees-Edwards face: grain 1's image below moves with -gdot Lz.
// The deck's tilt is gdot Lz (step + 1) dt: fix deform updates the box at the end of a step, so
// the ghosts of step n+1 then sit where the core's images are at t_{n+1}.
const char* kThroughLeesEdwards = R"(
scene: le-impact
dimension: 3
domain: {size: [6, 6, 6], origin: [-3, -3, -3], periodic: [x, y, z], lees_edwards: {shear_rate: 0.5}}
particles:
  density: 1.909859317102744
  list:
    - {position: [0, 0, -2.6], velocity: [0.05, 0, 0], radius: 0.5}
    - {position: [1.5, 0, 2.6], radius: 0.5}
contact:
  normal: {law: linear, stiffness: 10000, damping: lammps_gamman, gamman: 30}
  tangential: {law: history, friction: 0.3, convention: lammps}
time: {dt_over_tc: 0.02, duration: 1.0, scheme: lammps}
)";

TEST(CrosscheckImpact, ThroughTheLeesEdwardsImagesAgreesToRoundOff) {
  if (!have_lmp()) GTEST_SKIP() << kLmp << " not installed";
  ScratchDir dir;
  const CrosscheckReport r = run(kThroughLeesEdwards, dir);
  EXPECT_EQ(r.kind, "impact");
  EXPECT_TRUE(r.passed()) << r.table();
  EXPECT_LT(rel(find_row(r, "normal restitution")), 1e-12);
  EXPECT_LT(rel(find_row(r, "rebound velocity of grain 1")), 1e-12);
}

// The obvious translation, fix deform ... xz erate gdot, lags one step: caught.
TEST(CrosscheckWrongInput, EratePutsTheLeesEdwardsImagesOneStepLate) {
  if (!have_lmp()) GTEST_SKIP() << kLmp << " not installed";
  ScratchDir dir;
  const CrosscheckReport r = run(kThroughLeesEdwards, dir, [](LammpsDeck& d) {
    const std::string tilt = "xz variable v_le_tilt v_le_rate";
    const auto at = d.input.find(tilt);
    ASSERT_NE(at, std::string::npos) << "the deck no longer drives the tilt by a variable";
    d.input.replace(at, tilt.size(), "xz erate 0.5");
  });
  const CrosscheckRow& e = find_row(r, "normal restitution");
  EXPECT_EQ(e.verdict, "FAIL");
  EXPECT_GT(e.difference, 1e-6);
  EXPECT_EQ(find_row(r, "max |x_core - x_LAMMPS|").verdict, "FAIL");
}

}  // namespace
}  // namespace demcheck
