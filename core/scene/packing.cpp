// SPDX-License-Identifier: MIT
#include "core/scene/packing.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <unordered_map>

#include <fmt/format.h>

#include "core/model/damping.hpp"

namespace demcheck {

double Random::normal() {
  if (have_spare_) {
    have_spare_ = false;
    return spare_;
  }
  double u1 = uniform();
  while (u1 <= 0) u1 = uniform();
  const double u2 = uniform();
  const double r = std::sqrt(-2.0 * std::log(u1));
  spare_ = r * std::sin(2.0 * kPi * u2);
  have_spare_ = true;
  return r * std::cos(2.0 * kPi * u2);
}

namespace {

// A hash grid over placed particles for the overlap test.
class Grid {
 public:
  Grid(const Box& box, double cell, int dim) : box_(box), cell_(cell), dim_(dim) {}
  void insert(const Vec3& x, double r) {
    const std::size_t k = xs_.size();
    xs_.push_back(x);
    rs_.push_back(r);
    cells_[key(index(x))].push_back(k);
  }
  bool overlaps(const Vec3& x, double r) const {
    const auto c = index(x);
    const int ry = dim_ == 2 ? 0 : 1;
    for (long dz = -1; dz <= 1; ++dz)
      for (long dy = -ry; dy <= ry; ++dy)
        for (long dx = -1; dx <= 1; ++dx) {
          auto it = cells_.find(key({wrap(c[0] + dx, 0), wrap(c[1] + dy, 1), wrap(c[2] + dz, 2)}));
          if (it == cells_.end()) continue;
          for (std::size_t k : it->second) {
            const double s = r + rs_[k];
            if (box_.separation(x, xs_[k]).squaredNorm() < s * s) return true;
          }
        }
    return false;
  }

 private:
  std::array<long, 3> index(const Vec3& x) const {
    std::array<long, 3> c{};
    for (int a = 0; a < 3; ++a) c[a] = wrap(static_cast<long>(std::floor((x[a] - box_.lo[a]) / cell_)), a);
    return c;
  }
  long wrap(long k, int a) const {
    if (!box_.periodic[a]) return k;
    const long n = std::max(1L, static_cast<long>(std::floor(box_.length[a] / cell_)));
    // periodic cells of the full box width: the grid then has n cells, cell_ <= width/n
    return ((k % n) + n) % n;
  }
  static std::uint64_t key(const std::array<long, 3>& c) {
    return (static_cast<std::uint64_t>(c[0] & 0x1FFFFF) << 42) | (static_cast<std::uint64_t>(c[1] & 0x1FFFFF) << 21) |
           static_cast<std::uint64_t>(c[2] & 0x1FFFFF);
  }
  const Box& box_;
  double cell_;
  int dim_;
  std::vector<Vec3> xs_;
  std::vector<double> rs_;
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> cells_;
};

}  // namespace

std::vector<Vec3> place_particles(const Box& box, const PackingRequest& req, Random& rng,
                                  const std::vector<Vec3>& obstacles, const std::vector<double>& obstacle_radii,
                                  std::vector<double>* placed_radii) {
  double rmax = 0;
  for (double r : req.radii) rmax = std::max(rmax, r);
  for (double r : obstacle_radii) rmax = std::max(rmax, r);
  // Periodic axes use a cell that divides the box width, so that wrapped cells are exact.
  double cell = 2.0 * rmax;
  for (int a = 0; a < 3; ++a)
    if (box.periodic[a]) cell = std::max(cell, box.length[a] / std::max(1.0, std::floor(box.length[a] / (2.0 * rmax))));
  // The hash grid and the lattice count cells in integers: a domain of more than 1e9 grain
  // diameters along an axis would overflow them (found by verification/fuzz).
  for (int a = 0; a < 3; ++a)
    if (!(box.length[a] / cell <= 1e9))
      throw std::runtime_error(fmt::format("impossible packing: the domain is {:.3g} grain diameters along {}, more than "
                                           "the 1e9 a packing can index",
                                           box.length[a] / cell, "xyz"[a]));
  Grid grid(box, cell, req.dimension);
  for (std::size_t k = 0; k < obstacles.size(); ++k) grid.insert(obstacles[k], obstacle_radii[k]);

  auto range = [&](int a, double r, double& lo, double& hi) {
    if (req.dimension == 2 && a == 1) { lo = hi = 0.0; return; }
    if (box.periodic[a] && req.lo[a] <= box.lo[a] && req.hi[a] >= box.lo[a] + box.length[a]) {
      lo = box.lo[a]; hi = box.lo[a] + box.length[a];
    } else {
      lo = req.lo[a] + r; hi = req.hi[a] - r;
    }
  };
  std::vector<Vec3> out;
  out.reserve(req.radii.size());
  if (req.method == "lattice") {
    double s[3] = {2.0 * rmax * (1.0 + 1e-9), 2.0 * rmax * (1.0 + 1e-9), 2.0 * rmax * (1.0 + 1e-9)};
    double lo[3], hi[3];
    long n[3];
    double sites_d = 1.0;
    for (int a = 0; a < 3; ++a) {
      range(a, rmax, lo[a], hi[a]);
      const bool per = box.periodic[a] && hi[a] - lo[a] >= box.length[a];
      const double na = (req.dimension == 2 && a == 1) ? 1.0 : std::floor((hi[a] - lo[a]) / s[a]) + (per ? 0 : 1);
      n[a] = na >= 1 ? static_cast<long>(na) : 0;  // na <= 1e9 + 1 (checked above): the cast is exact
      if (req.fill && per && n[a] >= 1) s[a] = box.length[a] / double(n[a]);  // no seam wider than a step
      sites_d *= double(n[a]);
    }
    if (req.fill) {  // every site, as far as the pool goes
      for (long iz = 0; iz < n[2]; ++iz)
        for (long iy = 0; iy < n[1]; ++iy)
          for (long ix = 0; ix < n[0] && out.size() < req.radii.size(); ++ix) {
            const Vec3 x(lo[0] + ix * s[0], req.dimension == 2 ? 0.0 : lo[1] + iy * s[1], lo[2] + iz * s[2]);
            const double r = req.radii[out.size()];
            if ((req.admissible && !req.admissible(x, r)) || grid.overlaps(x, r)) continue;
            grid.insert(x, r);
            if (placed_radii) placed_radii->push_back(req.radii[out.size()]);
            out.push_back(x);
          }
      return out;
    }
    // Only as many sites as particles are ever visited; the count is capped so it cannot overflow.
    const long sites = static_cast<long>(std::min(sites_d, 9e18));
    if (static_cast<std::size_t>(sites) < req.radii.size())
      throw std::runtime_error(fmt::format(
          "impossible packing: a lattice of spacing {:.4g} holds {} sites in the region, {} particles asked for; "
          "enlarge the domain or lower the count", s[0], sites, req.radii.size()));
    for (long iz = 0; iz < n[2] && out.size() < req.radii.size(); ++iz)
      for (long iy = 0; iy < n[1] && out.size() < req.radii.size(); ++iy)
        for (long ix = 0; ix < n[0] && out.size() < req.radii.size(); ++ix)
        {
          const Vec3 x(lo[0] + ix * s[0], req.dimension == 2 ? 0.0 : lo[1] + iy * s[1], lo[2] + iz * s[2]);
          if (!req.admissible || req.admissible(x, req.radii[out.size()])) out.push_back(x);
        }
    if (out.size() < req.radii.size())
      throw std::runtime_error(fmt::format(
          "impossible packing: the lattice of spacing {:.4g} holds {} sites clear of the walls, {} particles asked "
          "for; enlarge the domain or lower the count", s[0], out.size(), req.radii.size()));
    (void)rng;
    return out;
  }
  // Filling a band: give each candidate fewer tries and skip the ones that do not fit.
  const std::size_t max_tries = req.fill ? 2000 : 20000;
  std::size_t misses = 0;
  for (std::size_t i = 0; i < req.radii.size(); ++i) {
    const double r = req.radii[i];
    double lo[3], hi[3];
    for (int a = 0; a < 3; ++a) range(a, r, lo[a], hi[a]);
    bool placed = false;
    for (std::size_t t = 0; t < max_tries && !placed; ++t) {
      Vec3 x;
      for (int a = 0; a < 3; ++a) x[a] = lo[a] + (hi[a] - lo[a]) * rng.uniform();
      if (req.admissible && !req.admissible(x, r)) continue;
      if (grid.overlaps(x, r)) continue;
      grid.insert(x, r);
      out.push_back(x);
      if (placed_radii) placed_radii->push_back(r);
      placed = true;
    }
    if (!placed) {
      if (req.fill) {
        if (++misses > 50) return out;
        continue;
      }
      double vol = 1;
      for (int a = 0; a < 3; ++a) vol *= (req.dimension == 2 && a == 1) ? 2.0 * rmax : req.hi[a] - req.lo[a];
      double solid = 0;
      for (std::size_t k = 0; k < i; ++k) solid += 4.0 / 3.0 * kPi * std::pow(req.radii[k], 3);
      throw std::runtime_error(fmt::format(
          "impossible packing: random sequential addition placed {} of {} particles (solid fraction {:.3f}) and "
          "found no room for the next after {} tries; it jams near 0.38 (3D) or 0.36 (2D, sphere-equivalent). "
          "Enlarge the domain, lower the count, or use packing: {{method: lattice}}",
          i, req.radii.size(), solid / vol, max_tries));
    }
  }
  return out;
}

}  // namespace demcheck
