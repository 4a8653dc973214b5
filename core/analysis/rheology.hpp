// SPDX-License-Identifier: MIT
// Local rheology numbers of Pähtz et al., PRL 123, 048001 (2019), per grid cell of a Fields
// (physics.md §5.3-5.4). Every vector has one entry per cell, in the Fields' cell order.
//
// Conventions: stress is compressive-positive; in 2D the flow plane is x-z, so only the x-z 2x2
// block of a tensor enters mu and ||tau^c||; gravity and gradients are along z (P_xx / P_zz).
#pragma once
#include <cstddef>
#include <vector>

#include "core/analysis/fields.hpp"

namespace demcheck {

struct RheologyOptions {
  double fluid_viscosity = 0;  // eta_f (Pa s in SI); 0 = dry flow
  double closed_pe = 0.49;     // closed symbol: Pe >= closed_pe or M >= closed_m   [PAPER]
  double closed_m = 0.7;
  double c_Y = 0.98;           // yield value of P_xx/P_zz (finite-size effect, Clark et al. 2018) [PAPER]
  // A cell whose density is more than this share glued grains is inside a rough wall, not flow
  // [CHOICE: the paper analyses the flow between its glued walls].
  double max_fixed_fraction = 0.5;
};

// Per-cell local numbers. Cells with rho = 0 hold NaN everywhere and are never valid.
struct LocalRheology {
  int dimension = 3;            // D
  double diameter = 1;          // d
  double particle_density = 1;  // rho_p
  RheologyOptions options;      // what made it (thresholds used by `closed`)

  std::vector<double> phi;              // solid volume fraction (copied from Fields)
  std::vector<double> gdot;             // shear rate (copied from Fields)
  std::vector<double> mu;               // Mohr-Coulomb friction coefficient of P^c
  std::vector<double> pe;               // Pe = gdot d / sqrt(T)
  std::vector<double> m;                // M = d |grad T| / T
  std::vector<double> inertial;         // I = gdot d / sqrt(P^c / rho_p)
  std::vector<double> viscous;          // I_nu = eta_f gdot / P^c (0 when dry)
  std::vector<double> viscoinertial;    // K = sqrt(I^2 + 5 I_nu)
  std::vector<double> stokes;           // St = rho_p gdot d^2 / eta_f (+inf whenever dry, eta_f = 0)
  std::vector<double> mean_free_path;   // lambda(phi)
  std::vector<double> pressure;         // P^c = tr(P^c) / D
  std::vector<double> pxx_over_pzz;     // P_xx / P_zz of the total stress P = P^c + P^k
  std::vector<double> pxx_over_pzz_minus_cY;
  std::vector<double> fluidity;         // gdot d / (mu sqrt(T))  (Zhang & Kamrin rescaled fluidity)
  std::vector<double> tau_ratio;        // ||tau^c|| / (rho_p d sqrt(T) gdot)
  std::vector<double> pressure_ratio;   // P^c / (rho_p T)
  std::vector<bool> valid;              // finite core numbers, rho > 0 and lambda < d
  std::vector<bool> closed;             // valid and (Pe >= closed_pe or M >= closed_m)

  std::size_t size() const { return mu.size(); }
  std::size_t count_valid() const;
  std::size_t count_closed() const;
};

// Mohr-Coulomb mu = max_{i,j} |P_i - P_j| / |P_i + P_j| over the principal values of the
// symmetrised stress; 2D: only the x-z block's two values. NaN when a pair sums to zero.
double mohr_coulomb_mu(const Mat3& stress, int dimension);

// Largest principal shear stress (P_max - P_min) / 2 of the symmetrised stress (2D: x-z block).
double max_shear_stress(const Mat3& stress, int dimension);

// lambda(phi): 3D sqrt(2) d / (12 phi); 2D (spheres confined to a plane) pi d / (12 sqrt(2) phi).
double mean_free_path(double phi, double diameter, int dimension);

LocalRheology local_rheology(const Fields& f, const RheologyOptions& opt = {});

// Appends the cells of `more` to `into` (several simulations pooled as one point set). Throws
// std::invalid_argument when the dimension or the closed-point thresholds differ.
void append(LocalRheology& into, const LocalRheology& more);

// Cells of several LocalRheology (time blocks, simulations) one after another; the scalars and
// options are those of the first (they must agree: throws std::invalid_argument otherwise).
LocalRheology concatenate(const std::vector<LocalRheology>& parts);

}  // namespace demcheck
