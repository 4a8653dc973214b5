// SPDX-License-Identifier: MIT
// Yield-transition metrics (physics.md §5.6) and collapse scatters (supplement Figs. S4-S7) of
// fits.hpp. The paper gives no procedure for any of them: every definition here is a [CHOICE],
// stated above its function and in docs/summary_keys.md.
#include <algorithm>
#include <cmath>
#include <string>
#include <tuple>

#include "core/analysis/fits.hpp"

namespace demcheck {
namespace {

// Pooled mean and sample standard deviation of bins from their (count, mean, stddev):
// mean = sum n_i m_i / N, var = sum [(n_i - 1) s_i^2 + n_i (m_i - mean)^2] / (N - 1).
void pool_bins(const std::vector<const Bin*>& bins, double& mean, double& stddev, std::size_t& n) {
  n = 0;
  double s = 0;
  for (const Bin* b : bins) {
    n += b->count;
    s += double(b->count) * b->mean;
  }
  mean = n ? s / double(n) : kFitNaN;
  double ss = 0;
  for (const Bin* b : bins) {
    if (b->count >= 2) ss += double(b->count - 1) * b->stddev * b->stddev;
    ss += double(b->count) * (b->mean - mean) * (b->mean - mean);
  }
  stddev = n >= 2 ? std::sqrt(ss / double(n - 1)) : kFitNaN;
}

// Scan resolved bins from the top of x down: skip leading bins off the law; after the first bin on
// the law (|mean mu / mean law - 1| <= tol), the first bin off it gives the answer, its upper edge.
double leave_point(const std::vector<Bin>& mu_b, const std::vector<Bin>& law_b, const YieldOptions& opt,
                   const char* what, std::vector<std::string>& notes) {
  bool seen_on = false;
  for (std::size_t i = mu_b.size(); i-- > 0;) {
    if (mu_b[i].count == 0 || mu_b[i].count < opt.min_count) continue;
    const double dev = mu_b[i].mean / law_b[i].mean - 1;
    if (std::abs(dev) <= opt.leave_tolerance)
      seen_on = true;
    else if (seen_on)
      return mu_b[i].hi;
  }
  notes.push_back(std::string(what) + (seen_on ? ": on the law down to the lowest resolved bin"
                                               : ": no resolved bin on the law"));
  return kFitNaN;
}

// mu and the law c_mu sqrt(Pe) binned against x over the same mask and the same (automatic) limits.
void bin_mu_and_law(const std::vector<double>& x, const LocalRheology& r, const std::vector<double>& law,
                    const std::vector<bool>& mask, const YieldOptions& opt, std::vector<Bin>& mu_b,
                    std::vector<Bin>& law_b) {
  BinOptions bo;
  bo.nbins = opt.nbins;
  bo.spacing = BinSpacing::log;
  std::tie(bo.lo, bo.hi) = bin_limits(x, r.mu, mask, bo);
  mu_b = bin_by(x, r.mu, mask, bo);
  law_b = bin_by(x, law, mask, bo);
}

}  // namespace

// mu_s_star [CHOICE, physics.md §5.6]: log-Pe bins (nbins, automatic limits) of mu over valid
//   points with M < closed_m (closed high-M points stay on the law at low Pe, Fig. 3a); pool the points of the lowest `plateau_bins` bins holding >= min_count points each;
//   mu_s_star = their mean mu (stddev, count, and the upper Pe edge of the last bin used).
// pe_leave: valid points with M < closed_m, log-Pe bins; per resolved bin dev = mean mu /
//   mean(c_mu sqrt Pe) - 1; scanning down from high Pe past leading off-law bins, the upper edge of the
//   first bin with |dev| > leave_tolerance below an on-law bin. m_leave: the same along log-M bins over
//   valid points with Pe < closed_pe.
// inv_m peak: 1/M binned (inv_m_nbins linear bins) against mu/mu_s_star over valid points with finite
//   1/M; the resolved bin (>= min_count) of largest mean 1/M: its x_mean and mean (Fig. 3b).
// P_xx/P_zz - c_Y: mean and sample stddev over closed points (Fig. 3d omits open symbols).
YieldMetrics yield_metrics(const LocalRheology& r, double c_mu, const YieldOptions& opt) {
  YieldMetrics y;
  y.c_mu = c_mu;
  y.c_Y = r.options.c_Y;
  y.options = opt;
  const std::size_t n = r.size();

  // populations: low M (where Pe decides the transition) and low Pe (where M decides it)
  std::vector<bool> low_m(n), low_pe(n);
  for (std::size_t k = 0; k < n; ++k) {
    low_m[k] = r.valid[k] && r.m[k] < r.options.closed_m;
    low_pe[k] = r.valid[k] && r.pe[k] < r.options.closed_pe;
  }

  // mu_s_star
  BinOptions bo;
  bo.nbins = opt.nbins;
  bo.spacing = BinSpacing::log;
  const std::vector<Bin> low = bin_by(r.pe, r.mu, low_m, bo);
  std::vector<const Bin*> plateau;
  for (const Bin& b : low)
    if (plateau.size() < opt.plateau_bins && b.count > 0 && b.count >= opt.min_count) plateau.push_back(&b);
  if (plateau.empty()) {
    y.notes.push_back("mu_s_star: no Pe bin holds min_count valid points with M < closed_m");
  } else {
    if (plateau.size() < opt.plateau_bins) y.notes.push_back("mu_s_star: fewer resolved Pe bins than plateau_bins");
    pool_bins(plateau, y.mu_s_star, y.mu_s_star_stddev, y.mu_s_star_count);
    y.mu_s_star_pe_max = plateau.back()->hi;
  }

  // pe_leave and m_leave
  if (std::isfinite(c_mu) && c_mu > 0) {
    std::vector<double> law(n);
    for (std::size_t k = 0; k < n; ++k) law[k] = c_mu * std::sqrt(r.pe[k]);
    std::vector<Bin> mu_b, law_b;
    bin_mu_and_law(r.pe, r, law, low_m, opt, mu_b, law_b);
    y.pe_leave = leave_point(mu_b, law_b, opt, "pe_leave", y.notes);
    bin_mu_and_law(r.m, r, law, low_pe, opt, mu_b, law_b);
    y.m_leave = leave_point(mu_b, law_b, opt, "m_leave", y.notes);
  } else {
    y.notes.push_back("pe_leave, m_leave: c_mu not finite and positive");
  }

  // peak of M^-1 against mu / mu_s_star
  if (std::isfinite(y.mu_s_star) && y.mu_s_star > 0) {
    std::vector<double> x(n), inv_m(n);
    for (std::size_t k = 0; k < n; ++k) {
      x[k] = r.mu[k] / y.mu_s_star;
      inv_m[k] = 1.0 / r.m[k];
    }
    BinOptions lo;
    lo.nbins = opt.inv_m_nbins;
    lo.spacing = BinSpacing::linear;
    const Bin* best = nullptr;
    const std::vector<Bin> bins = bin_by(x, inv_m, r.valid, lo);
    for (const Bin& b : bins)
      if (b.count > 0 && b.count >= opt.min_count && (!best || b.mean > best->mean)) best = &b;
    if (best) {
      y.inv_m_peak_mu_over_mu_s_star = best->x_mean;
      y.inv_m_peak_value = best->mean;
    } else {
      y.notes.push_back("inv_m_peak: no mu/mu_s_star bin holds min_count points with finite 1/M");
    }
  } else {
    y.notes.push_back("inv_m_peak: mu_s_star undefined");
  }

  // P_xx/P_zz - c_Y over closed points
  double s = 0, ss = 0;
  for (std::size_t k = 0; k < n; ++k)
    if (r.closed[k] && std::isfinite(r.pxx_over_pzz_minus_cY[k])) {
      s += r.pxx_over_pzz_minus_cY[k];
      ++y.pxx_over_pzz_n;
    }
  if (y.pxx_over_pzz_n) {
    y.pxx_over_pzz_minus_cY_mean = s / double(y.pxx_over_pzz_n);
    for (std::size_t k = 0; k < n; ++k)
      if (r.closed[k] && std::isfinite(r.pxx_over_pzz_minus_cY[k]))
        ss += std::pow(r.pxx_over_pzz_minus_cY[k] - y.pxx_over_pzz_minus_cY_mean, 2);
    if (y.pxx_over_pzz_n >= 2) y.pxx_over_pzz_minus_cY_stddev = std::sqrt(ss / double(y.pxx_over_pzz_n - 1));
  }
  return y;
}

// within = pooled within-bin coefficient of variation, from bin stats:
//   sum_b (n_b - 1) s_b^2 / ybar_b^2 / sum_b (n_b - 1), bins with n_b >= max(2, min_count), ybar_b != 0.
// between = pooled relative spread of simulations' bin means (common edges), bins where >= 2
//   simulations hold >= min_count points: sum_b sum_s (m_bs - mbar_b)^2 / mbar_b^2 / sum_b (S_b - 1).
Collapse collapse_scatter(const std::vector<Series>& sims, BinSpacing spacing, const CollapseOptions& opt) {
  Collapse c;
  Series all;
  for (const Series& s : sims) {
    all.x.insert(all.x.end(), s.x.begin(), s.x.end());
    all.y.insert(all.y.end(), s.y.begin(), s.y.end());
    if (s.mask.empty())
      all.mask.insert(all.mask.end(), s.x.size(), true);
    else
      all.mask.insert(all.mask.end(), s.mask.begin(), s.mask.end());
  }
  BinOptions bo;
  bo.nbins = opt.nbins;
  bo.spacing = spacing;
  std::tie(bo.lo, bo.hi) = bin_limits(all.x, all.y, all.mask, bo);
  if (std::isnan(bo.lo)) return c;

  const std::size_t need = std::max<std::size_t>(2, opt.min_count);
  double acc = 0, dof = 0;
  for (const Bin& b : bin_by(all.x, all.y, all.mask, bo)) {
    c.n_points += b.count;
    if (b.count < need || b.mean == 0) continue;
    acc += double(b.count - 1) * b.stddev * b.stddev / (b.mean * b.mean);
    dof += double(b.count - 1);
    ++c.n_bins;
  }
  if (dof > 0) c.within = std::sqrt(acc / dof);

  if (sims.size() < 2) return c;
  std::vector<std::vector<Bin>> per;
  for (const Series& s : sims) per.push_back(bin_by(s.x, s.y, s.mask, bo));
  acc = dof = 0;
  for (std::size_t i = 0; i < opt.nbins; ++i) {
    std::vector<double> m;
    for (const auto& bins : per)
      if (!bins.empty() && bins[i].count > 0 && bins[i].count >= opt.min_count) m.push_back(bins[i].mean);
    if (m.size() < 2) continue;
    double mbar = 0;
    for (double v : m) mbar += v / double(m.size());
    if (mbar == 0) continue;
    for (double v : m) acc += (v - mbar) * (v - mbar) / (mbar * mbar);
    dof += double(m.size() - 1);
  }
  if (dof > 0) c.between = std::sqrt(acc / dof);
  return c;
}

// Collapses over closed points: log bins for sqrt(Pe), I, I_nu, K; linear bins for phi.
CollapseMetrics collapse_metrics(const std::vector<LocalRheology>& sims, const CollapseOptions& opt) {
  CollapseMetrics cm;
  cm.simulations = sims.size();
  auto series = [&](auto x_of, auto y_of) {
    std::vector<Series> out;
    for (const LocalRheology& r : sims) {
      Series s;
      s.x = x_of(r);
      s.y = y_of(r);
      s.mask = r.closed;
      out.push_back(std::move(s));
    }
    return out;
  };
  auto sqrt_pe = [](const LocalRheology& r) {
    std::vector<double> v(r.pe);
    for (double& e : v) e = std::sqrt(e);
    return v;
  };
  auto mu = [](const LocalRheology& r) { return r.mu; };
  auto phi = [](const LocalRheology& r) { return r.phi; };
  const BinSpacing lg = BinSpacing::log, ln = BinSpacing::linear;
  cm.mu_vs_sqrt_pe = collapse_scatter(series(sqrt_pe, mu), lg, opt);
  cm.mu_vs_i = collapse_scatter(series([](const LocalRheology& r) { return r.inertial; }, mu), lg, opt);
  cm.mu_vs_i_nu = collapse_scatter(series([](const LocalRheology& r) { return r.viscous; }, mu), lg, opt);
  cm.mu_vs_k = collapse_scatter(series([](const LocalRheology& r) { return r.viscoinertial; }, mu), lg, opt);
  cm.fluidity_vs_phi = collapse_scatter(series(phi, [](const LocalRheology& r) { return r.fluidity; }), ln, opt);
  cm.tau_ratio_vs_phi = collapse_scatter(series(phi, [](const LocalRheology& r) { return r.tau_ratio; }), ln, opt);
  cm.pressure_ratio_vs_phi =
      collapse_scatter(series(phi, [](const LocalRheology& r) { return r.pressure_ratio; }), ln, opt);
  return cm;
}

}  // namespace demcheck
