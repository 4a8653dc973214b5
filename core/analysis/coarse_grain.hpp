// SPDX-License-Identifier: MIT
// Coarse-graining of a Snapshot stream into time-averaged continuum Fields (core/analysis/fields.hpp).
//
//   rho(r)   = sum_i m_i phi(r - r_i)                       phi: the product of AxisKernel cell
//   P^c(r)   = sum_c f_c (x) b_c int_0^1 phi(r - r_i + s b_c) ds    weights on the gridded axes and
//   P^k(r)   = sum_i m_i v'_i (x) v'_i phi(r - r_i)                 1/L on the others
//
// with f_c the force on grain i, b_c = x_i - x_j (wall contacts: x_i - contact point), compressive
// positive. The fluctuation v'_i is taken against the mean field at the grain's position, as
// Artoni & Richard (PRE 91, 032202, 2015) prescribe, so that T does not grow with the kernel width:
// per cell, the mean field is the kernel-weighted least-squares linear fit V(r_i) = a + B (r_i - r)
// over the grains in the kernel (and over all averaged frames). The fit is exact for an affine
// field, so an affine shear has T = 0 to round-off at every width, where the fluctuation about the
// field-point mean V(r) would give T = gdot^2 w^2 / D. Its slope B is the velocity gradient
// (d_a V_b = B_ab). The residual sum is divided by its expected value per unit variance,
// sum w - tr(A^-1 Q) (A, Q: the fit's normal matrix with weights w and w^2), the weighted analogue
// of Bessel's correction, so that T is unbiased even when few grains sit inside the kernel.
//
// A frame that carries a contact stress profile sampled in the run (core/system/stress_sampler.hpp)
// takes P^c from it on a grid along z alone: the same line integral, averaged over every sampled
// step since the last frame, each bin's tensor spread uniformly over its height (exact for the
// bins a segment spans whole; a segment's two end bins place its ends to within one bin).
//
// Periodic axes wrap the kernel; under Lees-Edwards the image above z is shifted by the offset in x
// and moves with +le_velocity in x. In 2D (motion in x-z) densities are per unit volume of the slab
// of thickness box y edge, and phi is 2/3 of the area fraction (the paper's convention).
#pragma once
#include <vector>

#include "core/analysis/fields.hpp"
#include "core/analysis/kernel.hpp"
#include "core/io/snapshot.hpp"

namespace demcheck {

struct CoarseGrainOptions {
  GridSpec grid;
  double particle_density = 0.0;  // rho_p; 0: total mass / total sphere volume of the free grains
  double diameter = 0.0;          // d; 0: mean diameter of the free grains
  bool include_fixed = true;      // fixed (glued) grains count in rho, phi and P^k
  // A frame with a contact stress profile sampled in the run (Snapshot::contact_stress) gives P^c
  // from it instead of its contact list, when the grid has no x or y axis (the profile is along z).
  bool use_profile = true;
};

class CoarseGrainer {
 public:
  explicit CoarseGrainer(const CoarseGrainOptions& opt);

  // Adds one frame. Throws std::invalid_argument when the frame does not fit the grid (dimension,
  // a gridded axis outside the box on a periodic axis, y gridded in 2D).
  void add(const Snapshot& s);
  // Adds the sums of another grainer with the same options (time blocks -> total), `weight` times
  // (a block drawn twice by a bootstrap resample counts twice, frames included).
  void merge(const CoarseGrainer& other, double weight = 1.0);

  Fields fields() const;          // the time average over every frame added
  double frames() const { return frames_; }
  // Frames whose P^c came from their sampled profile, and the samples those profiles averaged.
  double profile_frames() const { return profile_frames_; }
  double profile_samples() const { return profile_samples_; }
  // Whether a frame of this grid would take its P^c from its profile.
  bool uses_profile(const Snapshot& s) const;

 private:
  struct Cell {
    Eigen::Matrix4d A = Eigen::Matrix4d::Zero();      // sum w c c^T, c = (1, r_i - r)
    Eigen::Matrix4d Q = Eigen::Matrix4d::Zero();      // sum w^2 c c^T
    Eigen::Matrix<double, 4, 3> Y = Eigen::Matrix<double, 4, 3>::Zero();  // sum w c v^T
    Mat3 vv = Mat3::Zero();                           // sum w v v^T
    Mat3 pc = Mat3::Zero();                           // contact stress sum
    double volume = 0.0;                              // sum of grain volumes times the kernel
    double fixed_mass = 0.0;                          // sum w over fixed grains
  };

  void add_grain(const Vec3& x, const Vec3& v, double mass, double volume, bool fixed, const Snapshot& s);
  void add_contact(const Vec3& xi, const Vec3& branch, const Vec3& force, const Snapshot& s);
  // The sampled profile's bins, each a uniform density of its tensor over its height.
  void add_profile(const StressProfile& p, const Snapshot& s);

  CoarseGrainOptions opt_;
  AxisKernel kernel_[3];
  std::vector<Cell> cells_;
  double frames_ = 0;  // frames added, counted with the merge weights
  double profile_frames_ = 0, profile_samples_ = 0;
  int dimension_ = 0;
  double mass_sum_ = 0.0, sphere_volume_sum_ = 0.0, diameter_sum_ = 0.0;
  double free_count_ = 0;
  Vec3 box_lo_ = Vec3::Zero(), box_length_ = Vec3::Ones();  // of the last frame (for grad T)
  bool box_periodic_[3] = {false, false, false};
};

// Every frame of `frames` through one grainer.
Fields coarse_grain(const std::vector<Snapshot>& frames, const CoarseGrainOptions& opt);

}  // namespace demcheck
