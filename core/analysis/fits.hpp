// SPDX-License-Identifier: MIT
// Fits and yield metrics on LocalRheology: c_mu of mu = c_mu sqrt(Pe) with a time-block bootstrap
// interval (physics.md §5.5), the yield-transition metrics of §5.6 and collapse scatters for the
// supplement's failing collapses (Figs. S4-S7). Key names and definitions: docs/summary_keys.md.
#pragma once
#include <cstddef>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/analysis/binning.hpp"
#include "core/analysis/rheology.hpp"

namespace demcheck {

inline constexpr double kFitNaN = std::numeric_limits<double>::quiet_NaN();

struct BootstrapOptions {
  std::size_t resamples = 1000;            // B
  std::uint64_t seed = 48001;              // fixed default (PRL 123, 048001): reruns give the same interval
  double level = 0.95;                     // central interval: percentiles (1-level)/2 and (1+level)/2
};

struct CmuFit {
  double c_mu = kFitNaN;          // sum(mu sqrt Pe) / sum(Pe) over closed points, all blocks pooled
  double scatter_rms = kFitNaN;   // rms of mu - c_mu sqrt(Pe) over those points
  double scatter_rel = kFitNaN;   // scatter_rms / mean(mu) over those points
  std::size_t n_closed = 0;       // closed points used (finite mu and Pe)
  std::size_t n_valid = 0;        // valid points seen (open + closed)
  double ci_lo = kFitNaN, ci_hi = kFitNaN;  // bootstrap percentile interval of c_mu
  double ci_level = 0.95;
  std::size_t n_blocks = 0, n_resamples = 0, n_resamples_used = 0;
  std::uint64_t seed = 0;
  std::string ci_note;            // why ci_lo/ci_hi are NaN; empty when they were computed
  double bootstrap_bias = kFitNaN;  // mean of the resampled c_mu minus c_mu (set by `analyze`)
};

// Least-squares slope through the origin of mu against sqrt(Pe) over closed points; no interval.
// Closed-point sums behind the fit: c_mu = s_mu / s_pe with s_mu = sum mu sqrt(Pe), s_pe = sum Pe
// over the usable closed points (finite mu, Pe >= 0); n of them, n_valid valid points seen.
struct CmuSums {
  double s_mu = 0, s_pe = 0;
  std::size_t n = 0, n_valid = 0;
};
CmuSums cmu_sums(const LocalRheology& r);

CmuFit fit_c_mu(const LocalRheology& r);
// Same over all blocks pooled, plus the bootstrap interval over time blocks (one LocalRheology per
// block, fields averaged over that block's frames). Fewer than 2 blocks: NaN interval + ci_note.
CmuFit fit_c_mu(const std::vector<LocalRheology>& blocks, const BootstrapOptions& opt = {});

// Uniform index in [0, n) from raw 64-bit draws of the engine (rejection of the top 2^64 mod n
// values, then modulo): identical on every standard library, unlike std::uniform_int_distribution.
std::uint64_t bootstrap_index(std::mt19937_64& rng, std::uint64_t n);
// Percentile p in [0, 1] with linear interpolation between order statistics (h = (n-1) p, i.e.
// numpy's default / Hyndman-Fan type 7). NaN for an empty sample.
double percentile(std::vector<double> v, double p);

// Steadiness of a time series: the means of its first and second half (the first has the smaller
// half when the count is odd) and the standard error of their difference from each half's
// variance; se is NaN with fewer than 2 values in a half. With `correlated` (a series of frames,
// each close to the last) se is multiplied by sqrt(g), g >= 1 the statistical inefficiency
// 1 + 2 sum_k rho_k of the residuals about each half's mean (a drift is not read as correlation),
// summed by Geyer's initial positive sequence (pairs rho_2m + rho_2m+1 while positive): without it
// a series whose frames are correlated over g of them reports drifts sqrt(g) times too significant.
struct HalvesDrift {
  double first = kFitNaN, second = kFitNaN, se = kFitNaN;
  double inefficiency = 1.0;  // g (1 unless correlated)
  double drift() const { return second - first; }
};
HalvesDrift compare_halves(const std::vector<double>& x, bool correlated = false);

// Alternative: the same through-origin fit on bin means of mu against Pe, sqrt of the bin's mean Pe
// as abscissa: c = sum(mean_i sqrt(x_i)) / sum(x_i) over bins with count >= min_count and
// pe_min <= x_mean <= pe_max (unweighted, one point per bin as in Fig. 2a).
struct BinnedCmuFit {
  double c_mu = kFitNaN;
  double scatter_rms = kFitNaN;   // rms over the used bins of mean_i - c sqrt(x_i)
  std::size_t n_bins = 0;
};
BinnedCmuFit fit_c_mu_bins(const std::vector<Bin>& mu_vs_pe, double pe_min = 0,
                           double pe_max = std::numeric_limits<double>::infinity(), std::size_t min_count = 1);

struct YieldOptions {
  std::size_t nbins = 20;          // log-spaced bins of Pe (and of M), automatic limits
  std::size_t min_count = 10;      // a bin is "resolved" when it holds at least this many points
  std::size_t plateau_bins = 2;    // mu_s_star pools the points of the lowest this-many resolved Pe bins
  double leave_tolerance = 0.10;   // |mean mu / mean(c_mu sqrt Pe) - 1| above this is "off the law"
  std::size_t inv_m_nbins = 20;    // linear bins of mu/mu_s_star for the M^-1 peak
};

struct YieldMetrics {
  double mu_s_star = kFitNaN, mu_s_star_stddev = kFitNaN, mu_s_star_pe_max = kFitNaN;
  std::size_t mu_s_star_count = 0;
  double pe_leave = kFitNaN;       // Pe below which low-M (M < closed_m) bin means leave the law
  double m_leave = kFitNaN;        // M below which low-Pe (Pe < closed_pe) bin means leave the law
  double inv_m_peak_mu_over_mu_s_star = kFitNaN, inv_m_peak_value = kFitNaN;
  double pxx_over_pzz_minus_cY_mean = kFitNaN, pxx_over_pzz_minus_cY_stddev = kFitNaN;
  std::size_t pxx_over_pzz_n = 0;
  double c_mu = kFitNaN, c_Y = kFitNaN;   // inputs used
  YieldOptions options;
  std::vector<std::string> notes;  // why a metric is NaN
};
YieldMetrics yield_metrics(const LocalRheology& r, double c_mu, const YieldOptions& opt = {});

// Collapse scatter of y against x over one or more simulations (Series), common bins from the
// pooled points. within: pooled within-bin coefficient of variation of y,
//   sqrt( sum_b sum_k ((y_k - ybar_b)/ybar_b)^2 / sum_b (n_b - 1) ) over bins with n_b >= max(2, min_count);
// between: pooled relative spread of the simulations' bin means over bins where >= 2 simulations
// hold >= min_count points, sqrt( sum_b sum_s ((m_bs - mbar_b)/mbar_b)^2 / sum_b (S_b - 1) ).
struct Series {
  std::vector<double> x, y;
  std::vector<bool> mask;          // empty = all
};
struct CollapseOptions {
  std::size_t nbins = 20;
  std::size_t min_count = 5;
};
struct Collapse {
  double within = kFitNaN, between = kFitNaN;
  std::size_t n_points = 0, n_bins = 0;   // points binned; bins entering `within`
};
Collapse collapse_scatter(const std::vector<Series>& sims, BinSpacing spacing, const CollapseOptions& opt = {});

// The collapses of Figs. 2a, S4, S5b and S7 over closed points of each simulation: mu against
// sqrt(Pe), I, I_nu, K (log bins); fluidity, tau ratio and pressure ratio against phi (linear bins).
struct CollapseMetrics {
  Collapse mu_vs_sqrt_pe, mu_vs_i, mu_vs_i_nu, mu_vs_k, fluidity_vs_phi, tau_ratio_vs_phi, pressure_ratio_vs_phi;
  std::size_t simulations = 0;
};
CollapseMetrics collapse_metrics(const std::vector<LocalRheology>& sims, const CollapseOptions& opt = {});

// JSON (nlohmann ADL): NaN and inf are written as null. Keys: docs/summary_keys.md.
void to_json(nlohmann::json& j, const Bin& b);
void to_json(nlohmann::json& j, const CmuFit& f);
void to_json(nlohmann::json& j, const BinnedCmuFit& f);
void to_json(nlohmann::json& j, const YieldMetrics& y);
void to_json(nlohmann::json& j, const CollapseMetrics& c);
// One flat object: the keys of the three above merged.
nlohmann::json rheology_summary(const CmuFit& fit, const YieldMetrics& yield, const CollapseMetrics& collapse);

}  // namespace demcheck
