// SPDX-License-Identifier: MIT
// Running and collecting a sweep: members as processes, skipping by provenance, failures kept to
// their member, and the pooled numbers equal to what the members' cells imply.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/analysis/analyze.hpp"
#include "core/report/report_data.hpp"
#include "core/sweep/sweep_collect.hpp"
#include "core/sweep/sweep_run.hpp"
#include "verification/golden/tiny_regime.hpp"

using namespace demcheck;
namespace fs = std::filesystem;

namespace {
// Two members of the tiny pressure-wall shear cell (60 grains, 8 time units: about a second each).
std::string sweep_text(const std::string& scene, const std::string& extra = "") {
  return "sweep: tiny\nscene: " + scene + "\nvary:\n  drive.mean_shear_rate: [0.2, 0.4]\n" + extra +
         "analysis: {from: 3, axes: z, width: 1.0, blocks: 4, resamples: 50}\njobs: 2\n";
}
struct Scratch {
  fs::path root;
  std::string scene;
  explicit Scratch(const std::string& name) : root(fs::path(::testing::TempDir()) / name) {
    fs::remove_all(root);
    scene = test::tiny_regime(root) + "/scene.yaml";
  }
};
}  // namespace

TEST(SweepRun, RunsMembersSkipsThemWhenDoneAndRerunsOnlyWhatChanged) {
  Scratch s("sweep_skip");
  const std::string out = (s.root / "out").string();
  SweepSpec sp = load_sweep_text(sweep_text(s.scene), "tiny.yaml");
  SweepRunOptions o;
  o.out_dir = out;
  std::vector<MemberRun> r = run_sweep(sp, o);
  ASSERT_EQ(r.size(), 2u);
  for (const MemberRun& m : r) {
    EXPECT_EQ(m.status, MemberRun::Status::Done) << m.name << ": " << m.message;
    EXPECT_TRUE(fs::exists(m.trajectory)) << m.name;
    EXPECT_TRUE(fs::exists(m.dir + "/done.json")) << m.name;
    EXPECT_GT(m.steps, 0) << m.name;
  }
  EXPECT_NE(r[0].provenance_hash, r[1].provenance_hash);
  const auto written = fs::last_write_time(r[1].trajectory);

  r = run_sweep(sp, o);
  for (const MemberRun& m : r) EXPECT_EQ(m.status, MemberRun::Status::Skipped) << m.name;
  EXPECT_GT(r[0].steps, 0) << "a skipped member keeps its run's figures";

  // Change one member's scene: only that member runs again.
  sp.members[1].set.emplace_back("time.duration", YAML::Node(6.0));
  r = run_sweep(sp, o);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0].status, MemberRun::Status::Skipped);
  EXPECT_EQ(r[1].status, MemberRun::Status::Done);
  EXPECT_NE(fs::last_write_time(r[1].trajectory), written);
}

TEST(SweepRun, AFailingMemberIsReportedWithItsReasonAndTheOthersFinish) {
  Scratch s("sweep_fail");
  SweepSpec sp = load_sweep_text(sweep_text(s.scene), "tiny.yaml");
  // Launch the second member at 30 times the grains' speed scale: its overlaps pass the limit.
  sp.members[1].set.emplace_back("drive.mean_shear_rate", YAML::Node(300.0));
  SweepRunOptions o;
  o.out_dir = (s.root / "out").string();
  const std::vector<MemberRun> r = run_sweep(sp, o);
  EXPECT_EQ(r[0].status, MemberRun::Status::Done) << r[0].message;
  EXPECT_EQ(r[1].status, MemberRun::Status::Failed);
  EXPECT_NE(r[1].message.find("run stopped"), std::string::npos) << r[1].message;
  EXPECT_FALSE(fs::exists(r[1].dir + "/done.json")) << "a failed member is not done";
  const nlohmann::json j = collect_sweep(sp, r, o.out_dir, nullptr);
  EXPECT_EQ(j["pooled"]["members_analysed"], 1);
  EXPECT_EQ(j["members"][1]["status"], "failed");
}

TEST(SweepCollect, PooledCmuIsTheFitOverEveryMembersClosedCells) {
  Scratch s("sweep_collect");
  const SweepSpec sp = load_sweep_text(sweep_text(s.scene), "tiny.yaml");
  SweepRunOptions o;
  o.out_dir = (s.root / "out").string();
  const std::vector<MemberRun> r = run_sweep(sp, o);
  const nlohmann::json j = collect_sweep(sp, r, o.out_dir, nullptr);
  ASSERT_TRUE(fs::exists(o.out_dir + "/sweep.json"));
  // Recompute from the members' own analyses: c_mu = sum(mu sqrt Pe) / sum(Pe) over all closed cells.
  double s_mu = 0, s_pe = 0;
  std::size_t n = 0, points = 0;
  for (std::size_t m = 0; m < r.size(); ++m) {
    AnalyzeOptions a = sp.members[m].analysis;
    a.inputs = {{r[m].trajectory, ""}};
    const AnalyzeResult res = analyze(a);
    const CmuSums cs = cmu_sums(res.rheology);
    s_mu += cs.s_mu, s_pe += cs.s_pe, n += cs.n;
    points += res.rheology.count_valid();
    EXPECT_DOUBLE_EQ(j["members"][m]["c_mu"].get<double>(), res.fit.c_mu);
    EXPECT_TRUE(fs::exists(r[m].dir + "/summary.json"));
    EXPECT_TRUE(fs::exists(r[m].dir + "/fields.h5"));
  }
  ASSERT_GT(n, 0u);
  const nlohmann::json& p = j["pooled"];
  EXPECT_NEAR(p["c_mu"].get<double>(), s_mu / s_pe, 1e-12);
  EXPECT_EQ(p["n_closed"].get<std::size_t>(), n);
  EXPECT_EQ(j["points"]["mu"].size(), points) << "every valid cell of every member is a point";
  // The joint-block bootstrap interval brackets the pooled estimate.
  ASSERT_TRUE(p["c_mu_ci95"][0].is_number());
  EXPECT_LE(p["c_mu_ci95"][0].get<double>(), p["c_mu_ci95"][1].get<double>());
  EXPECT_TRUE(j["members"][0]["mu_bulk_stderr"].is_number());
  EXPECT_EQ(j["members"][0]["seed"], 5);
}

TEST(SweepCollect, MuOfIFitIsExactOnALineAndGivesTheTextbookStandardError) {
  const MuIFit exact = fit_mu_of_i({0.01, 0.05, 0.1, 0.2}, {0.28, 0.32, 0.37, 0.47});
  EXPECT_NEAR(exact.mu_s, 0.27, 1e-12);
  EXPECT_NEAR(exact.slope, 1.0, 1e-12);
  EXPECT_NEAR(exact.mu_s_stderr, 0.0, 1e-12);
  // y = x + residuals +-d at x = 1, 2, 3, 4 (pattern +, -, -, +, orthogonal to 1 and x): the fit is
  // the line itself, s^2 = 4 d^2 / 2, se(intercept) = s sqrt(1/4 + xbar^2 / Sxx) = s sqrt(1/4 + 6.25 / 5).
  const double d = 0.01;
  const MuIFit noisy = fit_mu_of_i({1, 2, 3, 4}, {1 + d, 2 - d, 3 - d, 4 + d});
  EXPECT_NEAR(noisy.mu_s, 0.0, 1e-12);
  EXPECT_NEAR(noisy.slope, 1.0, 1e-12);
  EXPECT_NEAR(noisy.mu_s_stderr, std::sqrt(2 * d * d) * std::sqrt(0.25 + 6.25 / 5), 1e-12);
  EXPECT_TRUE(std::isnan(fit_mu_of_i({0.1}, {0.3}).mu_s)) << "one member: no line";
  EXPECT_TRUE(std::isnan(fit_mu_of_i({0.1, 0.11, 0.12}, {0.3, 0.4, 0.5}).mu_s)) << "members at one I: no intercept";
}

TEST(ReportData, BulkWorkPrecisionFindsTheOrderOfAResolvedErrorAndRefusesNoise) {
  // Synthetic dt sweep: mu = 0.36 at the reference dt/t_c = 0.01 and 0.36 + 2 dt^2 at the others,
  // with a tiny stderr: the errors are 2 dt^2, order 2 exactly.
  nlohmann::json sw = {{"sweep", "dt"}, {"members", nlohmann::json::array()}};
  for (double dt : {0.05, 0.01, 0.1, 0.02})  // any order: sorted by dt
    sw["members"].push_back({{"dt_over_tc", dt}, {"mu_bulk", dt == 0.01 ? 0.36 : 0.36 + 2 * dt * dt}, {"mu_bulk_stderr", 1e-7},
                             {"run_wall_seconds", 1 / dt}, {"particle_steps_per_second", 1e7}});
  nlohmann::json b = bulk_work_precision_block(sw);
  EXPECT_DOUBLE_EQ(b["reference_dt_over_tc"].get<double>(), 0.01);
  ASSERT_TRUE(b["order"].is_number()) << b.dump();
  EXPECT_NEAR(b["order"].get<double>(), 2.0, 1e-9);
  EXPECT_NEAR(b["points"][3]["error"].get<double>(), 2 * 0.01, 1e-12);
  // The same differences inside a stderr of 0.05: no order.
  for (auto& m : sw["members"]) m["mu_bulk_stderr"] = 0.05;
  b = bulk_work_precision_block(sw);
  EXPECT_TRUE(b["order"].is_null());
  EXPECT_NE(b["note"].get<std::string>().find("sampling noise"), std::string::npos) << b.dump();
  // Resolved differences that shrink as dt grows are no time-step error: no order.
  for (auto& m : sw["members"]) {
    const double dt = m["dt_over_tc"].get<double>();
    m["mu_bulk"] = dt == 0.01 ? 0.36 : 0.36 + 1e-3 / dt;
    m["mu_bulk_stderr"] = 1e-7;
  }
  b = bulk_work_precision_block(sw);
  EXPECT_TRUE(b["order"].is_null()) << b.dump();
  EXPECT_NE(b["note"].get<std::string>().find("do not grow"), std::string::npos) << b.dump();
}
