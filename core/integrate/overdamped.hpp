// SPDX-License-Identifier: MIT
// Overdamped dynamics: the eta_f -> infinity limit of a sheared suspension (physics.md §3.4), no
// particle inertia (St -> 0). Every free grain moves with the imposed flow plus the velocity at
// which the Stokes drag balances its contact force and torque:
//   v_i = U(z_i) + F_i / (3 pi eta_f d_i),   w_i = Omega_f + T_i / (pi eta_f d_i^3)
// and x_i += dt v_i (explicit Euler, forces at x(n)). Glued walls keep their prescribed motion
// and the pressure wall its own equation (core/integrate/wall_drive.hpp). The contact dashpots
// are off [CHOICE]: the drag is the dissipation, and an explicit dashpot stiffer than the drag
// would make the scheme unstable. The build refuses dt past 0.5 of the fastest contact relaxation
// rate, max(2 k_n, (7/2) k_t) / (3 pi eta_f d_min) (two grains pressing on each other through
// the drag of both).
#pragma once

namespace demcheck {

struct System;

// One step; the forces of the current positions must be in f and torque (VelocityVerlet::setup).
void overdamped_velocities(System& s);

// The fastest relaxation rate of a contact under overdamped dynamics.
double overdamped_rate_max(const System& s, double k_normal, double k_tangential);

}  // namespace demcheck
