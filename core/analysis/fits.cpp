// SPDX-License-Identifier: MIT
// c_mu fits, the time-block bootstrap, and the JSON writers of fits.hpp (the yield metrics and
// collapse scatters are in fits_yield.cpp).
#include "core/analysis/fits.hpp"
#include "core/util/json_number.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace demcheck {
namespace {

bool usable(const LocalRheology& r, std::size_t k) {
  return r.closed[k] && std::isfinite(r.mu[k]) && std::isfinite(r.pe[k]) && r.pe[k] >= 0;
}

nlohmann::json num(double v) { return json_number(v); }

// rms of mu - c sqrt(Pe) and its ratio to mean(mu), over the closed points of all blocks.
void set_scatter(CmuFit& f, const std::vector<LocalRheology>& blocks) {
  if (!std::isfinite(f.c_mu)) return;
  double ss = 0, sm = 0;
  std::size_t n = 0;
  for (const LocalRheology& r : blocks)
    for (std::size_t k = 0; k < r.size(); ++k)
      if (usable(r, k)) {
        const double e = r.mu[k] - f.c_mu * std::sqrt(r.pe[k]);
        ss += e * e;
        sm += r.mu[k];
        ++n;
      }
  f.scatter_rms = std::sqrt(ss / double(n));
  f.scatter_rel = f.scatter_rms / (sm / double(n));
}

}  // namespace

// Rejection sampling on the raw draw: accept r < 2^64 - (2^64 mod n), return r mod n (exactly uniform).
std::uint64_t bootstrap_index(std::mt19937_64& rng, std::uint64_t n) {
  if (n == 0) throw std::invalid_argument("bootstrap_index: n must be positive");
  const std::uint64_t rem = (std::uint64_t(-1) % n + 1) % n;  // 2^64 mod n
  for (;;) {
    const std::uint64_t r = rng();
    if (rem == 0 || r < std::uint64_t(0) - rem) return r % n;
  }
}

// Type-7 percentile: sort, h = (n - 1) p, interpolate between v[floor h] and v[floor h + 1].
double percentile(std::vector<double> v, double p) {
  if (v.empty()) return kFitNaN;
  std::sort(v.begin(), v.end());
  const double h = (double(v.size()) - 1) * std::clamp(p, 0.0, 1.0);
  const std::size_t i = std::size_t(std::floor(h));
  if (i + 1 >= v.size()) return v.back();
  return v[i] + (h - double(i)) * (v[i + 1] - v[i]);
}

CmuSums cmu_sums(const LocalRheology& r) {
  CmuSums s;
  for (std::size_t k = 0; k < r.size(); ++k) {
    if (r.valid[k]) ++s.n_valid;
    if (!usable(r, k)) continue;
    s.s_mu += r.mu[k] * std::sqrt(r.pe[k]);
    s.s_pe += r.pe[k];
    ++s.n;
  }
  return s;
}

// c_mu = sum_k mu_k sqrt(Pe_k) / sum_k Pe_k over closed points (physics.md §5.5 [CHOICE]).
CmuFit fit_c_mu(const LocalRheology& r) {
  CmuFit f = fit_c_mu(std::vector<LocalRheology>{r}, BootstrapOptions{});
  if (std::isfinite(f.c_mu)) f.ci_note = "single block: no bootstrap interval";
  return f;
}

// Point estimate on all blocks pooled. Bootstrap [CHOICE]: B times draw n_blocks block indices with
// replacement (bootstrap_index on std::mt19937_64(seed)), pool the drawn blocks' closed points and
// refit, i.e. c* = sum_b S_mu[b] / sum_b S_pe[b] over the drawn b (the same sums as a refit on the
// pooled points). Resamples without closed points are dropped (n_resamples_used counts the rest).
// Interval: percentiles (1 -+ level)/2 of the c* (percentile bootstrap).
CmuFit fit_c_mu(const std::vector<LocalRheology>& blocks, const BootstrapOptions& opt) {
  CmuFit f;
  f.ci_level = opt.level;
  f.seed = opt.seed;
  f.n_blocks = blocks.size();
  f.n_resamples = opt.resamples;
  std::vector<CmuSums> sums;
  double s_mu = 0, s_pe = 0;
  for (const LocalRheology& r : blocks) {
    sums.push_back(cmu_sums(r));
    s_mu += sums.back().s_mu;
    s_pe += sums.back().s_pe;
    f.n_closed += sums.back().n;
    f.n_valid += sums.back().n_valid;
  }
  if (f.n_closed == 0 || !(s_pe > 0)) {
    f.ci_note = f.n_closed == 0 ? "no closed points" : "closed points all have Pe = 0";
    return f;
  }
  f.c_mu = s_mu / s_pe;
  set_scatter(f, blocks);

  if (blocks.size() < 2) {
    f.ci_note = "fewer than 2 time blocks: no bootstrap interval";
    return f;
  }
  std::mt19937_64 rng(opt.seed);
  std::vector<double> cs;
  cs.reserve(opt.resamples);
  for (std::size_t b = 0; b < opt.resamples; ++b) {
    double num = 0, den = 0;
    for (std::size_t i = 0; i < blocks.size(); ++i) {
      const CmuSums& s = sums[bootstrap_index(rng, blocks.size())];
      num += s.s_mu;
      den += s.s_pe;
    }
    if (den > 0) cs.push_back(num / den);
  }
  f.n_resamples_used = cs.size();
  if (cs.empty()) {
    f.ci_note = "no resample held closed points";
    return f;
  }
  f.ci_lo = percentile(cs, 0.5 * (1 - opt.level));
  f.ci_hi = percentile(cs, 0.5 * (1 + opt.level));
  return f;
}

// Through-origin fit on bin means: c = sum_i m_i sqrt(x_i) / sum_i x_i (x_i = mean Pe of bin i).
BinnedCmuFit fit_c_mu_bins(const std::vector<Bin>& bins, double pe_min, double pe_max, std::size_t min_count) {
  BinnedCmuFit f;
  double num = 0, den = 0;
  std::vector<const Bin*> used;
  for (const Bin& b : bins) {
    if (b.count == 0 || b.count < min_count || !std::isfinite(b.mean) || !(b.x_mean >= 0)) continue;
    if (b.x_mean < pe_min || b.x_mean > pe_max) continue;
    num += b.mean * std::sqrt(b.x_mean);
    den += b.x_mean;
    used.push_back(&b);
  }
  f.n_bins = used.size();
  if (!(den > 0)) return f;
  f.c_mu = num / den;
  double ss = 0;
  for (const Bin* b : used) ss += std::pow(b->mean - f.c_mu * std::sqrt(b->x_mean), 2);
  f.scatter_rms = std::sqrt(ss / double(used.size()));
  return f;
}

void to_json(nlohmann::json& j, const Bin& b) {
  j = {{"lo", num(b.lo)},     {"hi", num(b.hi)},         {"x_mean", num(b.x_mean)},
       {"mean", num(b.mean)}, {"stddev", num(b.stddev)}, {"count", b.count}};
}

void to_json(nlohmann::json& j, const CmuFit& f) {
  j = {{"c_mu", num(f.c_mu)},
       {"c_mu_ci95", {num(f.ci_lo), num(f.ci_hi)}},
       {"c_mu_ci_level", f.ci_level},
       {"c_mu_ci_note", f.ci_note},
       {"c_mu_scatter_rms", num(f.scatter_rms)},
       {"c_mu_scatter_rel", num(f.scatter_rel)},
       {"n_closed", f.n_closed},
       {"n_valid", f.n_valid},
       {"bootstrap_blocks", f.n_blocks},
       {"bootstrap_resamples", f.n_resamples},
       {"bootstrap_resamples_used", f.n_resamples_used},
       {"bootstrap_seed", f.seed},
       {"c_mu_bootstrap_bias", num(f.bootstrap_bias)}};
}

void to_json(nlohmann::json& j, const BinnedCmuFit& f) {
  j = {{"c_mu_binned", num(f.c_mu)}, {"c_mu_binned_scatter_rms", num(f.scatter_rms)},
       {"c_mu_binned_n_bins", f.n_bins}};
}

HalvesDrift compare_halves(const std::vector<double>& x, bool correlated) {
  HalvesDrift h;
  const std::size_t n1 = x.size() / 2, n2 = x.size() - n1;
  if (n1 < 2) return h;
  const auto stats = [&](std::size_t from, std::size_t count, double& mean, double& var) {
    mean = 0;
    for (std::size_t k = from; k < from + count; ++k) mean += x[k] / double(count);
    var = 0;
    for (std::size_t k = from; k < from + count; ++k) var += (x[k] - mean) * (x[k] - mean) / double(count - 1);
  };
  double v1, v2;
  stats(0, n1, h.first, v1);
  stats(n1, n2, h.second, v2);
  h.se = std::sqrt(v1 / double(n1) + v2 / double(n2));
  if (!correlated) return h;
  const std::size_t n = x.size();
  std::vector<double> r(n);
  for (std::size_t k = 0; k < n; ++k) r[k] = x[k] - (k < n1 ? h.first : h.second);
  const auto autocov = [&](std::size_t lag) {
    double c = 0;
    for (std::size_t k = 0; k + lag < n; ++k) c += r[k] * r[k + lag];
    return c / double(n);
  };
  const double c0 = autocov(0);
  if (!(c0 > 0)) return h;  // constant halves: nothing to correlate
  double tau = -1;          // -1 + 2 sum_m Gamma_m, Gamma_m = rho_2m + rho_2m+1 (rho_0 = 1)
  for (std::size_t m = 0; 2 * m + 1 < n / 2; ++m) {
    const double gamma = (autocov(2 * m) + autocov(2 * m + 1)) / c0;
    if (!(gamma > 0)) break;
    tau += 2 * gamma;
  }
  h.inefficiency = std::max(1.0, tau);
  h.se *= std::sqrt(h.inefficiency);
  return h;
}

void to_json(nlohmann::json& j, const YieldMetrics& y) {
  j = {{"mu_s_star", num(y.mu_s_star)},
       {"mu_s_star_stddev", num(y.mu_s_star_stddev)},
       {"mu_s_star_count", y.mu_s_star_count},
       {"mu_s_star_pe_max", num(y.mu_s_star_pe_max)},
       {"pe_leave", num(y.pe_leave)},
       {"m_leave", num(y.m_leave)},
       {"inv_m_peak_mu_over_mu_s_star", num(y.inv_m_peak_mu_over_mu_s_star)},
       {"inv_m_peak_value", num(y.inv_m_peak_value)},
       {"pxx_over_pzz_minus_cY_mean", num(y.pxx_over_pzz_minus_cY_mean)},
       {"pxx_over_pzz_minus_cY_stddev", num(y.pxx_over_pzz_minus_cY_stddev)},
       {"pxx_over_pzz_n", y.pxx_over_pzz_n},
       {"c_Y", num(y.c_Y)},
       {"yield_c_mu", num(y.c_mu)},
       {"yield_nbins", y.options.nbins},
       {"yield_min_count", y.options.min_count},
       {"yield_plateau_bins", y.options.plateau_bins},
       {"yield_leave_tolerance", y.options.leave_tolerance},
       {"yield_notes", y.notes}};
}

void to_json(nlohmann::json& j, const CollapseMetrics& c) {
  j = nlohmann::json::object();
  const std::pair<const char*, const Collapse*> all[] = {
      {"mu_vs_sqrt_pe", &c.mu_vs_sqrt_pe},       {"mu_vs_i", &c.mu_vs_i},
      {"mu_vs_i_nu", &c.mu_vs_i_nu},             {"mu_vs_k", &c.mu_vs_k},
      {"fluidity_vs_phi", &c.fluidity_vs_phi},   {"tau_ratio_vs_phi", &c.tau_ratio_vs_phi},
      {"pressure_ratio_vs_phi", &c.pressure_ratio_vs_phi}};
  for (const auto& [name, col] : all) {
    j[std::string("collapse_within_") + name] = num(col->within);
    j[std::string("collapse_between_") + name] = num(col->between);
    j[std::string("collapse_n_points_") + name] = col->n_points;
  }
  j["collapse_simulations"] = c.simulations;
}

nlohmann::json rheology_summary(const CmuFit& fit, const YieldMetrics& yield, const CollapseMetrics& collapse) {
  nlohmann::json j = fit;
  j.update(nlohmann::json(yield));
  j.update(nlohmann::json(collapse));
  return j;
}

}  // namespace demcheck
