// SPDX-License-Identifier: MIT
// A glued base must hold the grains above it: no gap between its grains that a free grain could
// pass. The lattice base (walls[k].packing: lattice) guarantees it; random sequential addition in
// a thin 2D band does not (a grain of the bedload regime fell through one 1.5 d thick at t = 300).
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "core/scene/build.hpp"
#include "core/scene/scene.hpp"

namespace demcheck {
namespace {

std::string base_scene(const std::string& wall) {
  return R"(scene: base
dimension: 2
domain: {size: [40, 30], periodic: [x]}
particles: {shape: sphere, count: 390, diameter: {mean: 1.0, spread: 0.2}, seed: 11,
            packing: {method: lattice, region: {lo: [0, 3.1], hi: [40, 18.5]}}}
contact: {normal: {law: linear, stiffness: 2618, restitution: 0.9}}
walls: [)" + wall + R"(]
time: {dt_over_tc: 0.02, duration: 1}
)";
}

// The widest opening of the base seen from above: the largest x interval (on the periodic circle)
// that no glued grain's shadow [x - r, x + r] covers. A free grain of diameter d needs at least d.
double widest_opening(const System& s) {
  std::vector<std::pair<double, double>> shadows;
  const double lx = s.box.length.x();
  for (std::size_t i = 0; i < s.particles.size(); ++i) {
    if (s.particles.is_free(i)) continue;
    const double x = s.particles.x[i].x(), r = s.particles.radius[i];
    shadows.push_back({x - r, x + r});
    shadows.push_back({x - r + lx, x + r + lx});  // the periodic image, for the seam
  }
  std::sort(shadows.begin(), shadows.end());
  double widest = 0, reach = shadows.front().second;
  for (const auto& [a, b] : shadows) {
    if (a > reach && a <= shadows.front().first + lx) widest = std::max(widest, a - reach);  // the seam too
    reach = std::max(reach, b);
  }
  return widest;
}

double smallest_free_diameter(const System& s) {
  double d = 1e9;
  for (std::size_t i = 0; i < s.particles.size(); ++i)
    if (s.particles.is_free(i)) d = std::min(d, 2.0 * s.particles.radius[i]);
  return d;
}

TEST(GluedBase, ALatticeBaseLeavesNoOpeningAGrainCanPass) {
  const System s = build_system(load_scene_text(base_scene("{type: glued, side: bottom, thickness: 2.5, packing: lattice}"), "b"));
  // Rows at spacing 2 r_max = 1.2 with the period divided evenly (40 / 33 = 1.2121): a gap between
  // neighbours is at most 1.2121 - 2 r_min = 1.2121 - 0.8 = 0.41, half the smallest grain.
  std::size_t glued = 0;
  for (std::size_t i = 0; i < s.particles.size(); ++i) glued += s.particles.is_free(i) ? 0 : 1;
  EXPECT_EQ(glued, 2u * 33u);  // two rows (centres at 0.6 and 1.8 of the 2.5 band) of 33
  const double opening = widest_opening(s), dmin = smallest_free_diameter(s);
  EXPECT_LT(opening, 0.42);
  EXPECT_LT(opening, 0.6 * dmin) << "opening " << opening << ", smallest grain " << dmin;
  // The rows are not graded: their grains span the size distribution (d in [0.8, 1.2]), not only
  // the pool's largest (a first version took those, 1.13-1.2 d: a smooth, ordering base).
  double rmin = 1e9, rmax = 0;
  for (std::size_t i = 0; i < s.particles.size(); ++i)
    if (!s.particles.is_free(i)) rmin = std::min(rmin, s.particles.radius[i]), rmax = std::max(rmax, s.particles.radius[i]);
  EXPECT_LT(rmin, 0.45);
  EXPECT_GT(rmax, 0.55);
}

TEST(GluedBase, ARandomThinBaseHasOpenings) {
  // The can-fail side of the measure above: the sequential-addition base 1.5 d thick of the
  // bedload regime's first reference (seed 11) leaves an opening wider than grains it holds.
  const System s = build_system(load_scene_text(base_scene("{type: glued, side: bottom, thickness: 1.5}"), "b"));
  EXPECT_GT(widest_opening(s), smallest_free_diameter(s));
}

}  // namespace
}  // namespace demcheck
