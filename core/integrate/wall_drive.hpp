// SPDX-License-Identifier: MIT
// The boundary drive of the shear cells (physics.md 3.2): a glued wall held at constant confining
// pressure, and a constant mean shear rate as the gap between the two walls changes.
//   pressure:   M_w dv_z/dt = F_z(grains on the wall) - side P A, integrated with the same half
//               kicks as the grains (velocity Verlet), the force from the previous force pass;
//   shear rate: v_x(bottom) = -gdot H / 2, v_x(top) = +gdot H / 2, H = z_top - z_bottom.
#pragma once
#include "core/system/system.hpp"

namespace demcheck {

// Half kick of the pressure-controlled groups' z velocities with their current contact force.
void kick_walls(System& s, double half_dt);
// Re-sets the driven walls' x velocities from the current gap.
void apply_shear_drive(System& s);
// Advances the groups' reference heights by dt v_z.
void advance_walls(System& s, double dt);
// Glued grains take their group's current velocity (no-op without a controlled or driven wall).
void sync_glued_velocities(System& s);
// The gap H of the shear drive (0 when there is none).
double drive_gap(const System& s);

}  // namespace demcheck
