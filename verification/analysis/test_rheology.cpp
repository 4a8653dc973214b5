// SPDX-License-Identifier: MIT
// Local rheology numbers (core/analysis/rheology.hpp) on hand-built Fields: mu of imposed stress
// tensors, the derived numbers of physics.md §5.3 from chosen values, and the §5.4 masks.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include <Eigen/Geometry>

#include "core/analysis/rheology.hpp"

using namespace demcheck;

namespace {

// n cells with rho = 1, phi = 0.5, T = 1, isotropic unit contact stress, no kinetic stress.
Fields make_fields(int dim, std::size_t n) {
  Fields f;
  f.dimension = dim;
  f.grid.cells = {1, 1, int(n)};
  f.frames = 1;
  const Mat3 iso = dim == 2 ? Mat3(Eigen::Vector3d(1, 0, 1).asDiagonal()) : Mat3::Identity();
  f.rho.assign(n, 1.0);
  f.phi.assign(n, 0.5);
  f.velocity.assign(n, Vec3::Zero());
  f.grad_v.assign(n, Mat3::Zero());
  f.strain_rate.assign(n, Mat3::Zero());
  f.gdot.assign(n, 1.0);
  f.contact_stress.assign(n, iso);
  f.kinetic_stress.assign(n, Mat3::Zero());
  f.temperature.assign(n, 1.0);
  f.grad_T.assign(n, Vec3::Zero());
  f.samples.assign(n, 100.0);
  return f;
}

Mat3 diag(double a, double b, double c) { return Mat3(Eigen::Vector3d(a, b, c).asDiagonal()); }

// Rotation by theta about y: stays in the x-z flow plane of the 2D scenes.
Mat3 rot_y(double t) {
  Mat3 r;
  r << std::cos(t), 0, -std::sin(t), 0, 1, 0, std::sin(t), 0, std::cos(t);
  return r;
}

}  // namespace

// Diagonal 3D tensor in any order: mu = (P_max - P_min)/(P_max + P_min). Tolerance 1e-14: eigen-solver
// round-off of a few ulps on O(1) values.
TEST(Rheology, MuOfDiagonalStress3D) {
  EXPECT_NEAR(mohr_coulomb_mu(diag(3, 2, 1), 3), 0.5, 1e-14);
  EXPECT_NEAR(mohr_coulomb_mu(diag(1, 3, 2), 3), 0.5, 1e-14);
  EXPECT_NEAR(mohr_coulomb_mu(diag(2, 2, 2), 3), 0.0, 1e-14);
  EXPECT_NEAR(max_shear_stress(diag(1, 3, 2), 3), 1.0, 1e-14);
}

// R diag(P1, P2, P3) R^T for a generic rotation: mu of the diagonal values. Tolerance 1e-13: rotation
// and eigen-solver round-off, a few ulps of |P| ~ 10.
TEST(Rheology, MuOfRotatedStress3D) {
  const double p1 = 9.0, p2 = 5.0, p3 = 2.5;
  for (double angle : {0.3, 1.1, 2.9}) {
    const Mat3 r = Eigen::AngleAxisd(angle, Vec3(1, -2, 3).normalized()).toRotationMatrix();
    const Mat3 s = r * diag(p2, p3, p1) * r.transpose();
    EXPECT_NEAR(mohr_coulomb_mu(s, 3), (p1 - p3) / (p1 + p3), 1e-13) << angle;
  }
}

// 2D: a diagonal x-z tensor rotated in the flow plane, with a large yy entry that must be ignored
// and an antisymmetric xz part that symmetrisation removes. Tolerance 1e-14: O(1) round-off.
TEST(Rheology, MuOfRotatedStress2DIgnoresYy) {
  const double p1 = 3.0, p2 = 1.0;
  for (double theta : {0.0, 0.4, 0.785398, 1.3, 2.2}) {
    const Mat3 r = rot_y(theta);
    Mat3 s = r * diag(p1, 50.0, p2) * r.transpose();  // yy = 50 stays yy under a rotation about y
    ASSERT_DOUBLE_EQ(s(1, 1), 50.0);
    s(0, 2) += 0.3;  // antisymmetric part: P^c from a branch-vector sum need not be symmetric
    s(2, 0) -= 0.3;
    EXPECT_NEAR(mohr_coulomb_mu(s, 2), (p1 - p2) / (p1 + p2), 1e-14) << theta;
    EXPECT_NEAR(max_shear_stress(s, 2), (p1 - p2) / 2, 1e-14) << theta;
  }
  // The same tensor read as 3D does see yy: (50 - 1)/(50 + 1).
  EXPECT_NEAR(mohr_coulomb_mu(diag(3, 50, 1), 3), 49.0 / 51.0, 1e-14);
  EXPECT_NEAR(mohr_coulomb_mu(diag(3, 50, 1), 2), 0.5, 1e-14);
}

// Degenerate tensors: zero gives NaN, a pair summing to zero gives +inf (so the cell is invalid).
TEST(Rheology, MuOfDegenerateStress) {
  EXPECT_TRUE(std::isnan(mohr_coulomb_mu(Mat3::Zero(), 3)));
  EXPECT_TRUE(std::isinf(mohr_coulomb_mu(diag(1, 0, -1), 2)));
  EXPECT_NEAR(mohr_coulomb_mu(diag(1, 0, 0), 3), 1.0, 1e-15);  // the 0/0 pair is skipped
}

// Chosen values, 3D: d = 2 mm, rho_p = 2500, eta_f = 1e-3, gdot = 50, T = 0.01, P^c = diag(120,100,80)
// => P = 100, mu = 0.2, Pe = 1, M = 0.6, I = 0.5, I_nu = 5e-4, K = sqrt(0.2525), St = 500,
// lambda = sqrt2 d/(12 phi), fluidity 5, tau ratio 0.8, pressure ratio 4, P_xx/P_zz = 130/90.
// Tolerance 1e-12 relative: each value is a handful of rounded operations.
TEST(Rheology, DerivedNumbersFromChosenValues3D) {
  Fields f = make_fields(3, 1);
  f.diameter = 0.002;
  f.particle_density = 2500;
  f.phi[0] = 0.4;
  f.gdot[0] = 50;
  f.temperature[0] = 0.01;
  f.grad_T[0] = Vec3(0, 0, 3.0);
  f.contact_stress[0] = diag(120, 100, 80);
  f.kinetic_stress[0] = diag(10, 0, 10);
  RheologyOptions o;
  o.fluid_viscosity = 1e-3;
  const LocalRheology r = local_rheology(f, o);
  auto rel = [](double got, double want) { return std::abs(got - want) / std::abs(want); };
  EXPECT_LT(rel(r.pressure[0], 100), 1e-12);
  EXPECT_LT(rel(r.mu[0], 0.2), 1e-12);
  EXPECT_LT(rel(r.pe[0], 1.0), 1e-12);
  EXPECT_LT(rel(r.m[0], 0.6), 1e-12);
  EXPECT_LT(rel(r.inertial[0], 0.5), 1e-12);
  EXPECT_LT(rel(r.viscous[0], 5e-4), 1e-12);
  EXPECT_LT(rel(r.viscoinertial[0], std::sqrt(0.25 + 5 * 5e-4)), 1e-12);
  EXPECT_LT(rel(r.stokes[0], 500), 1e-12);
  EXPECT_LT(rel(r.mean_free_path[0], std::sqrt(2.0) * 0.002 / (12 * 0.4)), 1e-12);
  EXPECT_LT(rel(r.fluidity[0], 5.0), 1e-12);
  EXPECT_LT(rel(r.tau_ratio[0], 0.8), 1e-12);
  EXPECT_LT(rel(r.pressure_ratio[0], 4.0), 1e-12);
  EXPECT_LT(rel(r.pxx_over_pzz[0], 130.0 / 90.0), 1e-12);
  EXPECT_LT(rel(r.pxx_over_pzz_minus_cY[0], 130.0 / 90.0 - 0.98), 1e-12);
  EXPECT_TRUE(r.valid[0]);
  EXPECT_TRUE(r.closed[0]);  // Pe = 1 >= 0.49
}

// Chosen values, 2D: D = 2 so P = (Pxx + Pzz)/2 (the zero yy does not dilute it); lambda is the 2D
// form pi d/(12 sqrt2 phi). d = 1, rho_p = 4, gdot = 0.3, T = 0.25, P^c = diag(5, 0, 3):
// P = 4, mu = 0.25, Pe = 0.6, I = 0.3/sqrt(1) = 0.3, dry: I_nu = 0, K = I, St = +inf.
// Tolerance 1e-12 relative: a handful of rounded operations.
TEST(Rheology, DerivedNumbersFromChosenValues2DDry) {
  Fields f = make_fields(2, 1);
  f.particle_density = 4;
  f.phi[0] = 0.5;
  f.gdot[0] = 0.3;
  f.temperature[0] = 0.25;
  f.grad_T[0] = Vec3(0, 0, 0.1);
  f.contact_stress[0] = diag(5, 0, 3);
  const LocalRheology r = local_rheology(f);
  auto rel = [](double got, double want) { return std::abs(got - want) / std::abs(want); };
  EXPECT_LT(rel(r.pressure[0], 4.0), 1e-12);
  EXPECT_LT(rel(r.mu[0], 0.25), 1e-12);
  EXPECT_LT(rel(r.pe[0], 0.6), 1e-12);
  EXPECT_LT(rel(r.m[0], 0.4), 1e-12);
  EXPECT_LT(rel(r.inertial[0], 0.3), 1e-12);
  EXPECT_EQ(r.viscous[0], 0.0);
  EXPECT_EQ(r.viscoinertial[0], r.inertial[0]);
  EXPECT_TRUE(std::isinf(r.stokes[0]) && r.stokes[0] > 0);
  EXPECT_LT(rel(r.mean_free_path[0], M_PI / (12 * std::sqrt(2.0) * 0.5)), 1e-12);
  EXPECT_LT(rel(r.tau_ratio[0], 1.0 / (4 * 1 * 0.5 * 0.3)), 1e-12);
  EXPECT_TRUE(r.valid[0]);
}

// Closed iff Pe >= 0.49 or M >= 0.7, tested on both sides of each threshold (one ulp below). With
// d = 1 and T = 1, Pe is gdot exactly and M is |grad T| exactly.
TEST(Rheology, ClosedOpenAtThresholds) {
  const double below_pe = std::nextafter(0.49, 0.0), below_m = std::nextafter(0.7, 0.0);
  ASSERT_EQ(Vec3(0, 0, 0.7).norm(), 0.7);  // precondition: the norm of a single component is exact
  ASSERT_EQ(Vec3(0, 0, below_m).norm(), below_m);
  Fields f = make_fields(3, 6);
  const double gd[6] = {0.49, below_pe, 0.1, 0.1, below_pe, 0.49};
  const double gt[6] = {0.0, 0.0, 0.7, below_m, below_m, 0.7};
  for (int k = 0; k < 6; ++k) {
    f.gdot[k] = gd[k];
    f.grad_T[k] = Vec3(0, 0, gt[k]);
    f.contact_stress[k] = diag(1.3, 1, 0.7);
  }
  const LocalRheology r = local_rheology(f);
  ASSERT_EQ(r.pe[0], 0.49);
  ASSERT_EQ(r.m[2], 0.7);
  const bool want[6] = {true, false, true, false, false, true};
  for (int k = 0; k < 6; ++k) {
    EXPECT_TRUE(r.valid[k]) << k;
    EXPECT_EQ(r.closed[k], want[k]) << "cell " << k << " Pe " << r.pe[k] << " M " << r.m[k];
  }
  EXPECT_EQ(r.count_closed(), 3u);
}

// lambda < d: phi > sqrt2/12 = 0.11785 (3D) and phi > pi/(12 sqrt2) = 0.18512 (2D). So phi = 0.118 is
// kept in 3D, 0.1178 is cut; in 2D 0.1852 is kept and the rounded threshold 0.185 is (just) cut.
TEST(Rheology, MeanFreePathCut) {
  EXPECT_LT(mean_free_path(0.118, 1, 3), 1.0);
  EXPECT_GT(mean_free_path(0.1178, 1, 3), 1.0);
  EXPECT_LT(mean_free_path(0.1852, 1, 2), 1.0);
  EXPECT_GT(mean_free_path(0.185, 1, 2), 1.0);
  EXPECT_NEAR(mean_free_path(std::sqrt(2.0) / 12, 1, 3), 1.0, 1e-15);   // the threshold itself, 1 ulp
  EXPECT_NEAR(mean_free_path(M_PI / (12 * std::sqrt(2.0)), 1, 2), 1.0, 1e-15);
  EXPECT_TRUE(std::isinf(mean_free_path(0, 1, 3)));

  for (int dim : {2, 3}) {
    Fields f = make_fields(dim, 2);
    f.diameter = 0.5;  // the cut is lambda < d: scales with d, the phi threshold does not
    f.phi = dim == 3 ? std::vector<double>{0.118, 0.1178} : std::vector<double>{0.1852, 0.185};
    const LocalRheology r = local_rheology(f);
    EXPECT_TRUE(r.valid[0]) << dim;
    EXPECT_FALSE(r.valid[1]) << dim;
    EXPECT_FALSE(r.closed[1]) << dim;  // Pe = 0.5 >= 0.49, but rarefied cells are never closed
  }
}

// A cell no grain reached (rho = 0) is NaN everywhere and invalid; so is one with zero pressure.
TEST(Rheology, EmptyAndPressurelessCellsAreInvalid) {
  Fields f = make_fields(3, 3);
  f.rho[0] = 0;
  f.contact_stress[1] = Mat3::Zero();
  const LocalRheology r = local_rheology(f);
  EXPECT_TRUE(std::isnan(r.mu[0]) && std::isnan(r.pe[0]) && std::isnan(r.phi[0]));
  EXPECT_FALSE(r.valid[0]);
  EXPECT_FALSE(r.valid[1]);
  EXPECT_TRUE(r.valid[2]);
  EXPECT_EQ(r.count_valid(), 1u);
}

// A tensile principal contact stress (here diag(2, 1, -0.2) in 3D and diag(1, *, -0.1) in 2D)
// gives mu > 1 and makes the cell invalid; the same cell with the tension removed is valid.
TEST(Rheology, TensileContactStressIsInvalid) {
  for (int dim : {2, 3}) {
    Fields f = make_fields(dim, 2);
    Mat3 p = Mat3::Zero();
    p(0, 0) = dim == 3 ? 2.0 : 1.0;
    p(1, 1) = dim == 3 ? 1.0 : 0.0;
    p(2, 2) = dim == 3 ? -0.2 : -0.1;
    f.contact_stress[0] = p;
    p(2, 2) = 0.3;
    f.contact_stress[1] = p;
    const LocalRheology r = local_rheology(f);
    EXPECT_GT(r.mu[0], 1.0) << dim;
    EXPECT_FALSE(r.valid[0]) << dim;
    EXPECT_LT(r.mu[1], 1.0) << dim;
    EXPECT_TRUE(r.valid[1]) << dim;
  }
}

// A cell whose density is mostly glued grains is inside a rough wall: not valid (default 0.5).
TEST(Rheology, CellsInsideAWallAreInvalid) {
  Fields f = make_fields(2, 3);
  f.fixed_fraction = {0.0, 0.5, 0.51};
  const LocalRheology r = local_rheology(f);
  EXPECT_TRUE(r.valid[0]);
  EXPECT_TRUE(r.valid[1]);
  EXPECT_FALSE(r.valid[2]);
  RheologyOptions o;
  o.max_fixed_fraction = 1.0;
  EXPECT_TRUE(local_rheology(f, o).valid[2]);
}

TEST(Rheology, ConcatenateAppendsAndRejectsMismatch) {
  Fields f = make_fields(3, 2);
  f.gdot[1] = 0.2;
  const LocalRheology a = local_rheology(f), b = local_rheology(make_fields(3, 3));
  const LocalRheology c = concatenate({a, b});
  ASSERT_EQ(c.size(), 5u);
  EXPECT_EQ(c.valid.size(), 5u);
  EXPECT_EQ(c.pe[1], a.pe[1]);
  EXPECT_EQ(c.count_closed(), a.count_closed() + b.count_closed());
  RheologyOptions wet;
  wet.fluid_viscosity = 1;
  EXPECT_THROW(concatenate({a, local_rheology(f, wet)}), std::invalid_argument);
}

TEST(Rheology, SizeMismatchThrows) {
  Fields f = make_fields(3, 3);
  f.temperature.pop_back();
  EXPECT_THROW(local_rheology(f), std::invalid_argument);
}
