// SPDX-License-Identifier: MIT
// Viscous drag and torque of each free grain against the imposed affine flow of a sheared
// suspension (physics.md §3.3; the sphere Stokes coefficients, disks as sphere-equivalent):
//   U(z) = gdot (z - z_mid) e_x,   Omega_f = +gdot/2 e_y   (half the vorticity, (curl U)_y = gdot)
//   F_i = -3 pi eta_f d_i (v_i - U(z_i)),   T_i = -pi eta_f d_i^3 (w_i - Omega_f)
// gdot and z_mid follow the cell: between glued walls, the drive's mean shear rate and the
// midpoint of the walls' centres of mass (U then equals the walls' velocities -/+ gdot H/2 at
// them); under Lees-Edwards, the box's shear rate and the box's centre. The term reads v at the
// half step (explicit, as LAMMPS's fix viscous), so it is stable for dt gamma < 2 with
// gamma = 3 pi eta d / m (translation) or pi eta d^3 / I (rotation); the build refuses
// dt gamma_max > 0.5, the contact guard's margin.
// With a start time t0 (`viscous_drag: {viscosity: eta_f, from: t0}`) the drag acts from t0 on: a
// pressure-controlled cell then compacts dry under its wall first. Against the drag every volume
// change of the pack is slow (the grains' z motion is resisted like a Darcy flow): from a loose
// random packing at eta_f >= 0.1 the wall is still descending after 100 time units.
#pragma once
#include "core/forces/force_term.hpp"

namespace demcheck {

class ViscousDrag final : public ForceTerm {
 public:
  explicit ViscousDrag(double viscosity, double from = 0.0) : eta_(viscosity), from_(from) {}
  std::string name() const override { return "viscous_drag"; }
  void apply(System& sys) override;
  double viscosity() const { return eta_; }

 private:
  double eta_;
  double from_;
};

// The imposed flow at height z: U_x = gdot (z - z_mid); and gdot. Zero without a shear.
double affine_flow_x(const System& sys, double z);
double imposed_shear_rate(const System& sys);
// The largest relaxation rate of the drag over the free grains: max(3 pi eta d / m, pi eta d^3 / I).
double drag_rate_max(const System& sys, double viscosity);

}  // namespace demcheck
