// SPDX-License-Identifier: MIT
// complete_from_scene (analyze.hpp): the one place that says what an analysis takes from the scene
// of the run (golden runs, validation against a regime, sweep members).
#include <cmath>

#include "core/analysis/analyze.hpp"
#include "core/scene/scene.hpp"

namespace demcheck {

void complete_from_scene(AnalyzeOptions& o, const Scene& sc) {
  if (o.drum_from_scene) o.drum = drum_of_scene(sc);
  // The drag's viscosity, the flowing (or resting) fluid's, or the lubricating liquid's.
  if (o.rheology.fluid_viscosity == 0)
    o.rheology.fluid_viscosity = sc.fluid_viscosity > 0 ? sc.fluid_viscosity
                                 : sc.fluid             ? sc.fluid->viscosity
                                 : sc.lubrication       ? sc.lubrication->viscosity
                                                        : 0.0;
  const double buoyant = sc.fluid ? 1.0 - sc.fluid->density / sc.particles.density : 1.0;
  if (sc.gravity && !std::isfinite(o.buoyant_gravity_z)) o.buoyant_gravity_z = sc.gravity->z() * buoyant;
  if (sc.gravity && !std::isfinite(o.buoyant_gravity_x)) o.buoyant_gravity_x = sc.gravity->x() * buoyant;
}

}  // namespace demcheck
