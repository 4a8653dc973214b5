// SPDX-License-Identifier: MIT
// Initial packings from a seed: random sequential addition (non-overlapping, jams near solid
// fraction 0.38 in 3D and an area fraction of 0.55 in 2D) or a lattice (denser, ordered).
#pragma once
#include <cstdint>
#include <random>
#include <functional>
#include <string>
#include <vector>

#include "core/geometry/box.hpp"

namespace demcheck {

// Portable uniform doubles in [0, 1) from a 64-bit Mersenne Twister (the standard distributions
// are not specified bit for bit across library versions).
class Random {
 public:
  explicit Random(std::uint64_t seed) : rng_(seed) {}
  double uniform() { return static_cast<double>(rng_() >> 11) * 0x1.0p-53; }
  double normal();  // Box-Muller, standard normal
 private:
  std::mt19937_64 rng_;
  bool have_spare_ = false;
  double spare_ = 0;
};

struct PackingRequest {
  std::vector<double> radii;   // particles to place, in this order
  Vec3 lo, hi;                 // region for the centres' admissible range (see place_*)
  std::string method = "random";
  int dimension = 3;
  bool fill = false;           // place as many as fit (radii is then a generator pool; the radii
                               // actually placed are returned through `placed_radii`); a filled
                               // lattice divides each periodic axis evenly (no wider seam)
  // When set, a centre x of a particle of radius r is used only if admissible(x, r): a grain
  // must not start in contact with a wall (a drum's cylinder, a plane through the region).
  std::function<bool(const Vec3&, double)> admissible;
};

// Places particles in [lo, hi] (open axes: the whole particle inside; periodic axes of `box`:
// centres anywhere, overlaps checked through the periodic images). Returns the centres; with
// `fill` the result may be shorter than radii. Throws std::runtime_error naming the numbers when
// the request cannot be met.
std::vector<Vec3> place_particles(const Box& box, const PackingRequest& req, Random& rng,
                                  const std::vector<Vec3>& obstacles = {},
                                  const std::vector<double>& obstacle_radii = {},
                                  std::vector<double>* placed_radii = nullptr);

}  // namespace demcheck
