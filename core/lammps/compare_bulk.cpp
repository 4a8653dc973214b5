// SPDX-License-Identifier: MIT
// Bulk level of the cross-check: analyze() on both trajectories over the same window, tolerances
// from the spread of time blocks (and the bootstrap interval of c_mu).
#include "core/lammps/compare_detail.hpp"

#include <cmath>
#include <filesystem>

#include <fmt/format.h>

#include "core/analysis/analyze.hpp"
#include "core/io/lammps_local.hpp"

namespace demcheck::lammps_detail {

namespace {

constexpr double kNaN = CrosscheckRow::kNaN;

double mean_of(const std::vector<double>& v, const std::vector<bool>* mask) {
  double s = 0;
  std::size_t n = 0;
  for (std::size_t k = 0; k < v.size(); ++k)
    if ((!mask || (*mask)[k]) && std::isfinite(v[k])) s += v[k], ++n;
  return n > 0 ? s / static_cast<double>(n) : kNaN;
}

// T of a cell of a LocalRheology: from Pe = gdot d / sqrt(T), else from P / (rho_p T).
std::vector<double> temperatures(const LocalRheology& r) {
  std::vector<double> t(r.size(), kNaN);
  for (std::size_t k = 0; k < r.size(); ++k) {
    if (r.gdot[k] > 0 && r.pe[k] > 0) t[k] = std::pow(r.gdot[k] * r.diameter / r.pe[k], 2);
    else if (r.pressure_ratio[k] > 0) t[k] = r.pressure[k] / (r.particle_density * r.pressure_ratio[k]);
  }
  return t;
}

struct Quantity {
  double value = kNaN;
  double stderr_ = kNaN;  // of the time average, from the blocks
};

Quantity blocked(double value, const std::vector<double>& per_block) {
  Quantity q;
  q.value = value;
  std::vector<double> b;
  for (double x : per_block)
    if (std::isfinite(x)) b.push_back(x);
  if (b.size() < 2) return q;
  double m = 0, v = 0;
  for (double x : b) m += x / double(b.size());
  for (double x : b) v += (x - m) * (x - m) / double(b.size() - 1);
  q.stderr_ = std::sqrt(v / double(b.size()));
  return q;
}

struct Side {
  AnalyzeResult r;
  Quantity phi, mu, p, t;
};

Side analyze_side(const std::vector<Snapshot>& frames, const BulkSetup& b, const std::string& dir) {
  std::filesystem::create_directories(dir);
  const std::string atoms = dir + "/frames.atoms.dump", local = dir + "/frames.contacts.dump";
  export_lammps(frames, atoms, local);
  AnalyzeOptions o;
  o.inputs = {{atoms, local}};
  o.dimension = b.dimension;
  o.lo = {b.lo.x(), b.lo.y(), b.lo.z()};
  o.hi = {b.hi.x(), b.hi.y(), b.hi.z()};
  o.t_from = b.t_from;
  o.t_to = b.t_to;
  o.blocks = b.blocks;
  if (b.le_rate != 0) o.le_shear_rate = b.le_rate;
  Side s;
  s.r = analyze(o);
  const Fields& f = s.r.fields;
  const LocalRheology& lr = s.r.rheology;
  std::vector<bool> filled(f.rho.size());
  for (std::size_t k = 0; k < f.rho.size(); ++k) filled[k] = f.rho[k] > 0;
  std::vector<double> phi_b, mu_b, p_b, t_b;
  for (const LocalRheology& bl : s.r.blocks) {
    std::vector<bool> bf(bl.phi.size());
    for (std::size_t k = 0; k < bl.phi.size(); ++k) bf[k] = bl.phi[k] > 0;
    phi_b.push_back(mean_of(bl.phi, &bf));
    mu_b.push_back(mean_of(bl.mu, &bl.valid));
    p_b.push_back(mean_of(bl.pressure, &bl.valid));
    t_b.push_back(mean_of(temperatures(bl), &bl.valid));
  }
  s.phi = blocked(mean_of(f.phi, &filled), phi_b);
  s.mu = blocked(mean_of(lr.mu, &lr.valid), mu_b);
  s.p = blocked(mean_of(lr.pressure, &lr.valid), p_b);
  s.t = blocked(mean_of(f.temperature, &lr.valid), t_b);
  return s;
}

CrosscheckRow row(const std::string& name, const Quantity& c, const Quantity& l, const std::string& hint) {
  CrosscheckRow r;
  r.group = "bulk";
  r.quantity = name;
  r.core = c.value;
  r.lammps = l.value;
  r.difference = std::fabs(c.value - l.value);
  const double se = std::sqrt(c.stderr_ * c.stderr_ + l.stderr_ * l.stderr_);
  r.tolerance = 3.0 * se + 1e-12 * std::fabs(c.value);
  r.basis = "3 standard errors of the difference, from the spread of the time blocks of each run";
  if (!std::isfinite(r.difference) || !std::isfinite(r.tolerance)) {
    r.verdict = "n/a";
    r.basis = "undefined on one side, or too few frames for blocks";
    return r;
  }
  r.verdict = r.difference <= r.tolerance ? "pass" : "FAIL";
  if (r.verdict == "FAIL") r.hint = hint;
  return r;
}

}  // namespace

std::vector<CrosscheckRow> bulk_rows(const std::vector<Snapshot>& core, const std::vector<Snapshot>& lmp,
                                     const BulkSetup& b, std::vector<std::string>& notes) {
  const Side c = analyze_side(core, b, b.dir + "/core");
  const Side l = analyze_side(lmp, b, b.dir + "/lammps");
  std::vector<CrosscheckRow> rows;
  const std::string window = fmt::format(" (t = {:.4g} .. {:.4g}, {} frames)", c.r.t_first, c.r.t_last, c.r.frames);
  rows.push_back(row("phi, mean over cells" + window, c.phi, l.phi,
                     "the solid fraction differs beyond fluctuations: grains lost or the box differs (boundary, "
                     "Lees-Edwards tilt)"));
  rows.push_back(row("P^c, mean over valid cells", c.p, l.p,
                     "the contact pressure differs: normal stiffness (kn) or damping (gamman) differ"));
  rows.push_back(row("T, mean over valid cells", c.t, l.t,
                     "the granular temperature differs: the dissipation differs (gamman, gammat, friction)"));
  rows.push_back(row("mu, mean over valid cells", c.mu, l.mu,
                     "the friction coefficient of the flow differs: friction (xmu) or tangential stiffness (kt) differ"));
  CrosscheckRow cm;
  cm.group = "bulk";
  cm.quantity = "c_mu (mu = c_mu sqrt(Pe), closed cells)";
  cm.core = c.r.fit.c_mu;
  cm.lammps = l.r.fit.c_mu;
  cm.difference = std::fabs(cm.core - cm.lammps);
  const double hc = 0.5 * (c.r.fit.ci_hi - c.r.fit.ci_lo), hl = 0.5 * (l.r.fit.ci_hi - l.r.fit.ci_lo);
  cm.tolerance = 1.5 * std::sqrt(hc * hc + hl * hl) + 1e-12 * std::fabs(cm.core);
  cm.basis = "3 standard errors of the difference, from the 95 % bootstrap half-widths (about 2 sigma each)";
  if (!std::isfinite(cm.difference) || !std::isfinite(cm.tolerance)) {
    cm.verdict = "n/a";
    cm.basis = "no closed cells, or no bootstrap interval (" +
               (c.r.fit.ci_note.empty() ? l.r.fit.ci_note : c.r.fit.ci_note) + ")";
  } else {
    cm.verdict = cm.difference <= cm.tolerance ? "pass" : "FAIL";
    if (cm.verdict == "FAIL") cm.hint = "c_mu differs beyond its bootstrap intervals: friction or dissipation differ";
  }
  rows.push_back(cm);
  for (const std::string& w : l.r.warnings) notes.push_back("LAMMPS analysis: " + w);
  for (const std::string& w : c.r.warnings) notes.push_back("core analysis: " + w);
  return rows;
}

}  // namespace demcheck::lammps_detail
