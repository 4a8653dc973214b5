// SPDX-License-Identifier: MIT
// Hand-built Fields with chosen local numbers, for the fits and yield tests: 2D, d = 1, rho_p = 1,
// T = 1, so Pe = gdot, M = |grad T|, and P^c = diag(P (1 + mu), 0, P (1 - mu)) has Mohr-Coulomb mu and
// pressure P (then I = Pe / sqrt(P)). No coarse-graining involved.
#pragma once
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "core/analysis/rheology.hpp"

namespace demcheck::test {

struct Point {
  double pe, mu, m;
  double phi = 0.5;       // > 0.185: lambda < d in 2D
  double pressure = 1.0;
  double kxx = 0, kzz = 0;  // kinetic stress diagonal (enters only P_xx/P_zz)
};

inline Fields synthetic_fields(const std::vector<Point>& pts) {
  Fields f;
  const std::size_t n = pts.size();
  f.dimension = 2;
  f.grid.cells = {1, 1, int(n)};
  f.frames = 1;
  f.rho.assign(n, 1.0);
  f.velocity.assign(n, Vec3::Zero());
  f.grad_v.assign(n, Mat3::Zero());
  f.strain_rate.assign(n, Mat3::Zero());
  f.temperature.assign(n, 1.0);
  f.samples.assign(n, 100.0);
  for (const Point& p : pts) {
    f.phi.push_back(p.phi);
    f.gdot.push_back(p.pe);
    f.grad_T.push_back(Vec3(0, 0, p.m));
    f.contact_stress.push_back(Mat3(Vec3(p.pressure * (1 + p.mu), 0, p.pressure * (1 - p.mu)).asDiagonal()));
    f.kinetic_stress.push_back(Mat3(Vec3(p.kxx, 0, p.kzz).asDiagonal()));
  }
  return f;
}

inline LocalRheology synthetic(const std::vector<Point>& pts, const RheologyOptions& o = {}) {
  return local_rheology(synthetic_fields(pts), o);
}

// Uniform [0, 1) and standard normal (Box-Muller) from raw 64-bit draws: the same numbers on every
// standard library (std::*_distribution output is implementation-defined).
inline double uniform(std::mt19937_64& rng) { return double(rng() >> 11) * 0x1.0p-53; }
inline double gaussian(std::mt19937_64& rng) {
  const double u1 = uniform(rng), u2 = uniform(rng);
  return std::sqrt(-2.0 * std::log(1.0 - u1)) * std::cos(6.283185307179586 * u2);
}

}  // namespace demcheck::test
