// SPDX-License-Identifier: MIT
#include "core/analysis/rheology.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <Eigen/Eigenvalues>

namespace demcheck {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = 3.14159265358979323846;

// Principal values (ascending) of the symmetrised stress: the x-z block in 2D, the full tensor in 3D.
std::vector<double> principal_values(const Mat3& stress, int dimension) {
  const Mat3 s = 0.5 * (stress + stress.transpose());
  if (!s.allFinite()) return {};
  if (dimension == 2) {
    Eigen::Matrix2d b;
    b << s(0, 0), s(0, 2), s(2, 0), s(2, 2);
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(b, Eigen::EigenvaluesOnly);
    return {es.eigenvalues()[0], es.eigenvalues()[1]};
  }
  Eigen::SelfAdjointEigenSolver<Mat3> es(s, Eigen::EigenvaluesOnly);
  return {es.eigenvalues()[0], es.eigenvalues()[1], es.eigenvalues()[2]};
}

void check_size(std::size_t got, std::size_t n, const char* name) {
  if (got != n)
    throw std::invalid_argument(std::string("local_rheology: Fields.") + name + " has " + std::to_string(got) +
                                " entries, rho has " + std::to_string(n));
}

bool finite(double x) { return std::isfinite(x); }

}  // namespace

std::size_t LocalRheology::count_valid() const { return std::size_t(std::count(valid.begin(), valid.end(), true)); }
std::size_t LocalRheology::count_closed() const { return std::size_t(std::count(closed.begin(), closed.end(), true)); }

void append(LocalRheology& into, const LocalRheology& more) {
  if (into.size() == 0) {
    into = more;
    return;
  }
  if (into.dimension != more.dimension || into.options.closed_pe != more.options.closed_pe ||
      into.options.closed_m != more.options.closed_m)
    throw std::invalid_argument("cannot pool local rheology of different dimensions or closed-point thresholds");
  auto cat = [](auto& a, const auto& b) { a.insert(a.end(), b.begin(), b.end()); };
  cat(into.phi, more.phi), cat(into.gdot, more.gdot), cat(into.mu, more.mu), cat(into.pe, more.pe);
  cat(into.m, more.m), cat(into.inertial, more.inertial), cat(into.viscous, more.viscous);
  cat(into.viscoinertial, more.viscoinertial), cat(into.stokes, more.stokes);
  cat(into.mean_free_path, more.mean_free_path), cat(into.pressure, more.pressure);
  cat(into.pxx_over_pzz, more.pxx_over_pzz), cat(into.pxx_over_pzz_minus_cY, more.pxx_over_pzz_minus_cY);
  cat(into.fluidity, more.fluidity), cat(into.tau_ratio, more.tau_ratio);
  cat(into.pressure_ratio, more.pressure_ratio), cat(into.valid, more.valid), cat(into.closed, more.closed);
}

// mu = max_{i,j} |P_i - P_j| / |P_i + P_j| [PAPER, "General rheology relation"], P_i the principal
// values of the symmetrised P^c. With all P_i > 0 this is (P_max - P_min)/(P_max + P_min). A pair of
// two exactly zero values (0/0) is skipped; a pair summing to zero otherwise gives +inf; a zero
// tensor gives NaN.
double mohr_coulomb_mu(const Mat3& stress, int dimension) {
  const std::vector<double> p = principal_values(stress, dimension);
  double mu = kNaN;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      const double num = std::abs(p[i] - p[j]), den = std::abs(p[i] + p[j]);
      if (num == 0 && den == 0) continue;
      const double r = den > 0 ? num / den : kInf;
      mu = std::isnan(mu) ? r : std::max(mu, r);
    }
  return mu;
}

// ||tau^c|| = |P_1 - P_2| / 2 in 2D [PAPER, supplement "Failure of extended kinetic theory"]; in 3D
// the same Mohr-circle radius (P_max - P_min)/2 [CHOICE: the paper defines it for 2D only].
double max_shear_stress(const Mat3& stress, int dimension) {
  const std::vector<double> p = principal_values(stress, dimension);
  if (p.empty()) return kNaN;
  return 0.5 * (p.back() - p.front());
}

// lambda(phi) = sqrt(2) d / (12 phi) (3D), pi d / (12 sqrt(2) phi) (2D) [PAPER]; lambda < d means
// phi > 0.1179 (3D), phi > 0.1851 (2D). phi <= 0 gives +inf.
double mean_free_path(double phi, double diameter, int dimension) {
  if (!(phi > 0)) return std::isnan(phi) ? kNaN : kInf;
  const double c = dimension == 2 ? kPi / (12.0 * std::sqrt(2.0)) : std::sqrt(2.0) / 12.0;
  return c * diameter / phi;
}

// Local numbers of physics.md §5.3 [PAPER], per cell:
//   Pe = gdot d / sqrt(T); M = d |grad T| / T; P^c = tr(P^c)/D; I = gdot d / sqrt(P^c/rho_p);
//   I_nu = eta_f gdot / P^c; K = sqrt(I^2 + 5 I_nu); St = rho_p gdot d^2 / eta_f;
//   P_xx/P_zz of P = P^c + P^k (Fig. 3d); fluidity gdot d/(mu sqrt T) (Fig. S5b);
//   ||tau^c||/(rho_p d sqrt(T) gdot) and P^c/(rho_p T) (Fig. S7).
// Dry (eta_f = 0): I_nu = 0 exactly, K = I, St = +inf [CHOICE].
// valid = rho > 0, lambda(phi) < d, a compressive contact stress (every principal value > 0, i.e.
// mu < 1 and P^c > 0 [CHOICE]: a cohesionless average with a tensile principal value holds too few
// contacts to mean anything, and its mu > 1 would dominate a fit), at most max_fixed_fraction of
// its density from glued grains (inside a rough wall is not flow), and phi, mu, Pe, M, P^c, I,
// I_nu, K all finite. St and the
// supplementary ratios (P_xx/P_zz, fluidity, tau ratio, pressure ratio) do not enter `valid`;
// consumers skip their non-finite values. closed = valid and (Pe >= closed_pe or M >= closed_m).
LocalRheology local_rheology(const Fields& f, const RheologyOptions& opt) {
  if (f.dimension != 2 && f.dimension != 3) throw std::invalid_argument("local_rheology: dimension must be 2 or 3");
  const std::size_t n = f.rho.size();
  check_size(f.phi.size(), n, "phi");
  check_size(f.gdot.size(), n, "gdot");
  check_size(f.contact_stress.size(), n, "contact_stress");
  check_size(f.kinetic_stress.size(), n, "kinetic_stress");
  check_size(f.temperature.size(), n, "temperature");
  check_size(f.grad_T.size(), n, "grad_T");

  LocalRheology r;
  r.dimension = f.dimension;
  r.diameter = f.diameter;
  r.particle_density = f.particle_density;
  r.options = opt;
  for (auto* v : {&r.phi, &r.gdot, &r.mu, &r.pe, &r.m, &r.inertial, &r.viscous, &r.viscoinertial, &r.stokes,
                  &r.mean_free_path, &r.pressure, &r.pxx_over_pzz, &r.pxx_over_pzz_minus_cY, &r.fluidity,
                  &r.tau_ratio, &r.pressure_ratio})
    v->assign(n, kNaN);
  r.valid.assign(n, false);
  r.closed.assign(n, false);

  const double d = f.diameter, rho_p = f.particle_density, eta = opt.fluid_viscosity, D = f.dimension;
  for (std::size_t k = 0; k < n; ++k) {
    if (!(f.rho[k] > 0)) continue;  // no grain reached this cell: every ratio stays NaN
    const double gd = f.gdot[k], T = f.temperature[k], sqT = std::sqrt(T);
    const Mat3& pc = f.contact_stress[k];
    const Mat3 ptot = pc + f.kinetic_stress[k];
    r.phi[k] = f.phi[k];
    r.gdot[k] = gd;
    r.mu[k] = mohr_coulomb_mu(pc, f.dimension);
    r.pe[k] = gd * d / sqT;
    r.m[k] = d * f.grad_T[k].norm() / T;
    const double P = pc.trace() / D;
    r.pressure[k] = P;
    r.inertial[k] = gd * d / std::sqrt(P / rho_p);
    r.viscous[k] = eta == 0 ? 0.0 : eta * gd / P;
    r.viscoinertial[k] = std::sqrt(r.inertial[k] * r.inertial[k] + 5.0 * r.viscous[k]);
    r.stokes[k] = eta == 0 ? kInf : rho_p * gd * d * d / eta;
    r.mean_free_path[k] = mean_free_path(f.phi[k], d, f.dimension);
    r.pxx_over_pzz[k] = ptot(0, 0) / ptot(2, 2);
    r.pxx_over_pzz_minus_cY[k] = r.pxx_over_pzz[k] - opt.c_Y;
    r.fluidity[k] = gd * d / (r.mu[k] * sqT);
    r.tau_ratio[k] = max_shear_stress(pc, f.dimension) / (rho_p * d * sqT * gd);
    r.pressure_ratio[k] = P / (rho_p * T);

    const bool ok = finite(f.phi[k]) && finite(r.mu[k]) && finite(r.pe[k]) && finite(r.m[k]) && finite(P) &&
                    finite(r.inertial[k]) && finite(r.viscous[k]) && finite(r.viscoinertial[k]) &&
                    r.mean_free_path[k] < d && r.mu[k] < 1.0 && P > 0 &&
                    (f.fixed_fraction.empty() || f.fixed_fraction[k] <= opt.max_fixed_fraction);
    r.valid[k] = ok;
    r.closed[k] = ok && (r.pe[k] >= opt.closed_pe || r.m[k] >= opt.closed_m);
  }
  return r;
}

LocalRheology concatenate(const std::vector<LocalRheology>& parts) {
  if (parts.empty()) return {};
  LocalRheology out = parts.front();
  for (std::size_t i = 1; i < parts.size(); ++i) {
    const LocalRheology& p = parts[i];
    const RheologyOptions &a = out.options, &b = p.options;
    if (p.dimension != out.dimension || p.diameter != out.diameter || p.particle_density != out.particle_density ||
        a.fluid_viscosity != b.fluid_viscosity || a.closed_pe != b.closed_pe || a.closed_m != b.closed_m ||
        a.c_Y != b.c_Y || a.max_fixed_fraction != b.max_fixed_fraction)
      throw std::invalid_argument("concatenate: parts differ in dimension, d, rho_p or options");
    auto app = [](auto& dst, const auto& src) { dst.insert(dst.end(), src.begin(), src.end()); };
    app(out.phi, p.phi);
    app(out.gdot, p.gdot);
    app(out.mu, p.mu);
    app(out.pe, p.pe);
    app(out.m, p.m);
    app(out.inertial, p.inertial);
    app(out.viscous, p.viscous);
    app(out.viscoinertial, p.viscoinertial);
    app(out.stokes, p.stokes);
    app(out.mean_free_path, p.mean_free_path);
    app(out.pressure, p.pressure);
    app(out.pxx_over_pzz, p.pxx_over_pzz);
    app(out.pxx_over_pzz_minus_cY, p.pxx_over_pzz_minus_cY);
    app(out.fluidity, p.fluidity);
    app(out.tau_ratio, p.tau_ratio);
    app(out.pressure_ratio, p.pressure_ratio);
    app(out.valid, p.valid);
    app(out.closed, p.closed);
  }
  return out;
}

}  // namespace demcheck
