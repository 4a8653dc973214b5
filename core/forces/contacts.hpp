// SPDX-License-Identifier: MIT
// Contact forces between particles (from the Verlet list) and between particles and flat walls.
#pragma once
#include <memory>
#include <vector>

#include "core/io/snapshot.hpp"

namespace demcheck {

struct System;

class ContactForces {
 public:
  virtual ~ContactForces() = default;
  // Add contact forces and torques to sys.particles.f / .torque, update tangential histories, sum
  // the forces on rigid groups and walls. With `collect`, append every active contact.
  virtual void compute(System& sys, std::vector<SnapshotContact>* collect) = 0;
  // The same forces from the plain O(N^2) pair loop, histories untouched (the reference path).
  virtual void compute_reference(System& sys) = 0;
};

// The loop instantiated for the scene's (normal, tangential) combination.
std::unique_ptr<ContactForces> make_contact_forces(const System& sys);

}  // namespace demcheck
