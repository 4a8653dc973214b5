// SPDX-License-Identifier: MIT
// The kinetic stress and the strain rate (verification.md section 4, physics.md 5.1-5.3):
//  - an affine velocity field has T = 0 to round-off at every kernel width, where the fluctuation
//    about the field-point mean would give T = gdot^2 w^2 / D;
//  - affine shear plus a Maxwellian of known T0 gives T0 within statistical error at every width
//    from 0.5 d to 5 d;
//  - the strain rate (no 1/2) and gdot of an imposed linear field are exact, 2D and 3D.
#include <gtest/gtest.h>

#include <random>

#include "core/analysis/coarse_grain.hpp"
#include "verification/analysis/cg_test_util.hpp"

using namespace demcheck;
using namespace demcheck::test;

namespace {

// Grains at random positions with v = U + G^T x exactly (G(a, b) = d_a v_b), velocities of the
// Lees-Edwards images consistent with it (le_velocity = G(z, x) Lz).
Snapshot affine(int dimension, const Mat3& G, const Vec3& U, unsigned seed, double le_offset = 0.0) {
  SnapOptions o;
  o.dimension = dimension;
  o.n = dimension == 3 ? 1500 : 600;
  o.length = dimension == 3 ? Vec3(12, 11, 13) : Vec3(30, 1.0, 26);
  o.le_offset = le_offset;
  o.le_velocity = G(2, 0) * o.length.z();
  o.contact_cut = 0;
  o.seed = seed;
  Snapshot s = random_snapshot(o);
  for (std::size_t i = 0; i < s.size(); ++i) s.velocity[i] = U + G.transpose() * s.position[i];
  return s;
}

Mat3 shear(double rate) {
  Mat3 G = Mat3::Zero();
  G(2, 0) = rate;  // v_x = rate * z
  return G;
}

}  // namespace

// T = 0 for affine shear at every width; the naive estimate gdot^2 w^2 / D is 1e10 times larger
// than the tolerance, so the test cannot pass with the fluctuation taken at the field point.
// Tolerance 1e-12 (gdot L)^2: round-off of sums of v^2 ~ (gdot L)^2 over a few thousand terms.
TEST(KineticStress, AffineShearHasZeroTemperatureAtEveryWidth) {
  for (int dim : {2, 3})
    for (double w : {0.5, 1.0, 2.0, 5.0}) {
      const double rate = 0.7;
      const Snapshot s = affine(dim, shear(rate), Vec3(0.3, 0, -0.1), 11, 2.9);
      for (auto axes : {std::array<bool, 3>{false, false, true}, std::array<bool, 3>{true, false, true}}) {
        CoarseGrainOptions o;
        o.grid = full_grid(s, axes, w, 1.0);
        const Fields f = coarse_grain({s}, o);
        const double scale = std::pow(rate * s.box.length.z(), 2);
        const double naive = rate * rate * w * w / dim;
        ASSERT_GT(naive, 1e8 * 1e-12 * scale);
        std::size_t checked = 0;
        for (std::size_t k = 0; k < f.temperature.size(); ++k) {
          if (!std::isfinite(f.temperature[k])) continue;
          ++checked;
          EXPECT_LT(std::fabs(f.temperature[k]), 1e-12 * scale) << "D = " << dim << ", w = " << w << ", cell " << k;
        }
        EXPECT_GT(checked, f.temperature.size() / 2) << "D = " << dim << ", w = " << w;
      }
    }
}

// The strain rate of v = U + G^T x: eps = G + G^T exactly (the paper's, no 1/2), and
// gdot = sqrt(sum eps^d_ab eps^d_ab / 2). For simple shear gdot = |du/dz|; for planar extension
// v = (e x, -e z), eps = diag(2e, -2e) and gdot = 2e. Tolerance 1e-12 relative: round-off.
TEST(StrainRate, ExactForImposedLinearFields2D) {
  Mat3 ext = Mat3::Zero();
  ext(0, 0) = 0.2;
  ext(2, 2) = -0.2;
  Mat3 mixed = Mat3::Zero();
  mixed(0, 0) = 0.1, mixed(2, 0) = 0.5, mixed(0, 2) = -0.15, mixed(2, 2) = 0.05;
  for (const auto& [G, gdot] : {std::pair{shear(0.6), 0.6}, std::pair{ext, 0.4}, std::pair{mixed, -1.0}}) {
    const Snapshot s = affine(2, G, Vec3(0.1, 0, 0.2), 21);
    Snapshot bounded = s;
    bounded.box.periodic[2] = false;  // a general G is not Lees-Edwards-consistent: no z images
    bounded.box.le_velocity = 0;
    CoarseGrainOptions o;
    o.grid = full_grid(bounded, {true, false, true}, 1.5, 2.0);
    bounded.box.periodic[0] = false;  // nor x images for the extensional part
    const Fields f = coarse_grain({bounded}, o);
    const Mat3 eps = G + G.transpose();
    const double tr = eps(0, 0) + eps(2, 2);
    double n2 = 0;
    for (int a : {0, 2})
      for (int b : {0, 2}) n2 += std::pow(eps(a, b) - (a == b ? tr / 2 : 0.0), 2);
    const double expected = gdot > 0 ? gdot : std::sqrt(n2 / 2);
    std::size_t checked = 0;
    for (std::size_t k = 0; k < f.gdot.size(); ++k) {
      if (!std::isfinite(f.gdot[k])) continue;
      ++checked;
      EXPECT_LT((f.strain_rate[k] - eps).cwiseAbs().maxCoeff(), 1e-12) << k;
      EXPECT_NEAR(f.gdot[k], expected, 1e-12) << k;
    }
    EXPECT_GT(checked, f.gdot.size() / 2);
  }
}

TEST(StrainRate, ExactForImposedLinearFields3D) {
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  Mat3 G;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) G(a, b) = u(rng);
  Snapshot s = affine(3, G, Vec3(0.2, -0.1, 0.3), 23);
  for (int a = 0; a < 3; ++a) s.box.periodic[a] = false;
  s.box.le_velocity = 0;
  s.box.le_offset = 0;
  CoarseGrainOptions o;
  o.grid = full_grid(s, {true, true, true}, 1.2, 1.5);
  const Fields f = coarse_grain({s}, o);
  const Mat3 eps = G + G.transpose();
  const Mat3 dev = eps - eps.trace() / 3 * Mat3::Identity();
  const double expected = std::sqrt(dev.squaredNorm() / 2);
  std::size_t checked = 0;
  for (std::size_t k = 0; k < f.gdot.size(); ++k) {
    if (!std::isfinite(f.gdot[k])) continue;
    ++checked;
    EXPECT_LT((f.grad_v[k] - G).cwiseAbs().maxCoeff(), 1e-12) << k;
    EXPECT_NEAR(f.gdot[k], expected, 1e-12) << k;
    EXPECT_LT(std::fabs(f.temperature[k]), 1e-12) << k;
  }
  EXPECT_GT(checked, f.gdot.size() / 2);
}

// Affine shear plus an isotropic Maxwellian of variance T0 per component. Pooled over the cells
// (mass-weighted), T estimates T0 from about N D F independent squares (N grains, F frames), so
// its relative standard error is sqrt(2 / (N D F)); the test allows 4 of those at every width.
// The same data through the field-point fluctuation would exceed T0 by gdot^2 w^2 / D = 4.5 T0
// at w = 5 d.
TEST(KineticStress, MaxwellianTemperatureIsRecoveredAtEveryWidth) {
  const double T0 = 0.01, rate = 0.06;
  for (int dim : {2, 3}) {
    std::vector<Snapshot> frames;
    std::mt19937_64 rng(99);
    std::normal_distribution<double> g(0.0, std::sqrt(T0));
    for (unsigned fr = 0; fr < 4; ++fr) {
      Snapshot s = affine(dim, shear(rate), Vec3::Zero(), 40 + fr, 1.7 * fr);
      for (auto& v : s.velocity) v += Vec3(g(rng), dim == 3 ? g(rng) : 0.0, g(rng));
      frames.push_back(s);
    }
    const double n = double(frames[0].size()) * dim * frames.size();
    const double tol = 4 * std::sqrt(2 / n);
    for (double w : {0.5, 1.0, 2.0, 5.0})
      for (auto axes : {std::array<bool, 3>{false, false, true}, std::array<bool, 3>{true, false, true}}) {
        CoarseGrainOptions o;
        o.grid = full_grid(frames[0], axes, w, std::max(1.0, w));
        const Fields f = coarse_grain(frames, o);
        double sum = 0, mass = 0;
        for (std::size_t k = 0; k < f.temperature.size(); ++k)
          if (std::isfinite(f.temperature[k])) sum += f.temperature[k] * f.rho[k], mass += f.rho[k];
        ASSERT_GT(mass, 0);
        EXPECT_NEAR(sum / mass / T0, 1.0, tol) << "D = " << dim << ", w = " << w << (axes[0] ? " (x-z grid)" : " (layers)");
      }
  }
}
