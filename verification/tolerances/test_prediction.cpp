// SPDX-License-Identifier: MIT
// The golden tolerances: Student's t quantile against its closed forms, the prediction interval's
// coverage on normal samples, and tolerances.yaml (regen rewrites one size's section, keeps the
// entries marked by_hand and the other size, and a size without a section borrows the ci one).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include <yaml-cpp/yaml.h>

#include "core/verify/golden_tolerances.hpp"
#include "core/verify/prediction.hpp"

using namespace demcheck;
namespace fs = std::filesystem;

TEST(StudentT, QuantileMatchesTheClosedFormsForOneAndTwoDegreesOfFreedom) {
  // nu = 1 is the Cauchy law, t = tan(pi (p - 1/2)); nu = 2 has t = (2p - 1) / sqrt(2 p (1 - p)).
  // The bisection runs until the bracket stops shrinking and Eigen's betainc is good to about
  // 1e-14 relative, so 1e-9 relative leaves room and still catches a wrong law (a z quantile
  // instead of t gives 3.89 for 99.99 at nu = 2, p = 0.99995).
  for (double p : {0.6, 0.975, 0.995, 0.99995}) {
    const double cauchy = std::tan(M_PI * (p - 0.5));
    const double two = (2 * p - 1) / std::sqrt(2 * p * (1 - p));
    EXPECT_NEAR(student_t_quantile(p, 1), cauchy, 1e-9 * cauchy) << p;
    EXPECT_NEAR(student_t_quantile(p, 2), two, 1e-9 * two) << p;
  }
  // nu = 9, p = 0.975: 2.262157162740991 (scipy.stats.t.ppf; 2.262 in every table)
  EXPECT_NEAR(student_t_quantile(0.975, 9), 2.262157162740991, 1e-9);
  EXPECT_EQ(student_t_quantile(0.5, 4), 0.0);
  EXPECT_THROW(student_t_quantile(1.0, 4), std::invalid_argument);
  EXPECT_THROW(student_t_quantile(0.9, 0), std::invalid_argument);
}

TEST(PredictionInterval, ANewNormalSampleFallsOutsideWithProbabilityAlpha) {
  // 40 000 trials of 10 normal samples and one more, alpha = 0.05: 2000 outside expected, binomial
  // sigma sqrt(40000 0.05 0.95) = 43.6; 5 sigma is 218. Dropping sqrt(1 + 1/n) gave 2373 here, a
  // normal quantile instead of t 8.2 % (3260): both fail.
  std::mt19937_64 rng(2026);
  std::normal_distribution<double> normal(3.0, 0.7);
  const int trials = 40000, n = 10;
  const double alpha = 0.05, width_per_sigma = prediction_half_width(n, 1.0, alpha);
  int outside = 0;
  for (int k = 0; k < trials; ++k) {
    double x[n], mean = 0, var = 0;
    for (double& v : x) mean += (v = normal(rng)) / n;
    for (double v : x) var += (v - mean) * (v - mean) / (n - 1);
    if (std::fabs(normal(rng) - mean) > width_per_sigma * std::sqrt(var)) ++outside;
  }
  EXPECT_NEAR(outside, alpha * trials, 5 * std::sqrt(trials * alpha * (1 - alpha)));
  // The mean of k = 3 new samples, the same bound: sqrt(1 + 1/n) in its place would give 0.57 %.
  const double width_of_mean = prediction_half_width(n, 1.0, alpha, 3);
  outside = 0;
  for (int k = 0; k < trials; ++k) {
    double x[n], mean = 0, var = 0;
    for (double& v : x) mean += (v = normal(rng)) / n;
    for (double v : x) var += (v - mean) * (v - mean) / (n - 1);
    const double next = (normal(rng) + normal(rng) + normal(rng)) / 3;
    if (std::fabs(next - mean) > width_of_mean * std::sqrt(var)) ++outside;
  }
  EXPECT_NEAR(outside, alpha * trials, 5 * std::sqrt(trials * alpha * (1 - alpha)));
  EXPECT_THROW(prediction_half_width(1, 1.0, alpha), std::invalid_argument);
  EXPECT_THROW(prediction_half_width(4, 1.0, alpha, 0), std::invalid_argument);
}

TEST(GoldenTolerances, RegenRewritesItsSizeKeepsHandEntriesAndPaperBorrowsCi) {
  const fs::path dir = fs::path(::testing::TempDir()) / "golden_tolerances";
  fs::create_directories(dir);
  std::ofstream(dir / "tolerances.yaml") << "ci:\n  c_mu: {abs: 9, rel: 0, reason: old}\n"
                                            "  mu_mean: {abs: 0.25, rel: 0, reason: set by hand, by_hand: true}\n"
                                            "  gone: {abs: 1, rel: 0, reason: a metric no longer measured}\n"
                                            "  kept: {abs: 3, rel: 0, reason: by hand and not measured, by_hand: true}\n";
  GoldenRegime g;
  g.name = "t";
  g.dir = dir.string();
  g.sizes["ci"] = {"scene.yaml", {11, 12, 13, 14, 15}};
  g.sizes["paper"] = {"scene.yaml", {11}};
  // i_mean is undefined (NaN) in every seed, pe_mean defined in one only
  const std::map<std::string, SeedSpread> stats = {{"c_mu", {0.4, 0.002, 5}},   {"mu_mean", {0.3, 0.001, 5}},
                                                    {"n_valid", {40, 0, 5}},     {"i_mean", {std::nan(""), 0, 0}},
                                                    {"pe_mean", {0.7, 0, 1}}};
  write_tolerances(g, "ci", stats, nullptr);
  write_tolerances(g, "paper", stats, nullptr);  // one seed: no section written
  const std::map<std::string, GoldenTolerance> ci = read_tolerances(g, "ci");
  ASSERT_EQ(ci.size(), 6u);  // "gone" is dropped, being neither measured nor by hand; "kept" stays
  EXPECT_EQ(ci.at("kept").abs, 3.0);
  EXPECT_TRUE(ci.at("kept").by_hand);
  EXPECT_EQ(ci.at("i_mean").abs, 0.0);  // finite in the file: only "both undefined" agrees
  EXPECT_EQ(ci.at("pe_mean").abs, 0.0);  // one seed: its floor (0 for Pe) and 1 %
  EXPECT_EQ(ci.at("pe_mean").rel, 0.01);
  // A metric four of the five seeds define: its reason says so.
  EXPECT_NE(tolerance_from_spread("c_mu", {0.4, 0.002, 4}, g.sizes["ci"].seeds).reason.find("4 of the 5"),
            std::string::npos);
  // t_4(1 - 5e-5) = 15.544101 (scipy.stats.t.ppf), x 0.002 x sqrt(1.2) = 0.034055
  EXPECT_NEAR(ci.at("c_mu").abs, 15.544101 * 0.002 * std::sqrt(1.2), 1e-5);
  EXPECT_EQ(ci.at("c_mu").rel, 0.01);
  EXPECT_EQ(ci.at("mu_mean").abs, 0.25);
  EXPECT_EQ(ci.at("mu_mean").reason, "set by hand");
  EXPECT_EQ(ci.at("n_valid").abs, 2.0);  // the cell floor: the seeds agree exactly
  // The mean of k = 4 checked seeds: the spread part shrinks by sqrt((1/4 + 1/5) / (1 + 1/5)); the
  // cell floor and the hand-set entry stay.
  EXPECT_NEAR(for_mean_of("c_mu", ci.at("c_mu"), 5, 4).abs, ci.at("c_mu").abs * std::sqrt(0.45 / 1.2), 1e-15);
  EXPECT_EQ(for_mean_of("n_valid", ci.at("n_valid"), 5, 4).abs, 2.0);
  EXPECT_EQ(for_mean_of("mu_mean", ci.at("mu_mean"), 5, 4).abs, 0.25);
  EXPECT_EQ(for_mean_of("c_mu", ci.at("c_mu"), 5, 1).abs, ci.at("c_mu").abs);
  bool fell_back = false;
  EXPECT_EQ(read_tolerances(g, "paper", &fell_back).at("c_mu").abs, ci.at("c_mu").abs);
  EXPECT_TRUE(fell_back);
  // Two seeds at paper size do give a section, and the ci one survives it.
  g.sizes["paper"].seeds = {11, 12};
  write_tolerances(g, "paper", {{"c_mu", {0.4, 0.001, 2}}}, nullptr);
  EXPECT_EQ(read_tolerances(g, "ci").at("mu_mean").abs, 0.25);
  EXPECT_GT(read_tolerances(g, "paper", &fell_back).at("c_mu").abs, 1.0);  // t_1 = 6366: two seeds bound little
  EXPECT_FALSE(fell_back);
  // A file in the old flat form is refused with the way out.
  std::ofstream(dir / "tolerances.yaml") << "c_mu: {abs: 9, rel: 0, reason: old}\n";
  try {
    read_tolerances(g, "ci");
    FAIL() << "expected an error";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("golden regen"), std::string::npos) << e.what();
  }
  // and regen does not write over it (which would lose its entries)
  EXPECT_THROW(write_tolerances(g, "ci", stats, nullptr), std::exception);
  std::ifstream in(dir / "tolerances.yaml");
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()),
            "c_mu: {abs: 9, rel: 0, reason: old}\n");
}
