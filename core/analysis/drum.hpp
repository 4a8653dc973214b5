// SPDX-License-Identifier: MIT
// Rotating-drum observables from x-z fields (averaged along the drum axis y): the dynamic angle
// of repose of the free surface, and profiles of phi, mu, Pe, M, the shear rate and the velocity
// along the surface on the line through the drum centre normal to the surface, from the surface
// down to the wall (the paper's "profiles across the flowing layer").
//
// Surface [CHOICE; the paper gives no procedure]: in every grid column within 0.6 R of the axis,
// the height where phi first reaches half the bulk phi (the 90th percentile of phi inside the
// drum), coming down from the top, linearly interpolated between cells; a least-squares line
// through those heights gives the angle. The flowing layer ends where the velocity along the
// surface changes sign: below it the bed turns with the drum.
#pragma once
#include <cstddef>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/analysis/fields.hpp"
#include "core/analysis/rheology.hpp"

namespace demcheck {

struct DrumGeometry {
  double center_x = 0, center_z = 0;  // the axis (along y) in the x-z plane
  double radius = 0;                  // inner radius of the cylinder
};

struct DrumProfilePoint {
  double depth = 0;  // distance below the surface line, along its normal
  double phi = 0, mu = 0, pe = 0, m = 0, gdot = 0, inertial = 0;
  double velocity_along = 0;  // mean velocity along the surface, positive downhill
  bool valid = false, closed = false;
};

struct DrumMetrics {
  double angle_deg = 0;         // dynamic angle of repose: |slope| of the surface line, degrees
  double slope = 0;             // dz/dx of the surface line
  double intercept = 0;         // its height at the axis, minus the axis height
  double bulk_phi = 0;          // the 90th-percentile phi the surface threshold is half of
  std::size_t surface_points = 0;
  double flowing_layer_depth = 0;  // first sign change of velocity_along from the surface; NaN if none
  std::vector<DrumProfilePoint> profile;  // every half grain diameter, surface to wall
};

// Throws std::invalid_argument when the fields are not gridded in x and z, or when fewer than 5
// columns show a surface (an empty or overfilled drum).
DrumMetrics drum_metrics(const Fields& f, const LocalRheology& r, const DrumGeometry& g);

nlohmann::json drum_json(const DrumMetrics& d, const DrumGeometry& g);

struct Scene;
// The drum of a scene: its cylinder wall, which must turn about y (analysis `drum: scene`).
// Throws std::invalid_argument when the scene has none, or more than one.
DrumGeometry drum_of_scene(const Scene& sc);

}  // namespace demcheck
