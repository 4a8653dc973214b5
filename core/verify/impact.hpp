// SPDX-License-Identifier: MIT
// One collision, run through the real core (System + VelocityVerlet): two particles head-on or
// oblique along x, or one particle onto a plane wall at z = 0. The measurement the analytic
// suite and the error-against-run-time tables are built on.
#pragma once
#include <vector>

#include "core/system/system.hpp"

namespace demcheck {

struct ImpactSetup {
  ContactModel model;
  ContactScheme scheme = ContactScheme::Consistent;
  Shape shape = Shape::Sphere;
  double r1 = 0.5, rho1 = 1.0, r2 = 0.5, rho2 = 1.0;
  bool wall = false;            // particle 1 onto the plane z = 0 (normal +z); r2, rho2 unused
  double normal_speed = 1.0;    // approach speed along the line of centres (> 0)
  double tangential_speed = 0;  // particle 1's initial velocity across the normal (along x for walls, y for pairs)
  Vec3 omega1 = Vec3::Zero(), omega2 = Vec3::Zero();
  Vec3 gravity = Vec3::Zero();  // none unless set
  double dt = 0;
  double phase = 0.37;          // contact starts this fraction of a step after a step boundary
  bool keep_curve = false;
};

struct ImpactResult {
  Vec3 v1, v2, omega1, omega2;  // after separation
  Vec3 n = Vec3::UnitX();       // line of centres (unit, from 2 to 1 at first contact; +z for walls)
  double t_contact = 0;         // contact duration, ends interpolated to delta = 0
  double max_overlap = 0, max_force = 0;
  long steps = 0;
  double wall_seconds = 0;
  bool separated = false;
  struct Sample { double t, delta, fn; };
  std::vector<Sample> curve;
};

ImpactResult run_impact(const ImpactSetup& setup);

// Normal restitution of an impact: -(relative normal velocity after) / (before).
double normal_restitution(const ImpactSetup& setup, const ImpactResult& r);

}  // namespace demcheck
