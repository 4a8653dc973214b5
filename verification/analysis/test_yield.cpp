// SPDX-License-Identifier: MIT
// Yield-transition metrics and the JSON summary (core/analysis/fits.hpp) on synthetic curves with
// closed-form transitions; every key written must be documented in docs/summary_keys.md.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "core/analysis/fits.hpp"
#include "verification/analysis/synthetic_rheology.hpp"

using namespace demcheck;
using test::Point;

namespace {
// mu(Pe) = max(mu_s, c sqrt(Pe)), Pe log-spaced over [1e-3, 10], M = 0: the law is left below
// Pe_c = (mu_s/c)^2. Optionally `high_m` extra points per Pe at M = 1 >= 0.7 that stay on the law
// (as closed points do at low Pe in saltation, Fig. 3a), and a cap mu = c sqrt(pe_cap) above pe_cap
// (high-Pe deviations, e.g. rarefied flow).
LocalRheology plateau_curve(double mu_s, double c, int high_m = 0, double pe_cap = 1e300) {
  std::vector<Point> pts;
  for (int i = 0; i <= 4000; ++i) {
    const double pe = std::pow(10.0, -3.0 + 4.0 * i / 4000.0), law = c * std::sqrt(std::min(pe, pe_cap));
    pts.push_back({pe, std::max(mu_s, law), 0.0});
    for (int j = 0; j < high_m; ++j) pts.push_back({pe, law, 1.0});
  }
  return test::synthetic(pts);
}
}  // namespace

// mu_s_star: the two lowest log-Pe bins (ratio q = 10^0.2) lie far below Pe_c, all on the plateau, so
// mu_s_star = mu_s (1e-14: mu set through a stress tensor). pe_leave: a bin entirely below Pe_c/1.1^2
// is > 10 % off the law, a bin entirely above Pe_c is on it, so the upper edge of the highest off-law
// bin lies in (Pe_c / (1.21 q), Pe_c q): one bin either side of the exact transition. Both must hold
// with 9 on-law M >= 0.7 points per Pe mixed in (they are not part of the low-M population; mixed in,
// they would halve mu_s_star's excess and push pe_leave down to ~Pe_c/4), and with the top Pe bins off
// the law (leading off-law bins are skipped).
// c = 0.25 keeps mu = c sqrt(Pe) below 1 up to Pe = 10: a Mohr-Coulomb mu >= 1 means a tensile
// principal stress, and such cells are not valid.
TEST(FitsYield, MuSStarAndPeLeaveOnPlateauCurve) {
  const double mu_s = 0.3, c = 0.25, pe_c = (mu_s / c) * (mu_s / c), q = std::pow(10.0, 0.2);
  for (int high_m : {0, 9})
    for (double cap : {1e300, 4.0}) {
      const YieldMetrics y = yield_metrics(plateau_curve(mu_s, c, high_m, cap), c);
      EXPECT_NEAR(y.mu_s_star, mu_s, 1e-14) << high_m << " " << cap;
      EXPECT_LT(y.mu_s_star_stddev, 1e-14);
      EXPECT_NEAR(y.mu_s_star_pe_max, 1e-3 * q * q, 1e-12);
      EXPECT_NEAR(double(y.mu_s_star_count), 400, 2);  // 4000 points per 4 decades, 2 bins of 0.2 decade
      EXPECT_GT(y.pe_leave, pe_c / (1.21 * q)) << high_m << " " << cap;
      EXPECT_LT(y.pe_leave, pe_c * q) << high_m << " " << cap;
      if (high_m == 0) {
        EXPECT_TRUE(std::isnan(y.m_leave));  // M = 0 everywhere: no log-M bin
      }
    }
}

// The law everywhere: no bin leaves it, pe_leave is NaN with a note; and a curve whose plateau is
// 3 % above the law is within the 10 % tolerance, so it does not leave the law either.
TEST(FitsYield, NoTransitionGivesNaN) {
  const YieldMetrics y = yield_metrics(plateau_curve(0.0, 0.4), 0.4);
  EXPECT_TRUE(std::isnan(y.pe_leave));
  bool noted = false;
  for (const auto& n : y.notes) noted = noted || n.find("pe_leave: on the law") != std::string::npos;
  EXPECT_TRUE(noted);
  const YieldMetrics small = yield_metrics(plateau_curve(0.4 * std::sqrt(1e-3) * 1.03, 0.4), 0.4);
  EXPECT_TRUE(std::isnan(small.pe_leave));
}

// m_leave: low-Pe points (Pe < 0.49) on a grid of M in [0.1, 5] (20 log bins, q = 50^0.05) with
// mu = c sqrt(Pe) max(1, M_c/M), M_c = 0.5: bins entirely below M_c/1.1 are > 10 % off, bins above
// M_c are on the law, so m_leave lies in (M_c/(1.1 q), M_c q). On-law points at Pe in [1, 4] (closed,
// not in the low-Pe population) are mixed in at every M; counted, they would dilute the deviation
// and push m_leave below M_c/1.8.
TEST(FitsYield, MLeaveOnTemperatureGradientCurve) {
  const double c = 0.3, m_c = 0.5, q = std::pow(50.0, 0.05);
  std::vector<Point> pts;
  for (int i = 0; i < 80; ++i)
    for (int j = 0; j < 50; ++j) {
      const double m = 0.1 * std::pow(50.0, i / 79.0), pe = 0.01 + 0.39 * j / 49.0;
      pts.push_back({pe, c * std::sqrt(pe) * std::max(1.0, m_c / m), m});
      const double pe_hi = 1.0 + 3.0 * j / 49.0;
      for (int r = 0; r < 2; ++r) pts.push_back({pe_hi, c * std::sqrt(pe_hi), m});
    }
  const YieldMetrics y = yield_metrics(test::synthetic(pts), c);
  EXPECT_GT(y.m_leave, m_c / (1.1 * q));
  EXPECT_LT(y.m_leave, m_c * q);
}

// M^-1 against mu/mu_s_star: a plateau group at Pe < 1e-3 fixes mu_s_star = 0.3; a second group has
// mu = 0.3 x, x in [0.5, 2], and 1/M = 5 - 4 |x - 1| peaked at x = 1. With 20 linear bins of width
// 0.075 the peak bin's mean x is within one bin width of 1 and its mean 1/M above 5 - 4 * 0.075.
TEST(FitsYield, InverseMPeaksAtMuSStar) {
  std::vector<Point> pts;
  for (int i = 0; i < 200; ++i) pts.push_back({std::pow(10.0, -4.0 + i / 199.0), 0.3, 0.2});
  for (int j = 0; j < 3000; ++j) {
    const double x = 0.5 + 1.5 * j / 2999.0, pe = std::pow(10.0, -2.0 + 2.0 * ((j * 7919) % 3000) / 2999.0);
    pts.push_back({pe, 0.3 * x, 1.0 / (5.0 - 4.0 * std::abs(x - 1.0))});
  }
  const YieldMetrics y = yield_metrics(test::synthetic(pts), 0.3);
  ASSERT_NEAR(y.mu_s_star, 0.3, 1e-14);
  EXPECT_NEAR(y.inv_m_peak_mu_over_mu_s_star, 1.0, 0.075);
  EXPECT_GT(y.inv_m_peak_value, 5.0 - 4.0 * 0.075);
  EXPECT_LE(y.inv_m_peak_value, 5.0 + 1e-12);
}

// P_xx/P_zz - c_Y over closed points only: 10 closed at 1.03, 10 at 1.01 (mean 1.02 - 0.98 = 0.04,
// sample std 0.01 sqrt(20/19)) and 20 open ones at 1.5 that must not count. P^c = diag(1.2, 0, 0.8),
// P^k chosen for the ratio. Tolerance 1e-12: a few roundings per ratio.
TEST(FitsYield, NormalStressRatioOverClosedPointsOnly) {
  std::vector<Point> pts;
  auto with_ratio = [](double pe, double ratio) {
    Point p{pe, 0.2, 0.0};
    p.kzz = 0.5;
    p.kxx = ratio * 1.3 - 1.2;
    return p;
  };
  for (int i = 0; i < 10; ++i) {
    pts.push_back(with_ratio(1.0, 1.03));
    pts.push_back(with_ratio(1.0, 1.01));
    pts.push_back(with_ratio(0.1, 1.5));
    pts.push_back(with_ratio(0.2, 1.5));
  }
  const YieldMetrics y = yield_metrics(test::synthetic(pts), 0.2);
  EXPECT_EQ(y.pxx_over_pzz_n, 20u);
  EXPECT_NEAR(y.pxx_over_pzz_minus_cY_mean, 0.04, 1e-12);
  EXPECT_NEAR(y.pxx_over_pzz_minus_cY_stddev, 0.01 * std::sqrt(20.0 / 19.0), 1e-12);
  EXPECT_EQ(y.c_Y, 0.98);
}

// The summary writes NaN as null, never "nan"/"inf", and every key it writes is documented in
// docs/summary_keys.md (as `key`), as are the keys of the binned fit and of a Bin.
TEST(FitsJson, NaNIsNullAndEveryKeyIsDocumented) {
  const LocalRheology r = plateau_curve(0.3, 0.4);
  const CmuFit fit = fit_c_mu(r);
  const YieldMetrics y = yield_metrics(r, fit.c_mu);
  const CollapseMetrics cm = collapse_metrics({r});
  const nlohmann::json j = rheology_summary(fit, y, cm);
  EXPECT_TRUE(j.at("c_mu").is_number());
  EXPECT_TRUE(j.at("c_mu_ci95").is_array() && j.at("c_mu_ci95")[0].is_null() && j.at("c_mu_ci95")[1].is_null());
  EXPECT_TRUE(j.at("m_leave").is_null());
  EXPECT_TRUE(j.at("collapse_between_mu_vs_sqrt_pe").is_null());  // one simulation
  EXPECT_TRUE(j.at("mu_s_star").is_number());
  const std::string text = j.dump();
  EXPECT_EQ(text.find("nan"), std::string::npos);
  EXPECT_EQ(text.find("inf"), std::string::npos);

  std::ifstream in(std::string(DEMCHECK_SOURCE_DIR) + "/docs/summary_keys.md");
  ASSERT_TRUE(in) << "docs/summary_keys.md missing";
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string doc = ss.str();
  nlohmann::json all = j;
  all.update(nlohmann::json(fit_c_mu_bins({})));
  const nlohmann::json bin = Bin{};
  for (const auto& [k, v] : bin.items()) all["bin." + k] = v;
  for (const auto& [k, v] : all.items()) {
    const std::string key = k.rfind("bin.", 0) == 0 ? k.substr(4) : k;
    EXPECT_NE(doc.find("`" + key + "`"), std::string::npos) << "undocumented key " << key;
  }
}
