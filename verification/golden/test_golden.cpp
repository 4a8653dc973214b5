// SPDX-License-Identifier: MIT
// Golden datasets: every regime under golden/ reruns at CI size within its tolerances, and the
// mechanism catches a changed result (a tampered reference fails the metric it changed).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/analysis/transport.hpp"
#include "core/scene/scene.hpp"
#include "core/sweep/sweep_spec.hpp"
#include "core/verify/golden.hpp"
#include "verification/golden/tiny_regime.hpp"

using namespace demcheck;
namespace fs = std::filesystem;

TEST(Golden, RegenThenCheckPassesAndATamperedReferenceFails) {
  const std::string dir = test::tiny_regime(fs::path(::testing::TempDir()) / "golden_tiny"),
                    work = ::testing::TempDir() + "/golden_tiny_work";
  const GoldenRegime g = load_golden(dir);
  regen_golden(g, "ci", work, nullptr);
  ASSERT_TRUE(fs::exists(dir + "/tolerances.yaml"));
  // the runs' trajectories are gone once analysed (they are 10 a regime, up to 0.7 GB each)
  std::size_t left = 0;
  for (const auto& e : fs::directory_iterator(work)) left += e.path().extension() == ".h5" ? 1 : 0;
  EXPECT_EQ(left, 0u) << "trajectories left in " << work;
  const GoldenCheck ok = check_golden(g, "ci", work, nullptr);
  EXPECT_TRUE(ok.pass());
  ASSERT_FALSE(ok.rows.empty());

  // Shift the reference phi by five of its tolerances: the check must fail on phi_mean alone.
  nlohmann::json ref = nlohmann::json::parse(std::ifstream(dir + "/reference.json"));
  double tol = 0;
  for (const GoldenRow& r : ok.rows)
    if (r.metric == "phi_mean") tol = r.tolerance;
  ASSERT_GT(tol, 0);
  ref["ci"]["metrics"]["phi_mean"]["mean"] = ref["ci"]["metrics"]["phi_mean"]["mean"].get<double>() + 5 * tol;
  std::ofstream(dir + "/reference.json") << ref.dump(2);
  const GoldenCheck bad = check_golden(g, "ci", work, nullptr);
  EXPECT_FALSE(bad.pass());
  for (const GoldenRow& r : bad.rows) EXPECT_EQ(r.pass, r.metric != "phi_mean") << r.metric;
}

// What a check catches: the CI drum with a contact friction of 0.3 instead of 0.5. Over the mean of
// its five checked seeds the angle of repose falls by 2.5 degrees (the tolerance is 1.75: the
// prediction interval of a mean of 5 from the spread of 10, 0.48 degrees), and the packing and Pe
// move with it (measured 2026-12-22: five metrics fail). The same five seeds of the shipped scene pass
// (ShippedRegime.PassesAtCiSize/drum_3d_dry).
TEST(Golden, TheCiDrumWithLessFrictionFailsItsCheck) {
  const fs::path root = fs::path(::testing::TempDir()) / "golden_power";
  fs::remove_all(root);
  fs::create_directories(root);
  fs::copy(fs::path(DEMCHECK_SOURCE_DIR) / "golden" / "drum_3d_dry", root / "drum_3d_dry", fs::copy_options::recursive);
  const fs::path scene = root / "drum_3d_dry" / "scene_ci.yaml";
  std::string text;
  {
    std::ifstream in(scene);
    text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  const std::string from = "friction: 0.5}";
  ASSERT_NE(text.find(from), std::string::npos);
  text.replace(text.find(from), from.size(), "friction: 0.3}");
  std::ofstream(scene) << text;
  const GoldenRegime g = load_golden((root / "drum_3d_dry").string());
  ASSERT_EQ(g.sizes.at("ci").check, 5u);
  const GoldenCheck c = check_golden(g, "ci", (root / "work").string(), nullptr);
  EXPECT_EQ(c.seeds.size(), 5u);
  EXPECT_FALSE(c.pass());
  bool angle = false;
  for (const GoldenRow& r : c.rows)
    if (r.metric == "angle_of_repose") {
      angle = true;
      EXPECT_FALSE(r.pass);
      EXPECT_LT(r.measured, r.reference - r.tolerance);  // shallower, as less friction makes it
    }
  EXPECT_TRUE(angle);  // a drum regime's check has the angle of repose
}

// The shipped regimes, through the command as CI runs it: one test per regime, so that each has
// the suite's timeout to itself and ctest -j runs them side by side (together they take minutes).
std::vector<std::string> shipped_regimes() {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(fs::path(DEMCHECK_SOURCE_DIR) / "golden"))
    if (fs::exists(e.path() / "golden.yaml")) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

class ShippedRegime : public ::testing::TestWithParam<std::string> {};

TEST_P(ShippedRegime, PassesAtCiSize) {
  const std::string name = GetParam(), log_file = ::testing::TempDir() + "/golden_check_" + name + ".log";
  const std::string cmd = std::string(DEMCHECK_BINARY) + " golden check " + name + " --root " + DEMCHECK_SOURCE_DIR +
                          "/golden --work " + ::testing::TempDir() + "/golden_work_" + name + " > " + log_file + " 2>&1";
  const int rc = std::system(cmd.c_str());
  std::ifstream log(log_file);
  const std::string text((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
  EXPECT_EQ(WEXITSTATUS(rc), 0) << text;
  EXPECT_NE(text.find(name + " (ci): PASS"), std::string::npos) << text;
}

INSTANTIATE_TEST_SUITE_P(Golden, ShippedRegime, ::testing::ValuesIn(shipped_regimes()),
                         [](const ::testing::TestParamInfo<std::string>& i) { return i.param; });

// A fluid scene's density ratio s = rho_p / rho_f and Galileo number Ga = sqrt((s - 1) |g| d^3) / nu,
// d the mean diameter of its generated grains.
struct DensityRatioAndGalileo {
  double s = 0, ga = 0;
};
DensityRatioAndGalileo density_ratio_and_galileo(const Scene& sc) {
  const double s = sc.particles.density / sc.fluid->density, d = sc.particles.generate->mean_diameter;
  return {s, std::sqrt((s - 1) * sc.gravity->norm() * d * d * d) / sc.fluid->nu()};
}

TEST(Golden, EachTransportRegimeRunsTheTableIIRegimeItIsNamedFor) {
  // transport_<regime>: s and Ga of its CI scene fall in the Table II regime of its name, spaces and hyphens as
  // underscores. A wrong viscosity or density in a scene (the regime's only inputs) fails here.
  int transport = 0;
  for (const std::string& name : shipped_regimes()) {
    if (name.rfind("transport_", 0) != 0) continue;
    ++transport;
    const Scene sc = load_scene_file(std::string(DEMCHECK_SOURCE_DIR) + "/golden/" + name + "/scene_ci.yaml");
    ASSERT_TRUE(sc.fluid && sc.gravity && sc.particles.generate) << name;
    const auto [s, ga] = density_ratio_and_galileo(sc);
    std::string regime = transport_regime(s, ga);
    std::replace(regime.begin(), regime.end(), ' ', '_');
    std::replace(regime.begin(), regime.end(), '-', '_');
    EXPECT_EQ("transport_" + regime, name) << "s = " << s << ", Ga = " << ga;
  }
  EXPECT_EQ(transport, 5);  // Table II's five transport regimes, one golden dataset each
}

TEST(Golden, EachGravityFlowOfTheSweepIsTheTableS1RowItIsNamedFor) {
  // GaX_aY: Ga and alpha = atan(g_x / -g_z) of the member's scene are
  // X and Y (to the 6 digits the file gives), s = 2000, and alpha lies in Table S1's range for that
  // Ga: from the row's flow threshold up to 60 degrees.
  const std::map<int, double> threshold = {{2, 51}, {5, 48}, {10, 42}, {20, 36}, {50, 33}, {100, 30}};
  const SweepSpec spec = load_sweep_file(std::string(DEMCHECK_SOURCE_DIR) + "/golden/gravity_flow_air/sweep_ga_alpha.yaml");
  std::set<int> rows;
  for (const SweepMember& m : spec.members) {
    const Scene sc = load_scene_text(member_scene_text(spec, m), m.name);
    ASSERT_TRUE(sc.fluid && sc.gravity && sc.particles.generate) << m.name;
    int ga_name = 0, alpha_name = 0;
    ASSERT_EQ(std::sscanf(m.name.c_str(), "Ga%d_a%d", &ga_name, &alpha_name), 2) << m.name;
    const auto [s, ga] = density_ratio_and_galileo(sc);
    const double alpha = std::atan2(sc.gravity->x(), -sc.gravity->z()) * 180 / M_PI;
    EXPECT_NEAR(s, 2000, 1e-9) << m.name;
    EXPECT_NEAR(ga, ga_name, 1e-5 * ga_name) << m.name;
    EXPECT_NEAR(alpha, alpha_name, 1e-4) << m.name;
    EXPECT_NEAR(sc.gravity->norm(), 1.0, 1e-6) << m.name;
    ASSERT_TRUE(threshold.count(ga_name)) << m.name << ": not a Table S1 row";
    EXPECT_GE(alpha, threshold.at(ga_name)) << m.name;
    EXPECT_LE(alpha, 60 + 1e-4) << m.name;
    rows.insert(ga_name);
  }
  EXPECT_EQ(rows.size(), threshold.size());  // every gravity-flow row of Table S1
}

TEST(Golden, EveryFolderUnderGoldenIsARegime) {
  // the tests above are made from the folders holding a golden.yaml: a regime folder without one
  // would be skipped unseen
  for (const auto& e : fs::directory_iterator(fs::path(DEMCHECK_SOURCE_DIR) / "golden"))
    if (e.is_directory()) {
      EXPECT_TRUE(fs::exists(e.path() / "golden.yaml")) << e.path();
    }
  EXPECT_GE(shipped_regimes().size(), 11u);  // the eleven shipped on 2026-12-21
}
