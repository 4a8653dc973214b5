// SPDX-License-Identifier: MIT
// Binning, c_mu fits with the time-block bootstrap, and collapse scatters (core/analysis/binning.hpp,
// fits.hpp) on synthetic data with closed-form answers. Yield metrics and JSON: test_yield.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/analysis/fits.hpp"
#include "verification/analysis/synthetic_rheology.hpp"

using namespace demcheck;
using test::Point;

TEST(FitsBinning, LinearBinsCountsMeansAndSampleStddev) {
  std::vector<double> x, y;
  for (int i = 0; i < 10; ++i) {
    x.push_back(i);
    y.push_back(2.0 * i);
  }
  BinOptions o;
  o.nbins = 5;
  o.spacing = BinSpacing::linear;
  o.lo = 0;
  o.hi = 10;
  const std::vector<Bin> b = bin_by(x, y, {}, o);
  ASSERT_EQ(b.size(), 5u);
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(b[i].lo, 2.0 * i);
    EXPECT_EQ(b[i].count, 2u);
    EXPECT_DOUBLE_EQ(b[i].x_mean, 2 * i + 0.5);
    EXPECT_DOUBLE_EQ(b[i].mean, 4 * i + 1.0);
    EXPECT_DOUBLE_EQ(b[i].stddev, std::sqrt(2.0));  // values 4i, 4i+2: sample std = sqrt(2)
  }
}

// Automatic log limits over the x > 0 points; x <= 0, masked and non-finite points are dropped; x at
// the top edge lands in the last bin; empty bins are kept with count 0 and NaN statistics.
TEST(FitsBinning, LogBinsDropNonPositiveMaskedNonFiniteAndKeepEmpty) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<double> x = {-1, 0, 0.01, 0.011, 1.0, 5.0, 3.0, nan, 2.0};
  const std::vector<double> y = {9, 9, 1, 3, 2, 9, 9, 9, nan};
  const std::vector<bool> mask = {true, true, true, true, true, false, true, true, true};
  BinOptions o;
  o.nbins = 4;
  o.spacing = BinSpacing::log;
  const std::vector<Bin> b = bin_by(x, y, mask, o);  // limits 0.01 .. 3: the unmasked, finite x > 0
  ASSERT_EQ(b.size(), 4u);
  EXPECT_DOUBLE_EQ(b.front().lo, 0.01);
  EXPECT_DOUBLE_EQ(b.back().hi, 3.0);
  EXPECT_EQ(b[0].count, 2u);  // 0.01, 0.011
  EXPECT_DOUBLE_EQ(b[0].mean, 2.0);
  EXPECT_EQ(b[1].count, 0u);  // 0.042 .. 0.18: empty, kept
  EXPECT_TRUE(std::isnan(b[1].mean) && std::isnan(b[1].x_mean) && std::isnan(b[1].stddev));
  EXPECT_EQ(b[3].count, 2u);  // 1.0 and the top edge 3.0
  EXPECT_TRUE(std::isnan(b[3].stddev) == false);
  const std::vector<double> e = bin_edges(0.01, 3.0, 4, BinSpacing::log);
  EXPECT_NEAR(e[2], std::sqrt(0.03), 1e-15);  // geometric midpoint
  EXPECT_EQ(bin_index(e, 3.0), 3);
  EXPECT_EQ(bin_index(e, 3.0000001), -1);
  EXPECT_EQ(bin_index(e, e[2]), 2);  // an interior edge belongs to the bin above it
}

// c_mu = sum mu sqrt(Pe) / sum Pe on closed points mu = c sqrt(Pe); open points far off the law and
// invalid (rarefied) points must not move it. Tolerance 1e-13: mu is set through a stress tensor,
// a few ulps per point.
TEST(FitsCmu, ExactOnSyntheticClosedPointsIgnoringOpenOnes) {
  const double c = 0.37;
  std::vector<Point> pts;
  for (int i = 0; i < 50; ++i) {
    const double pe = 0.49 + 0.1 * i;
    pts.push_back({pe, c * std::sqrt(pe), 0.0});
  }
  for (int i = 0; i < 30; ++i) pts.push_back({0.01 + 0.01 * i, 0.45, 0.1});         // open, off the law
  for (int i = 0; i < 10; ++i) pts.push_back({2.0, 0.9, 0.0, /*phi=*/0.05});        // rarefied
  const LocalRheology r = test::synthetic(pts);
  const CmuFit f = fit_c_mu(r);
  EXPECT_EQ(f.n_closed, 50u);
  EXPECT_EQ(f.n_valid, 80u);
  EXPECT_NEAR(f.c_mu, c, 1e-13);
  EXPECT_LT(f.scatter_rms, 1e-13);
  EXPECT_TRUE(std::isnan(f.ci_lo) && std::isnan(f.ci_hi));
  EXPECT_FALSE(f.ci_note.empty());
}

// Two closed points (Pe, mu) = (1, 0.5), (4, 0.6): c = (0.5 + 1.2)/5 = 0.34, residuals 0.16 and -0.08,
// rms = sqrt(0.016), relative to mean mu 0.55. Tolerance 1e-14: O(1) round-off.
TEST(FitsCmu, ClosedFormOnTwoPoints) {
  const CmuFit f = fit_c_mu(test::synthetic({{1.0, 0.5, 0}, {4.0, 0.6, 0}}));
  EXPECT_NEAR(f.c_mu, 0.34, 1e-14);
  EXPECT_NEAR(f.scatter_rms, std::sqrt(0.016), 1e-14);
  EXPECT_NEAR(f.scatter_rel, std::sqrt(0.016) / 0.55, 1e-14);
}

TEST(FitsBootstrap, FewerThanTwoBlocksGiveNaNWithReason) {
  const LocalRheology r = test::synthetic({{1.0, 0.5, 0}, {4.0, 0.6, 0}});
  const CmuFit f = fit_c_mu(std::vector<LocalRheology>{r});
  EXPECT_NEAR(f.c_mu, 0.34, 1e-14);
  EXPECT_TRUE(std::isnan(f.ci_lo) && std::isnan(f.ci_hi));
  EXPECT_NE(f.ci_note.find("fewer than 2"), std::string::npos);
  const CmuFit none = fit_c_mu(std::vector<LocalRheology>{test::synthetic({{0.1, 0.5, 0}})});
  EXPECT_TRUE(std::isnan(none.c_mu));
  EXPECT_EQ(none.ci_note, "no closed points");
}

// bootstrap_index: in range, uniform (each of 7 values within 5 sigma of 10000 in 70000 draws), a
// pure function of the raw draws (n = 8 divides 2^64: no rejection, r mod 8).
TEST(FitsBootstrap, IndexFromRawDrawsIsUniformAndReproducible) {
  std::mt19937_64 a(1);
  std::vector<int> hist(7, 0);
  for (int i = 0; i < 70000; ++i) {
    const std::uint64_t k = bootstrap_index(a, 7);
    ASSERT_LT(k, 7u);
    ++hist[k];
  }
  const double sd = std::sqrt(70000 * (1.0 / 7) * (6.0 / 7));
  for (int h : hist) EXPECT_LT(std::abs(h - 10000), 5 * sd);
  std::mt19937_64 c(9), d(9);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(bootstrap_index(c, 8), d() % 8);
  EXPECT_EQ(percentile({3, 1, 2, 4}, 0.5), 2.5);  // type 7: h = 1.5
  EXPECT_EQ(percentile({3, 1, 2, 4}, 1.0), 4);
  EXPECT_TRUE(std::isnan(percentile({}, 0.5)));
}

// Blocks of N closed points, Pe_k on a fixed grid, mu_k = c sqrt(Pe_k) + sigma g (g standard normal).
// The fit is linear in the noise: var(c_hat) = sigma^2 / sum_all Pe, so the 95 % interval is
// w = 2 * 1.96 sigma / sqrt(n_blocks * sum_block Pe) ~ 1/sqrt(n_blocks). Checks: the interval holds c;
// its width is w within 30 % (the width estimated from nb blocks scatters by ~1/sqrt(2 nb) = 9 % at
// 64 blocks, plus ~3 % Monte-Carlo error of B = 1000 percentiles); 64 -> 256 blocks halves it within 30 %.
TEST(FitsBootstrap, IntervalContainsTruthAndShrinksLikeInverseSqrtBlocks) {
  const double c = 0.4, sigma = 0.02;
  const int N = 50;
  std::mt19937_64 rng(2019);
  double sum_pe_block = 0;
  for (int k = 0; k < N; ++k) sum_pe_block += 0.5 + 3.5 * k / (N - 1.0);
  auto make_blocks = [&](int nb) {
    std::vector<LocalRheology> blocks;
    for (int b = 0; b < nb; ++b) {
      std::vector<Point> pts;
      for (int k = 0; k < N; ++k) {
        const double pe = 0.5 + 3.5 * k / (N - 1.0);
        pts.push_back({pe, c * std::sqrt(pe) + sigma * test::gaussian(rng), 0});
      }
      blocks.push_back(test::synthetic(pts));
    }
    return blocks;
  };
  double width[2];
  const int nbs[2] = {64, 256};
  for (int i = 0; i < 2; ++i) {
    const CmuFit f = fit_c_mu(make_blocks(nbs[i]));
    ASSERT_TRUE(f.ci_note.empty()) << f.ci_note;
    EXPECT_EQ(f.n_resamples_used, 1000u);
    EXPECT_LT(f.ci_lo, c) << nbs[i];
    EXPECT_GT(f.ci_hi, c) << nbs[i];
    EXPECT_LT(f.ci_lo, f.c_mu);
    EXPECT_GT(f.ci_hi, f.c_mu);
    width[i] = f.ci_hi - f.ci_lo;
    const double expected = 2 * 1.959964 * sigma / std::sqrt(nbs[i] * sum_pe_block);
    EXPECT_NEAR(width[i] / expected, 1.0, 0.30) << nbs[i] << " blocks: " << width[i] << " vs " << expected;
    EXPECT_NEAR(f.scatter_rms, sigma, 0.1 * sigma);  // rms residual estimates sigma (N nb >= 3200 points)
  }
  EXPECT_NEAR(width[0] / width[1], 2.0, 0.6);
}

// Same seed, same interval; another seed, another interval; pooled c_mu equals the concatenated fit.
TEST(FitsBootstrap, SeededAndPooled) {
  std::mt19937_64 rng(7);
  std::vector<LocalRheology> blocks;
  for (int b = 0; b < 8; ++b) {
    std::vector<Point> pts;
    for (int k = 0; k < 20; ++k) pts.push_back({0.5 + 0.1 * k, 0.3 * std::sqrt(0.5 + 0.1 * k) + 0.03 * test::gaussian(rng), 0});
    blocks.push_back(test::synthetic(pts));
  }
  const CmuFit a = fit_c_mu(blocks), b = fit_c_mu(blocks);
  EXPECT_EQ(a.ci_lo, b.ci_lo);
  EXPECT_EQ(a.ci_hi, b.ci_hi);
  BootstrapOptions other;
  other.seed = 1;
  EXPECT_NE(fit_c_mu(blocks, other).ci_lo, a.ci_lo);
  EXPECT_NEAR(fit_c_mu(concatenate(blocks)).c_mu, a.c_mu, 1e-14);  // same sums, other order
}

// Bin-mean fit: bins on the law give c exactly; bins outside [pe_min, pe_max] or under min_count are
// ignored. Tolerance 1e-14: O(1) round-off.
TEST(FitsCmu, BinnedFitRestrictedToGivenBins) {
  auto bin = [](double x, double m, std::size_t n) {
    Bin b;
    b.x_mean = x;
    b.mean = m;
    b.count = n;
    return b;
  };
  const std::vector<Bin> bins = {bin(0.1, 0.3, 50), bin(1.0, 0.5, 50), bin(4.0, 1.0, 50), bin(9.0, 1.5, 50),
                                 bin(16.0, 9.0, 2), bin(100.0, 0.1, 50), Bin{}};
  const BinnedCmuFit f = fit_c_mu_bins(bins, 0.49, 50.0, 10);
  EXPECT_EQ(f.n_bins, 3u);
  EXPECT_NEAR(f.c_mu, 0.5, 1e-14);
  EXPECT_LT(f.scatter_rms, 1e-14);
  EXPECT_GT(fit_c_mu_bins(bins, 0.0, 1000.0, 1).scatter_rms, 0.1);  // unrestricted: off-law bins count
}

// Collapse scatter. Perfect: two simulations on y = 0.4 sqrt(x), x log-uniform over 2 decades, 20 log
// bins (ratio q = 10^0.1): within a bin ln y is uniform over ln(q)/2, so within = ln(q)/(2 sqrt 12) =
// 0.0332 (tolerance 15 %: finite samples and the CV-vs-ln approximation); between = sampling noise of
// bin means only (< 0.01). Two curves y and 2y on the same x: between = |m1-m2|/(sqrt2 mbar) =
// 1/(1.5 sqrt2) exactly in every bin (1e-12: round-off), within ~ 1/3 (> 0.3).
TEST(FitsCollapse, SmallForPerfectCollapseLargeForTwoCurves) {
  std::mt19937_64 rng(11);
  auto series = [&](double scale) {
    Series s;
    for (int i = 0; i < 4000; ++i) {
      const double x = std::pow(10.0, -2.0 + 2.0 * test::uniform(rng));
      s.x.push_back(x);
      s.y.push_back(scale * 0.4 * std::sqrt(x));
    }
    return s;
  };
  CollapseOptions o;
  o.nbins = 20;
  const Series a = series(1), b = series(1);
  const Collapse perfect = collapse_scatter({a, b}, BinSpacing::log, o);
  const double q_width = std::log(std::pow(10.0, 0.1)) / (2 * std::sqrt(12.0));
  EXPECT_NEAR(perfect.within / q_width, 1.0, 0.15) << perfect.within;
  EXPECT_LT(perfect.between, 0.01);
  EXPECT_EQ(perfect.n_points, 8000u);

  Series twice = a;
  for (double& v : twice.y) v *= 2;
  const Collapse two = collapse_scatter({a, twice}, BinSpacing::log, o);
  EXPECT_NEAR(two.between, 1.0 / (1.5 * std::sqrt(2.0)), 1e-12);
  EXPECT_GT(two.within, 0.3);
  EXPECT_GT(two.within, 5 * perfect.within);
  EXPECT_TRUE(std::isnan(collapse_scatter({a}, BinSpacing::log, o).between));  // one simulation
}

// collapse_metrics wiring: two simulations on the same mu = c sqrt(Pe) law but pressures 1 and 4, so
// I differs by 2 at equal Pe: mu collapses against sqrt(Pe) (between < 0.01) but not against I
// (between ~ (sqrt2 - 1)/((1 + sqrt2)/sqrt2) = 0.24, asserted > 0.15); dry: I_nu has no x > 0 points.
TEST(FitsCollapse, MetricsSeparatePecletFromInertialNumber) {
  std::vector<LocalRheology> sims;
  for (double p : {1.0, 4.0}) {
    std::vector<Point> pts;
    for (int i = 0; i < 2000; ++i) {
      const double pe = std::pow(10.0, -0.3 + 1.0 * i / 1999.0);  // all closed
      pts.push_back({pe, 0.3 * std::sqrt(pe), 0, 0.5, p});
    }
    sims.push_back(test::synthetic(pts));
  }
  const CollapseMetrics cm = collapse_metrics(sims);
  EXPECT_EQ(cm.simulations, 2u);
  EXPECT_LT(cm.mu_vs_sqrt_pe.between, 0.01);
  EXPECT_GT(cm.mu_vs_i.between, 0.15);
  EXPECT_GT(cm.mu_vs_k.between, 0.15);
  EXPECT_TRUE(std::isnan(cm.mu_vs_i_nu.within));
  EXPECT_EQ(cm.mu_vs_i_nu.n_points, 0u);
}

TEST(FitsSteadiness, CorrelatedFramesCountAsFewerSamples) {
  // 200 series of 2000 frames of an AR(1) process x_k = a x_{k-1} + e_k, a = 0.8, with no drift:
  // the statistical inefficiency is g = (1 + a)/(1 - a) = 9 frames per independent sample.
  // Counted (`correlated`), the drift over its standard error is a standard normal; taken as
  // independent frames it is sqrt(9) = 3 times wider, and 50 % of steady series would pass 2 sigma.
  std::mt19937_64 rng(11);
  std::normal_distribution<double> noise(0.0, 1.0);
  const auto series = [&](double a) {
    std::vector<double> x(2000);
    double v = noise(rng) / std::sqrt(1 - a * a);  // start in the stationary state
    for (double& xi : x) xi = v = a * v + noise(rng);
    return x;
  };
  double g = 0, z2 = 0, z2_iid = 0, g_white = 0;
  const int runs = 200;
  for (int r = 0; r < runs; ++r) {
    const std::vector<double> x = series(0.8);
    const HalvesDrift c = compare_halves(x, true), i = compare_halves(x);
    EXPECT_NEAR(c.drift(), i.drift(), 1e-15);
    g += c.inefficiency / runs;
    z2 += std::pow(c.drift() / c.se, 2) / runs;
    z2_iid += std::pow(i.drift() / i.se, 2) / runs;
    g_white += compare_halves(series(0.0), true).inefficiency / runs;
  }
  // Geyer's estimate of g scatters by about 20 % a series (2 (2 M + 1) / n, M about 20 lags), so
  // 1.4 % over 200 (measured 9.25); 10 % bounds it.
  EXPECT_NEAR(g, 9.0, 0.9);
  // the mean of z^2 over 200 standard normals: 1 within 0.1 (one sigma; measured 1.02), bounded at 0.3
  EXPECT_NEAR(z2, 1.0, 0.3);
  EXPECT_GT(z2_iid, 5.0);  // the can-fail side: measured 9.2
  // white noise: g = 1, its estimate clamped at 1 and biased up by the positive pairs kept (1.05)
  EXPECT_LT(g_white, 1.2);
}
