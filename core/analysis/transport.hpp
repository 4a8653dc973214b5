// SPDX-License-Identifier: MIT
// Sediment transport and gravity flows (paper Table II; physics.md §2): the regime of (s, Ga), and
// the steady-state checks of a layer-averaged run in a fluid, from the momentum balance of grains +
// fluid [DERIVED]. In a steady, horizontally uniform flow driven by the stress tau at the top,
//   -P_xz(z) + tau_f(z) = tau                 (x momentum: the grains' shear stress plus the fluid's)
//   P_zz(z) = W(z) = sum_{grains above z} (-m g~_z - F_z) / (L_x L_y)   (z momentum)
// and in a fluid at rest (gravity flows: gravity tilted, g~_x = g~ sin(alpha) along the slope)
//   P_xz(z) = S(z) = sum_{grains above z} (-m g~_x - F_x) / (L_x L_y)   (x momentum)
// since the grains above z are held, in x, by the traction P_xz of the grains below (physics.md
// §2.5: P_xz = integral (rho_p phi g sin(alpha) - f_drag) dz' in magnitude).
// with P the grains' kinetic + contact stress (compressive positive, so the grains' shear stress is
// sigma_xz = -P_xz), tau_f the fluid's stress (Snapshot::fluid), g~ = (1 - rho_f/rho_p) g and F_z the
// vertical drag (Snapshot::fluid_force). The buoyant overburden alone (F_z left out) is what the
// paper's balance states; the mean vertical drag is not zero in the transport layer (the drag
// grows with the slip, which is largest on grains just lifted off the bed), so both are reported.
// Both sides are smoothed as the layer's stress is: "above z" is the layer-averaged kernel mass
// below each grain (transport.cpp), and tau_f is averaged with the same kernel, so that the
// balance is an identity of the coarse-grained fields for any kernel width or layer thickness.
// The flux q = sum m v_x / (L_x L_y) per frame shows whether the transport is statistically steady.
#pragma once
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/analysis/fields.hpp"
#include "core/io/snapshot.hpp"

namespace demcheck {

// "viscous bedload", "turbulent bedload", "bedload-saltation transition", "viscous saltation" or
// "turbulent saltation" (paper Table II). Throws std::invalid_argument unless s > 1 and Ga > 0.
std::string transport_regime(double s, double ga);

struct TransportMetrics {
  static constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  bool present = false;            // the frames carried a fluid (its drag on the grains)
  bool flowing = false;            // ... and a flowing fluid's profile (sediment transport)
  double imposed_stress = nan;     // tau (flowing), or S_0 = S(-inf), the grains' whole load along x (at rest)
  // per layer: the x balance, (-P_xz + tau_f)/tau (flowing) or 1 + (P_xz - S)/S_0 (at rest); P_zz over
  // the buoyant overburden; P_zz over W (with the drag)
  std::vector<double> z, shear_balance, weight_balance, vertical_balance;
  std::vector<double> fluid_stress;  // tau_f averaged over the frames, smoothed as the layers' stress
  // Largest |balance - 1| over the checked layers: free of glued grains (fixed_fraction <= 0.01) and,
  // for the weight, carrying at least `min_overburden` of the largest overburden of those layers.
  double shear_balance_error = nan, weight_balance_error = nan, vertical_balance_error = nan;
  std::size_t layers_checked = 0;
  // Flux: mean, and the second half of the frames' mean minus the first's over its standard error.
  double flux = nan, flux_drift_sigma = nan;
  double flux_inefficiency = nan;  // frames per independent sample of the flux (compare_halves)
};

// The summary.json object "transport" (docs/summary_keys.md); NaN as null.
nlohmann::json transport_json(const TransportMetrics& m);

class TransportAccumulator {
 public:
  // Per frame: its fluid profile (summed) and its flux.
  void add(const Snapshot& s);
  bool present() const { return frames_ > 0; }
  // The checks, from the fields averaged over the same frames. `gravity_z` is g~_z (the buoyant
  // gravity's bed-normal component, negative downwards); NaN skips the weight balance. `gravity_x`
  // is g~_x (along the slope), which a fluid at rest needs for its x balance (NaN skips it).
  TransportMetrics metrics(const Fields& f, double gravity_x, double gravity_z, double min_overburden = 0.05) const;
  // The overburden's bins in a fluid at rest (a flowing fluid bins on its own grid's nodes).
  static constexpr double kStillBin = 0.1;

 private:
  std::vector<double> z_faces_, stress_sum_;
  // per fluid node (or kStillBin bin at rest): the grains' mass and drag
  std::vector<double> z_nodes_, mass_sum_, drag_x_sum_, drag_z_sum_;
  double top_stress_ = 0, area_ = 0;
  bool flowing_ = false;  // the first frame carried a flowing fluid's profile
  bool drag_ = true;      // every frame carried the drag
  std::size_t frames_ = 0;
  std::vector<double> flux_;
};

}  // namespace demcheck
