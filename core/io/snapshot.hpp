// SPDX-License-Identifier: MIT
// The one data type every producer (reference core, LAMMPS dumps, external H5MD files) hands to the
// analysis: time, box, particles, contacts. It holds what coarse-graining needs and nothing more.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "core/geometry/vec.hpp"

namespace demcheck {

struct SnapshotBox {
  Vec3 lo = Vec3::Zero();          // lower corner
  Vec3 length = Vec3::Ones();      // edge lengths (in 2D the y edge is the slab thickness)
  bool periodic[3] = {false, false, false};
  double le_offset = 0.0;          // Lees-Edwards: x shift of the image above z (0 when unused)
  double le_velocity = 0.0;        // Lees-Edwards: x velocity of the image above z (gdot * Lz)
  // Axis of the Lees-Edwards gradient: 2 (z, the core's), or 1 (y) for a LAMMPS 2D box's xy tilt as
  // read, before lammps_xy_to_xz maps it to the core's x-z plane.
  int le_gradient = 2;
};

struct SnapshotContact {
  std::int64_t i = 0, j = 0;       // particle ids; j < 0 marks a wall contact (j = -1 - wall index)
  Vec3 force = Vec3::Zero();       // force on i from j (j gets minus this)
  Vec3 branch = Vec3::Zero();      // x_i - x_j, minimum image; for walls x_i - contact point
  double overlap = 0.0;            // delta > 0
};

// The horizontally averaged fluid of the sediment-transport scenes (core/fluid/rans1d.hpp): its
// grid, velocity at the nodes and shear stress at the faces between them, and the imposed stress.
struct FluidProfile {
  std::vector<double> z, u, stress;  // stress[k] at (z[k] + z[k+1]) / 2
  double top_stress = 0.0;
  bool empty() const { return z.empty(); }
};

// The contact stress's profile along z averaged over the steps between two frames, sampled in the
// run (core/system/stress_sampler.hpp), so that impacts shorter than the frame interval are all
// seen. Bin k spans [lo + k bin, lo + (k + 1) bin]; its value is the mean over the `samples`
// sampled steps of sum_c f_c (x) b_c times the fraction of the branch segment of contact c inside
// the bin (force times length; the layer's P^c divides by its volume). `outside` is the mean number
// of contacts a sample had partly outside the bins (above an open top, or below the box).
struct StressProfile {
  double lo = 0.0, bin = 0.0;
  std::vector<Mat3> value;
  std::int64_t samples = 0;
  double outside = 0.0;
  bool empty() const { return value.empty(); }
};

struct Snapshot {
  std::int64_t step = 0;
  double time = 0.0;
  int dimension = 3;               // 2: motion confined to x-z
  SnapshotBox box;
  std::vector<std::int64_t> id;
  std::vector<Vec3> position, velocity, omega;
  std::vector<double> radius, mass;
  std::vector<std::uint8_t> fixed; // 1 for glued/wall particles whose motion is prescribed
  std::vector<SnapshotContact> contacts;
  std::vector<Vec3> fluid_force;   // optional: the fluid's drag on each grain (no buoyancy); empty without a fluid
  FluidProfile fluid;              // optional, empty unless the fluid flows
  StressProfile contact_stress;    // optional (output.contact_stress), empty unless sampled

  std::size_t size() const { return id.size(); }
};

}  // namespace demcheck
