// SPDX-License-Identifier: MIT
// The translation table, row by row (no LAMMPS needed): coefficients from the scene's keys,
// refusals naming the key, the 2D reflection, Lees-Edwards, walls, the data file.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include <fmt/format.h>

#include "core/lammps/run_lammps.hpp"
#include "core/lammps/translate.hpp"
#include "core/model/damping.hpp"
#include "core/scene/build.hpp"
#include "verification/lammps/lammps_test_util.hpp"

namespace demcheck {
namespace {

using namespace testing_lammps;

bool has(const std::string& text, const std::string& what) { return text.find(what) != std::string::npos; }
// The same with runs of blanks collapsed (the docs align their commands).
std::string squeeze(const std::string& t) {
  std::string out;
  for (char c : t)
    if (c != ' ' || out.empty() || out.back() != ' ') out += c;
  return out;
}

// Two spheres (radii r1, r2) and a contact section.
std::string pair_scene(const std::string& contact, double r1 = 0.5, double r2 = 0.5, const std::string& extra = "",
                       const std::string& time = "time: {dt: 1e-4, steps: 10, scheme: lammps}") {
  return "scene: t\ndimension: 3\ndomain: {size: [6, 6, 6], origin: [-3, -3, -3]}\n"
         "particles:\n  density: 1.909859317102744\n  list:\n"
         "    - {position: [-0.6, 0, 0], velocity: [1, 0, 0], radius: " + std::to_string(r1) + "}\n"
         "    - {position: [0.6, 0, 0], velocity: [-1, 0, 0], radius: " + std::to_string(r2) + "}\n"
         "contact:\n" + contact + extra + time + "\n";
}

std::string refused_key(const std::string& yaml, std::string* what = nullptr) {
  try {
    translate_to_lammps(scene(yaml));
  } catch (const TranslateError& e) {
    if (what) *what = e.what();
    return e.key();
  }
  return "(accepted)";
}

TEST(TranslateTable, LinearLawMapsToHookeHistory) {
  const LammpsDeck d = translate_to_lammps(scene(pair_scene(
      "  normal: {law: linear, stiffness: 5000, damping: lammps_gamman, gamman: 25}\n"
      "  tangential: {law: history, friction: 0.3, stiffness_ratio: 0.4, damping_ratio: 0.5, convention: lammps}\n")));
  const LammpsParameters& p = d.params;
  EXPECT_EQ(p.pair_style, "gran/hooke/history");
  EXPECT_EQ(p.kn, 5000.0);
  EXPECT_DOUBLE_EQ(p.kt, 0.4 * 5000.0) << "kt = stiffness_ratio kn";
  EXPECT_EQ(p.gamman, 25.0) << "lammps_gamman maps exactly";
  EXPECT_DOUBLE_EQ(p.gammat, 0.5 * 25.0) << "gammat = damping_ratio gamman";
  EXPECT_DOUBLE_EQ(p.xmu, 0.3);
  EXPECT_EQ(p.dampflag, 1);
  EXPECT_TRUE(d.exact);
  EXPECT_TRUE(d.same_time_scheme);
  EXPECT_TRUE(has(d.input, "pair_style gran/hooke/history 5000 2000 25 12.5 0.29999999999999999 1\n")) << d.input;
  EXPECT_TRUE(has(d.input, "fix integrate free nve/sphere\n"));
  EXPECT_TRUE(has(d.input, "timestep 0.0001\nfix"));
  EXPECT_TRUE(has(d.input, "run 10\n"));
}

TEST(TranslateTable, RestitutionMapsExactlyForOneEffectiveMass) {
  const double e = 0.8, kn = 1e4;
  const LammpsDeck d = translate_to_lammps(scene(pair_scene(
      "  normal: {law: linear, stiffness: 10000, restitution: 0.8}\n"
      "  tangential: {law: history, friction: 0.5, stiffness_ratio: 0.5, convention: lammps}\n")));
  const double m_eff = 0.5;  // two unit masses
  const double zeta = -std::log(e) / std::sqrt(kPi * kPi + std::log(e) * std::log(e));
  EXPECT_TRUE(d.exact);
  EXPECT_NEAR(d.params.gamman, 2.0 * zeta * std::sqrt(kn / m_eff), 1e-12 * d.params.gamman) << "gamman = 2 zeta sqrt(kn/m_eff)";
  EXPECT_NEAR(d.params.gammat, d.params.gamman, 1e-12 * d.params.gamman) << "damping_ratio 1";
  EXPECT_NEAR(d.params.e_pair_min, e, 1e-13);
  EXPECT_NEAR(d.params.e_pair_max, e, 1e-13);
  EXPECT_NEAR(restitution_from_zeta(d.params.gamman / (2.0 * std::sqrt(kn / m_eff))), e, 1e-13);
}

TEST(TranslateTable, RestitutionForTwoUnequalGrainsUsesTheirEffectiveMass) {
  // two grains make one pair: one m_eff, exact even though the masses differ
  const LammpsDeck d = translate_to_lammps(scene(pair_scene("  normal: {law: linear, stiffness: 10000, restitution: 0.5}\n", 0.5, 0.3)));
  const double m1 = 1.0, m2 = 0.3 * 0.3 * 0.3 / 0.125;
  EXPECT_TRUE(d.exact);
  EXPECT_NEAR(d.params.gamman, 2.0 * zeta_from_restitution(0.5) * std::sqrt(1e4 / (m1 * m2 / (m1 + m2))), 1e-10);
  EXPECT_NEAR(d.params.e_pair_min, 0.5, 1e-13);
}

TEST(TranslateTable, RestitutionOverSeveralEffectiveMassesIsRefusedOrApproximated) {
  const std::string yaml = R"(
scene: three
dimension: 3
domain: {size: [6, 6, 6], origin: [-3, -3, -3]}
particles:
  list:
    - {position: [-1.5, 0, 0], radius: 0.5}
    - {position: [0, 0, 0], radius: 0.4}
    - {position: [1.5, 0, 0], radius: 0.3}
contact:
  normal: {law: linear, stiffness: 10000, restitution: 0.5}
time: {dt: 1e-4, steps: 10, scheme: lammps}
)";
  std::string what;
  EXPECT_EQ(refused_key(yaml, &what), "contact.normal.damping");
  EXPECT_TRUE(has(what, "m_eff")) << what;
  EXPECT_TRUE(has(what, "lammps_gamman")) << what;
  TranslateOptions o;
  o.allow_approximate = true;
  const LammpsDeck d = translate_to_lammps(scene(yaml), o);
  EXPECT_FALSE(d.exact);
  ASSERT_FALSE(d.notes.empty());
  EXPECT_TRUE(has(d.notes[0], "approximate")) << d.notes[0];
  EXPECT_TRUE(has(d.notes[0], "LAMMPS gives e = ")) << d.notes[0];
  EXPECT_TRUE(has(d.input, "APPROXIMATE"));
  // the lightest pair is damped least: e spans the target
  EXPECT_LT(d.params.e_pair_min, 0.5);
  EXPECT_GT(d.params.e_pair_max, 0.5);
  // e = 1 needs no dashpot: exact whatever the masses
  std::string elastic = yaml;
  elastic.replace(elastic.find("restitution: 0.5"), 16, "restitution: 1.0");
  EXPECT_EQ(refused_key(elastic), "(accepted)");
}

TEST(TranslateTable, WallDampingUsesTheParticleMass) {
  const LammpsDeck d = translate_to_lammps(scene(R"(
scene: w
dimension: 3
domain: {size: [4, 4, 4], origin: [-2, -2, 0]}
particles:
  density: 2.0
  list: [{position: [0, 0, 0.6], velocity: [0, 0, -1], radius: 0.5}]
contact:
  normal: {law: linear, stiffness: 5000, restitution: 0.7, clip_attractive: true}
walls:
  - {type: plane, normal: [0, 0, 1], point: [0, 0, 0], velocity: [0.25, 0, 0]}
  - {type: plane, normal: [-1, 0, 0], point: [1.5, 0, 0]}
time: {dt: 1e-4, steps: 10, scheme: lammps}
)"));
  const double m = 2.0 * 4.0 / 3.0 * kPi * 0.125;
  EXPECT_TRUE(d.exact);
  EXPECT_NEAR(d.params.gamman_wall, 2.0 * zeta_from_restitution(0.7) * std::sqrt(5000.0 / m), 1e-12 * d.params.gamman_wall);
  EXPECT_NEAR(d.params.e_wall_min, 0.7, 1e-13);
  EXPECT_TRUE(has(d.input, "fix wall0 free wall/gran hooke/history 5000 1428.5714285714287 ")) << d.input;
  EXPECT_TRUE(has(d.input, " 0 0 limit_damping zplane 0 NULL shear x 0.25  # plane0\n")) << d.input;
  EXPECT_TRUE(has(d.input, "xplane NULL 1.5  # plane1\n")) << d.input;
  EXPECT_TRUE(has(d.input, "pair_style gran/hooke/history 5000 1428.5714285714287 ")) << "law none: kt = 2/7 kn";
  EXPECT_TRUE(has(d.input, " limit_damping\npair_coeff")) << "clip_attractive -> limit_damping";
  EXPECT_TRUE(has(d.input, "boundary m m m\n"));
}

TEST(TranslateTable, TangentialConventionAndLaw) {
  const std::string coulomb = "  normal: {law: linear, stiffness: 1000, damping: lammps_gamman, gamman: 5}\n"
                              "  tangential: {law: history, friction: 0.5, convention: coulomb}\n";
  std::string what;
  EXPECT_EQ(refused_key(pair_scene(coulomb), &what), "contact.tangential.convention");
  EXPECT_TRUE(has(what, "sliding rule")) << what;
  // without a tangential dashpot every sliding rule is the same
  EXPECT_EQ(refused_key(pair_scene("  normal: {law: linear, stiffness: 1000, damping: lammps_gamman, gamman: 5}\n"
                                   "  tangential: {law: history, friction: 0.5, damping: none, convention: liggghts}\n")),
            "(accepted)");
  const LammpsDeck none = translate_to_lammps(scene(pair_scene("  normal: {law: linear, stiffness: 7000, damping: none}\n")));
  EXPECT_EQ(none.params.xmu, 0.0);
  EXPECT_DOUBLE_EQ(none.params.kt, 2000.0) << "2/7 kn, any positive value: xmu = 0 zeroes the force";
  EXPECT_EQ(none.params.dampflag, 0);
}

TEST(TranslateTable, HertzWithGammanIsHertzHistoryAndConstantRestitutionIsRefused) {
  const double E = 1e6, nu = 0.3;
  const LammpsDeck d = translate_to_lammps(scene(pair_scene(
      "  normal: {law: hertz, youngs_modulus: 1000000, poisson_ratio: 0.3, damping: lammps_gamman, gamman: 10}\n"
      "  tangential: {law: history, friction: 0.5, convention: lammps}\n")));
  EXPECT_EQ(d.params.pair_style, "gran/hertz/history");
  EXPECT_NEAR(d.params.kn, 4.0 / 3.0 * E / (2.0 * (1.0 - nu * nu)), 1e-9) << "kn = (4/3) Y*";
  EXPECT_NEAR(d.params.kt, 8.0 * E / (4.0 * (2.0 - nu) * (1.0 + nu)), 1e-9) << "kt = 8 G*";
  EXPECT_DOUBLE_EQ(d.params.gammat, 10.0);
  std::string what;
  EXPECT_EQ(refused_key(pair_scene("  normal: {law: hertz, youngs_modulus: 1000000, restitution: 0.9}\n"), &what),
            "contact.normal.damping");
  EXPECT_TRUE(has(what, "coeff_restitution")) << what;
  EXPECT_TRUE(has(what, "tsuji")) << what;
}

TEST(TranslateTable, TimeScheme) {
  const std::string c = "  normal: {law: linear, stiffness: 1000, damping: lammps_gamman, gamman: 5}\n";
  EXPECT_TRUE(translate_to_lammps(scene(pair_scene(c))).same_time_scheme);
  const LammpsDeck cons = translate_to_lammps(scene(pair_scene(c, 0.5, 0.5, "", "time: {dt: 1e-4, steps: 10}")));
  EXPECT_FALSE(cons.same_time_scheme);
  EXPECT_TRUE(cons.exact) << "the mapping is exact; the schemes differ";
  bool noted = false;
  for (const std::string& n : cons.notes) noted = noted || has(n, "first-order");
  EXPECT_TRUE(noted);
  EXPECT_TRUE(translate_to_lammps(scene(pair_scene("  normal: {law: linear, stiffness: 1000, damping: none}\n", 0.5,
                                                   0.5, "", "time: {dt: 1e-4, steps: 10}")))
                  .same_time_scheme)
      << "without a dashpot the consistent scheme is velocity Verlet as in LAMMPS";
}

TEST(TranslateTable, WallsLammpsCannotExpressAreRefusedByKey) {
  const auto wall = [](const std::string& w, const std::string& periodic = "") {
    return "scene: w\ndimension: 3\ndomain: {size: [4, 4, 4], origin: [-2, -2, 0]" + periodic + "}\n"
           "particles:\n  list: [{position: [0, 0, 1], radius: 0.5}]\n"
           "contact:\n  normal: {law: linear, stiffness: 1000, damping: none}\n"
           "walls:\n  - " + w + "\ntime: {dt: 1e-4, steps: 10}\n";
  };
  std::string what;
  EXPECT_EQ(refused_key(wall("{type: plane, normal: [0, 1, 1], point: [0, 0, 0]}"), &what), "walls[0].normal");
  EXPECT_TRUE(has(what, "axis-aligned")) << what;
  EXPECT_EQ(refused_key(wall("{type: plane, normal: [0, 0, 1], point: [0, 0, 0], velocity: [0, 0, 0.1]}"), &what),
            "walls[0].velocity");
  EXPECT_TRUE(has(what, "along its normal")) << what;
  EXPECT_EQ(refused_key(wall("{type: plane, normal: [0, 0, 1], point: [0, 0, 0], velocity: [0.1, 0.1, 0]}")),
            "walls[0].velocity");
  EXPECT_EQ(refused_key(wall("{type: plane, normal: [1, 0, 0], point: [-2, 0, 0]}", ", periodic: [x]"), &what),
            "walls[0].normal");
  EXPECT_TRUE(has(what, "periodic")) << what;
}

// Drums: a turning cylinder and a turning plane become rotating regions under fix wall/gran/region,
// about a unit axis (Region::set_velocity scales the rate by the axis as given), with
// theta = |omega| step dt. Hertz on the concave cylinder is approximate (LAMMPS's wall radius
// -2 R_c), refused unless allowed.
TEST(TranslateTable, DrumWallsAreRotatingRegions) {
  const auto drum = [](const std::string& law) {
    return "scene: d\ndimension: 3\ndomain: {size: [11, 3, 11]}\n"
           "particles:\n  list: [{position: [5.5, 1.5, 2], radius: 0.5}]\n"
           "contact:\n  normal: {law: " + law + ", stiffness: 1000, damping: lammps_gamman, gamman: 5}\n"
           "walls:\n"
           "  - {type: cylinder, name: drum, axis: [0, 1, 0], point: [5.5, 0, 5.5], radius: 5, rotation_rate: 0.25}\n"
           "  - {type: plane, name: cap, normal: [0, -1, 0], point: [5.5, 3, 5.5], rotation_rate: -0.25}\n"
           "time: {dt: 1e-3, steps: 10, scheme: lammps}\n";
  };
  const LammpsDeck d = translate_to_lammps(scene(drum("linear")));
  EXPECT_TRUE(d.exact);
  const std::string in = squeeze(d.input);
  EXPECT_TRUE(has(in, "variable theta0 equal 0.25*step*0.001")) << in;
  EXPECT_TRUE(has(in, "region wall0 cylinder y 5.5 5.5 5 -3 6 side in open 1 open 2 rotate v_theta0 5.5 0 5.5 0 1 0 "
                      "units box")) << in;
  EXPECT_TRUE(has(in, "fix wall0 free wall/gran/region hooke/history")) << in;
  // the cap's normal -y turning at -0.25 about it is omega = +0.25 y: the same unit axis
  EXPECT_TRUE(has(in, "region wall1 plane 5.5 3 5.5 0 -1 0 side in rotate v_theta1 5.5 3 5.5 -0 1 -0 units box")) << in;
  std::string what;
  EXPECT_EQ(refused_key(drum("hertz"), &what), "walls[0].type");
  EXPECT_TRUE(has(what, "-2 R_c")) << what;
  TranslateOptions approx;
  approx.allow_approximate = true;
  const LammpsDeck h = translate_to_lammps(scene(drum("hertz")), approx);
  EXPECT_FALSE(h.exact);
  // sqrt(2 R_c / (2 R_c - R)) = sqrt(10 / 9.5)
  bool noted = false;
  for (const std::string& n : h.notes) noted = noted || has(n, fmt::format("{:.6g}", std::sqrt(10.0 / 9.5)));
  EXPECT_TRUE(noted);
  EXPECT_TRUE(has(h.input, "wall/gran/region hertz/history"));
}

// Physics with no counterpart in LAMMPS's GRANULAR package is refused by its key, never dropped.
TEST(TranslateTable, FluidForcesOverdampedDynamicsAndCompressionAreRefusedByKey) {
  const std::string base = "scene: f\ndimension: 3\ndomain: {size: [6, 6, 6], periodic: [x, y, z], "
                           "lees_edwards: {shear_rate: 0.1}COMPRESS}\n"
                           "particles: {count: 20, diameter: {mean: 1.0}, seed: 1}\n"
                           "contact:\n  normal: {law: linear, stiffness: 1000, damping: lammps_gamman, gamman: 5}\n"
                           "FORCES"
                           "time: {dt: 1e-3, steps: 10SCHEME}\n";
  const auto with = [&](const std::string& compress, const std::string& forces, const std::string& scheme) {
    std::string t = base;
    t.replace(t.find("COMPRESS"), 8, compress);
    t.replace(t.find("FORCES"), 6, forces);
    t.replace(t.find("SCHEME"), 6, scheme);
    return t;
  };
  EXPECT_EQ(refused_key(with("", "", "")), "(accepted)");
  EXPECT_EQ(refused_key(with("", "forces: [{viscous_drag: {viscosity: 0.1}}]\n", "")), "forces.viscous_drag");
  EXPECT_EQ(refused_key(with("", "forces: [{lubrication: {viscosity: 0.01}}]\n", "")), "forces.lubrication");
  EXPECT_EQ(refused_key(with("", "forces: [{fluid: {density: 0.5, viscosity: 0.01}}]\n", "")), "forces.fluid");
  EXPECT_EQ(refused_key(with("", "forces: [{viscous_drag: {viscosity: 10}}]\n", ", scheme: overdamped")),
            "time.scheme");
  std::string what;
  EXPECT_EQ(refused_key(with(", compress: {to: [5, 5, 5], duration: 1}", "", ""), &what), "domain.compress");
  EXPECT_TRUE(has(what, "remap")) << what;
}

const char* kGlued2d = R"(
scene: g
dimension: 2
domain: {size: [12, 14], periodic: [x]}
particles:
  count: 30
  diameter: {mean: 1.0, spread: 0.1}
  seed: 2
contact:
  normal: {law: linear, stiffness: 2000, damping: lammps_gamman, gamman: 10}
walls:
  - {type: glued, side: bottom, thickness: 2.0, velocity: [-0.5, 0.0]}
  - {type: glued, side: top, thickness: 2.0, velocity: [0.5, 0.0]}
forces: [{gravity: [0.1, -1.0]}]
time: {dt: 1e-4, steps: 10, scheme: lammps}
)";

TEST(TranslateTable, TwoDimensionsGluedWallsAndGravity) {
  const Scene sc = scene(kGlued2d);
  const LammpsDeck d = translate_to_lammps(sc);
  EXPECT_TRUE(has(d.input, "dimension 2\n"));
  EXPECT_TRUE(has(d.input, "boundary p m p\n")) << "x periodic, core z -> LAMMPS y, LAMMPS z periodic (2D)";
  EXPECT_TRUE(has(d.input, "fix integrate free nve/sphere disc\n"));
  EXPECT_TRUE(has(d.input, "fix plane all enforce2d\n"));
  EXPECT_TRUE(has(d.input, "exclude group glued glued\n"));
  EXPECT_TRUE(has(d.input, "fix move0 rigid0 move linear -0.5 0 0\n")) << d.input;
  EXPECT_TRUE(has(d.input, "fix move1 rigid1 move linear 0.5 0 0\n"));
  EXPECT_TRUE(has(d.input, "fix freeze glued freeze"));
  EXPECT_TRUE(has(d.input, "fix gravity free gravity 1.004987562112089 vector 0.10000000000000001 -1 0\n")) << d.input;
  // the data file: the built system's particles, y <-> z, ids + 1, glued type 2, exact masses
  const System s = build_system(sc);
  std::istringstream data(d.data.substr(d.data.find("Atoms # sphere")));
  std::string line;
  std::getline(data, line);
  std::getline(data, line);
  for (std::size_t i = 0; i < s.particles.size(); ++i) {
    std::getline(data, line);
    std::istringstream w(line);
    long id;
    int type;
    double diam, rho, x, y, z;
    w >> id >> type >> diam >> rho >> x >> y >> z;
    EXPECT_EQ(id, s.particles.id[i] + 1);
    EXPECT_EQ(type, s.particles.is_free(i) ? 1 : 2);
    EXPECT_EQ(diam, 2 * s.particles.radius[i]);
    EXPECT_EQ(x, s.particles.x[i].x());
    EXPECT_EQ(y, s.particles.x[i].z()) << "core z is LAMMPS y";
    EXPECT_EQ(z, 0.0);
  }
  std::istringstream ms(d.masses);
  std::getline(ms, line);
  std::getline(ms, line);
  EXPECT_EQ(std::stoul(line), s.particles.size());
  for (std::size_t i = 0; i < s.particles.size(); ++i) {
    long id;
    double m;
    ms >> id >> m;
    EXPECT_EQ(m, s.particles.mass[i]) << "masses.txt holds the core's masses bit for bit";
  }
}

TEST(TranslateTable, TwoDimensionalReflectionAndItsInverse) {
  // a disk spinning about the core's +y: v = w x r in both frames after the map
  const Vec3 w(0, 2.0, 0), r(0.3, 0, -0.4);
  const Vec3 v = w.cross(r);
  const Vec3 wl = to_lammps_frame_pseudo(w, 2), rl = to_lammps_frame(r, 2), vl = to_lammps_frame(v, 2);
  EXPECT_EQ(wl, Vec3(0, 0, -2.0)) << "rotation about core +y is rotation about LAMMPS -z";
  EXPECT_TRUE((wl.cross(rl) - vl).norm() < 1e-15);
  Snapshot s;
  s.dimension = 3;
  s.id = {0};
  s.position = {rl};
  s.velocity = {vl};
  s.omega = {wl};
  s.radius = {0.5};
  s.mass = {1};
  s.box.lo = Vec3(0, -2, -0.5);
  s.box.length = Vec3(10, 20, 1);
  s.box.periodic[0] = true;
  s.box.periodic[2] = true;
  s.contacts = {{0, 1, Vec3(1, 2, 0), Vec3(0.1, 0.2, 0), 0.01}};
  lammps_xy_to_xz(s);
  EXPECT_EQ(s.dimension, 2);
  EXPECT_EQ(s.position[0], r);
  EXPECT_EQ(s.velocity[0], v);
  EXPECT_EQ(s.omega[0], w);
  EXPECT_EQ(s.box.lo, Vec3(0, -0.5, -2));
  EXPECT_EQ(s.box.length, Vec3(10, 1, 20));
  EXPECT_TRUE(s.box.periodic[0]);
  EXPECT_FALSE(s.box.periodic[1]) << "LAMMPS's 2D z is periodic only by necessity";
  EXPECT_FALSE(s.box.periodic[2]);
  EXPECT_EQ(s.contacts[0].force, Vec3(1, 0, 2));
  EXPECT_EQ(s.contacts[0].branch, Vec3(0.1, 0, 0.2));
}

TEST(TranslateTable, LeesEdwardsTiltLeadsByOneStep) {
  const std::string le3 = R"(
scene: le
dimension: 3
domain: {size: [6, 6, 6], periodic: [x, y, z], lees_edwards: {shear_rate: 0.5}}
particles: {count: 20, diameter: {mean: 1.0}, seed: 1}
contact: {normal: {law: linear, stiffness: 1000, damping: none}}
time: {dt: 0.001, steps: 10}
)";
  const LammpsDeck d = translate_to_lammps(scene(le3));
  EXPECT_TRUE(has(d.data, "0 0 0 xy xz yz\n")) << "a triclinic box from the start";
  EXPECT_TRUE(has(d.input, "variable le_tilt equal 3*(step+1)*0.001\n")) << d.input;
  EXPECT_TRUE(has(d.input, "fix lees_edwards all deform 1 xz variable v_le_tilt v_le_rate remap v\n"));
  EXPECT_TRUE(has(d.input, "comm_modify vel yes\n"));
  EXPECT_EQ(d.le_velocity, 3.0);
  std::string le2 = R"(
scene: le
dimension: 2
domain: {size: [10, 8], periodic: [x, z], lees_edwards: {shear_rate: 0.5}}
particles: {count: 20, diameter: {mean: 1.0}, seed: 1}
contact: {normal: {law: linear, stiffness: 1000, damping: none}}
time: {dt: 0.001, steps: 10}
)";
  const LammpsDeck d2 = translate_to_lammps(scene(le2));
  EXPECT_TRUE(has(d2.input, "variable le_tilt equal 4*(step+1)*0.001\n")) << "gdot times the core's Lz (LAMMPS Ly)";
  EXPECT_TRUE(has(d2.input, "fix lees_edwards all deform 1 xy variable")) << "2D: gradient along LAMMPS y";
}

TEST(TranslateTable, DumpsAsDocumented) {
  TranslateOptions o;
  o.dump_every = 5;
  o.check_every = 3;
  const LammpsDeck d = translate_to_lammps(scene(pair_scene("  normal: {law: linear, stiffness: 1000, damping: none}\n")), o);
  const std::string doc = slurp(std::string(DEMCHECK_SOURCE_DIR) + "/docs/lammps_dumps.md");
  for (const char* cmd : {"compute pid all property/local patom1 patom2 cutoff radius",
                          "compute pf all pair/local dist fx fy fz p1 p2 p3 cutoff radius",
                          "c_pid[1] c_pid[2] c_pf[1] c_pf[2] c_pf[3] c_pf[4] c_pf[5] c_pf[6] c_pf[7]",
                          "time yes format float %.17g"}) {
    EXPECT_TRUE(has(d.input, cmd)) << cmd;
    EXPECT_TRUE(has(squeeze(doc), cmd)) << cmd;
  }
  EXPECT_TRUE(has(d.input, "dump atoms all custom 5 atoms.dump id type radius mass x y z vx vy vz omegax omegay omegaz\n"));
  EXPECT_TRUE(has(d.input, "dump check all custom 3 check.dump "));
}

TEST(TranslateTable, EveryRowIsInTheDocs) {
  const std::string doc = slurp(std::string(DEMCHECK_SOURCE_DIR) + "/docs/lammps_translation.md");
  ASSERT_FALSE(doc.empty());
  for (const MappingRow& r : lammps_mapping_table()) EXPECT_TRUE(has(doc, r.scene)) << r.scene;
}

TEST(RunLammps, VersionFromTheLog) {
  EXPECT_EQ(lammps_version_from_log("LAMMPS (29 Sep 2021 - Update 2)\nOMP_NUM_THREADS ..."), "29 Sep 2021 - Update 2");
  EXPECT_EQ(lammps_version_from_log("nothing"), "");
}

}  // namespace
}  // namespace demcheck
