// SPDX-License-Identifier: MIT
#include "core/analysis/transport.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/analysis/fits.hpp"
#include "core/analysis/kernel.hpp"
#include "core/util/json_number.hpp"

namespace demcheck {

std::string transport_regime(double s, double ga) {
  if (!(s > 1) || !(ga > 0)) throw std::invalid_argument("transport_regime: needs s > 1 and Ga > 0");
  const double a = std::sqrt(s) * ga, b = std::pow(s, 0.25) * ga;
  if (a < 20) return "viscous bedload";
  if (s < 10) return "turbulent bedload";
  if (a < 80) return "bedload-saltation transition";
  return b < 32 ? "viscous saltation" : "turbulent saltation";
}

nlohmann::json transport_json(const TransportMetrics& m) {
  const auto num = json_number;
  const auto nums = [&](const std::vector<double>& v) {
    nlohmann::json a = nlohmann::json::array();
    for (double x : v) a.push_back(num(x));
    return a;
  };
  return {{"flowing", m.flowing},
          {"imposed_stress", num(m.imposed_stress)},
          {"shear_balance_error", num(m.shear_balance_error)},
          {"weight_balance_error", num(m.weight_balance_error)},
          {"vertical_balance_error", num(m.vertical_balance_error)},
          {"layers_checked", m.layers_checked},
          {"flux", num(m.flux)},
          {"flux_drift_sigma", num(m.flux_drift_sigma)},
          {"flux_inefficiency", num(m.flux_inefficiency)},
          {"profiles", {{"z", nums(m.z)}, {"fluid_stress", nums(m.fluid_stress)}, {"shear_balance", nums(m.shear_balance)},
                        {"weight_balance", nums(m.weight_balance)},
                        {"vertical_balance", nums(m.vertical_balance)}}}};
}

void TransportAccumulator::add(const Snapshot& s) {
  const FluidProfile& f = s.fluid;
  // A profile needs a grid of at least two nodes, a velocity per node and a stress per face; a fluid
  // at rest has no profile, only the drag on the grains.
  const bool profile = f.z.size() >= 2 && f.u.size() == f.z.size() && f.stress.size() + 1 == f.z.size();
  const bool drag = !s.fluid_force.empty() && s.fluid_force.size() == s.size();
  if (frames_ == 0) {
    if (!profile && !drag) return;  // no fluid
    flowing_ = profile;
    if (profile) {
      z_faces_.resize(f.stress.size());
      for (std::size_t k = 0; k < f.stress.size(); ++k) z_faces_[k] = 0.5 * (f.z[k] + f.z[k + 1]);
      stress_sum_.assign(f.stress.size(), 0.0);
      top_stress_ = f.top_stress;
      z_nodes_ = f.z;
    } else {  // bins over the box's height
      const double lz = s.box.length.z();
      if (!(lz > 0) || !std::isfinite(lz) || !std::isfinite(s.box.lo.z())) return;  // no height to bin
      const std::size_t n = std::size_t(std::min(std::ceil(lz / kStillBin), 1e6)) + 1;
      z_nodes_.resize(n);
      for (std::size_t b = 0; b < n; ++b) z_nodes_[b] = s.box.lo.z() + double(b) * (lz / double(n - 1));
    }
    mass_sum_.assign(z_nodes_.size(), 0.0);
    drag_x_sum_.assign(z_nodes_.size(), 0.0);
    drag_z_sum_.assign(z_nodes_.size(), 0.0);
    area_ = s.box.length.x() * s.box.length.y();
  } else if (profile != flowing_ || (profile && (f.stress.size() != stress_sum_.size() || f.top_stress != top_stress_))) {
    throw std::invalid_argument(
        "the frames' fluids differ (flowing and at rest, or in grid or imposed stress): one run at a time");
  }
  if (flowing_)
    for (std::size_t k = 0; k < f.stress.size(); ++k) stress_sum_[k] += f.stress[k];
  drag_ = drag_ && drag;
  const double h = z_nodes_[1] - z_nodes_[0];  // a grid of at least two nodes, either way
  for (std::size_t i = 0; i < s.size(); ++i) {  // free grains (the base holds the glued ones), nearest node
    if (i < s.fixed.size() && s.fixed[i]) continue;
    const double at = std::round((s.position[i].z() - z_nodes_.front()) / h);
    if (!std::isfinite(at)) continue;
    const std::size_t b = std::size_t(std::clamp(at, 0.0, double(z_nodes_.size() - 1)));
    mass_sum_[b] += s.mass[i];
    if (drag_) drag_x_sum_[b] += s.fluid_force[i].x(), drag_z_sum_[b] += s.fluid_force[i].z();
  }
  double q = 0;
  for (std::size_t i = 0; i < s.size(); ++i) q += s.mass[i] * s.velocity[i].x();
  flux_.push_back(q / (s.box.length.x() * s.box.length.y()));
  ++frames_;
}

TransportMetrics TransportAccumulator::metrics(const Fields& f, double gravity_x, double gravity_z,
                                               double min_overburden) const {
  TransportMetrics m;
  if (frames_ == 0) return m;
  m.present = true;
  m.flowing = flowing_;
  const GridSpec& g = f.grid;
  if (!g.gridded[2] || g.gridded[0] || g.gridded[1])
    throw std::invalid_argument("the transport checks need layers: a grid along z alone (--axes z)");
  const std::size_t n = g.size();
  const double frames = double(frames_);
  // Each side of a balance is smoothed as the layer's stress is (kernel.hpp): the stress of layer
  // [a, b] is the cell average of the kernel-smoothed field, so a load at height zs counts in it
  // by the layer-averaged kernel mass below zs,
  //   below(zs) = mean over y in [a, b] of integral_{z' < zs} W(y - z') dz' = 1/2 + (H(zs - a) - H(zs - b)) / (b - a),
  // and the fluid's stress enters through the same average. With these the coarse-grained momentum
  // balance is an identity of the smoothed fields, for any width, layer thickness or profile
  // (comparing with the load at the layer's centre, or with the unsmoothed tau_f, leaves an error
  // of order width^2 times the profile's curvature: 3 % at the bed surface of the bedloads).
  const AxisKernel kernel(g.width.z(), g.cutoff);
  const auto below = [&](double zs, std::size_t k) {
    const double a = g.edge(2, int(k)), b = g.upper(2, int(k));
    return 0.5 + (kernel.H(zs - a) - kernel.H(zs - b)) / (b - a);
  };
  const auto above = [&](const std::vector<double>& load, std::size_t k) {
    double w = 0;
    for (std::size_t b = 0; b < z_nodes_.size(); ++b)
      if (load[b] != 0) w += load[b] * below(z_nodes_[b], k);
    return w / (frames * area_);
  };
  // tau_f(z) as steps: 0 below the first face, the face's mean stress up to the middle between
  // faces (0.1 d apart, against a kernel of 0.5 d: the steps' own error is of order 1e-4), the
  // imposed stress above the last face. Each step up by D at c adds D (1 - below(c)) to a layer.
  std::vector<double> steps_at, steps;
  if (flowing_) {
    double last = 0;
    for (std::size_t j = 0; j < z_faces_.size(); ++j) {
      const double t = stress_sum_[j] / frames;
      steps_at.push_back(j == 0 ? z_faces_[0] : 0.5 * (z_faces_[j - 1] + z_faces_[j]));
      steps.push_back(t - last);
      last = t;
    }
    steps_at.push_back(z_faces_.back());
    steps.push_back(top_stress_ - last);
  }
  const auto fluid_stress = [&](std::size_t k) {
    double t = 0;
    for (std::size_t j = 0; j < steps.size(); ++j) t += steps[j] * (1 - below(steps_at[j], k));
    return t;
  };
  std::vector<double> wb(n), wv(n), sx(n);
  for (std::size_t k = 0; k < n; ++k) {
    wb[k] = std::isfinite(gravity_z) ? -gravity_z * above(mass_sum_, k) : TransportMetrics::nan;
    wv[k] = drag_ ? wb[k] - above(drag_z_sum_, k) : TransportMetrics::nan;
    sx[k] = drag_ && std::isfinite(gravity_x) ? -gravity_x * above(mass_sum_, k) - above(drag_x_sum_, k)
                                              : TransportMetrics::nan;
  }
  // The x balance's scale: the imposed stress, or at rest the whole load along x (-inf: every grain)
  if (flowing_) m.imposed_stress = top_stress_;
  else if (drag_ && std::isfinite(gravity_x)) {
    double mass = 0, fx = 0;
    for (std::size_t b = 0; b < z_nodes_.size(); ++b) mass += mass_sum_[b], fx += drag_x_sum_[b];
    m.imposed_stress = (-gravity_x * mass - fx) / (frames * area_);
  }
  const bool x_balance = std::isfinite(m.imposed_stress) && m.imposed_stress != 0;
  // Layers the glued grains' kernels reach are left out: the bed's base holds them, so the grains'
  // own balance does not close there (measured at rest: P_zz/W = 0.96 at fixed_fraction 0.18).
  constexpr double kGluedShare = 0.01;
  double wmax = 0;
  for (std::size_t k = 0; k < n; ++k)
    if (f.fixed_fraction[k] <= kGluedShare && std::isfinite(wb[k])) wmax = std::max(wmax, wb[k]);
  m.shear_balance_error = m.weight_balance_error = m.vertical_balance_error = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double z = g.center(k).z();
    const double tf = flowing_ ? fluid_stress(k) : 0.0;  // 0 at rest
    const Mat3 p = f.contact_stress[k] + f.kinetic_stress[k];
    const double pxz = f.rho[k] > 0 ? p(0, 2) : 0.0, pzz = f.rho[k] > 0 ? p(2, 2) : 0.0;
    m.z.push_back(z);
    m.fluid_stress.push_back(tf);
    m.shear_balance.push_back(!x_balance ? TransportMetrics::nan
                              : flowing_ ? (-pxz + tf) / top_stress_
                                         : 1 + (pxz - sx[k]) / m.imposed_stress);
    m.weight_balance.push_back(wb[k] > 0 ? pzz / wb[k] : TransportMetrics::nan);
    m.vertical_balance.push_back(wv[k] > 0 ? pzz / wv[k] : TransportMetrics::nan);
    if (!(f.fixed_fraction[k] <= kGluedShare) || !(f.rho[k] > 0)) continue;  // glued grains, or no grain at all
    ++m.layers_checked;
    if (x_balance) m.shear_balance_error = std::max(m.shear_balance_error, std::fabs(m.shear_balance.back() - 1));
    if (wb[k] >= min_overburden * wmax) {  // the loaded layers (a ratio of vanishing loads is noise)
      m.weight_balance_error = std::max(m.weight_balance_error, std::fabs(m.weight_balance.back() - 1));
      if (drag_) m.vertical_balance_error = std::max(m.vertical_balance_error, std::fabs(m.vertical_balance.back() - 1));
    }
  }
  if (!std::isfinite(gravity_z)) m.weight_balance_error = m.vertical_balance_error = TransportMetrics::nan;
  if (!drag_) m.vertical_balance_error = TransportMetrics::nan;
  if (!x_balance) m.shear_balance_error = TransportMetrics::nan;
  double sum = 0;
  for (double q : flux_) sum += q;
  m.flux = sum / double(flux_.size());
  const HalvesDrift h = compare_halves(flux_, /*correlated=*/true);
  if (std::isfinite(h.se)) m.flux_drift_sigma = h.se > 0 ? h.drift() / h.se : 0.0;
  if (std::isfinite(h.se)) m.flux_inefficiency = h.inefficiency;
  return m;
}

}  // namespace demcheck
