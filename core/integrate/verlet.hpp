// SPDX-License-Identifier: MIT
// Velocity Verlet with rotation (the LAMMPS fix nve/sphere scheme):
//   v += dt/2 F/m, w += dt/2 T/I, x += dt v     (glued particles: x += dt v_group)
//   rebuild the neighbour list if needed, forces at x(n+1)
//   v += dt/2 F/m, w += dt/2 T/I
// The last line may be deferred to the next step's first pass (step's defer_kick).
#pragma once
#include <memory>
#include <vector>

#include "core/forces/contacts.hpp"
#include "core/io/snapshot.hpp"
#include "core/system/system.hpp"

namespace demcheck {

class VelocityVerlet {
 public:
  explicit VelocityVerlet(System& sys);

  // Wrap particles, build the neighbour list and compute the forces of the initial state
  // (tangential histories are not advanced by this set-up call, as in LAMMPS).
  void setup(std::vector<SnapshotContact>* collect = nullptr);
  // One step. With `collect`, the contacts of the new state are appended to it. With
  // `defer_kick`, the particles' second half kick is left pending: the next step does it in its
  // first pass (the same bits, one pass over the arrays fewer), and until then v and omega are the
  // half-step values. Call complete_kick() before anything reads them.
  void step(std::vector<SnapshotContact>* collect = nullptr, bool defer_kick = false);
  // The pending second half kick, if any: afterwards the state is the step's end.
  void complete_kick();
  bool kick_pending() const { return kick_pending_; }
  // Forces of the current state from the plain O(N^2) loop (reference path), for tests.
  void reference_forces();

  System& system() { return sys_; }

 private:
  // `estimated`: the first pass filled v_force (the Consistent scheme), which a wrap must redo.
  void refresh_neighbors(bool force, bool estimated = false);
  template <bool Fused, bool Consistent>
  void first_pass();
  void compute_forces(std::vector<SnapshotContact>* collect, bool zeroed = false);
  void step_overdamped(std::vector<SnapshotContact>* collect);
  void advance_boundaries(double dt);
  void finish_step(double half_dt);

  System& sys_;
  std::unique_ptr<ContactForces> contacts_;
  bool kick_pending_ = false;
};

}  // namespace demcheck
