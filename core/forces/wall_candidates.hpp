// SPDX-License-Identifier: MIT
// Which particles can touch a wall until the neighbour list's next rebuild: the wall pass
// (core/forces/wall_pass.hpp) evaluates those alone, not every particle every step.
//
// The list is rebuilt before any particle has moved more than half its skin since the build
// (VerletList::needs_rebuild: 2 u_max + ... <= skin in the lab frame). A particle at distance
// h >= R + skin from the wall at the build is then at h - u >= R + skin / 2 > R afterwards
// (distance() is 1-Lipschitz for a plane and a cylinder), so it cannot touch while the wall's
// surface stays where it was. The set is collected at the first wall pass after each build (the
// build's own step, or the first after a restore, when particles may already have moved up to
// skin / 2 from the build's positions: so the set takes h < R + 1.5 skin, and a particle left out
// is at h - skin / 2 - skin / 2 >= R + skin / 2 later). A pass that finds the list changed
// collects the set anew and evaluates every particle; one that finds the surface moved evaluates
// every particle until the next build. A particle left out is apart, and its wall history is zero:
// the full pass at the collection cleared it.
//
// Not used where the lab-frame bound does not hold or the surface moves every step: a
// Lees-Edwards box (its skin test measures in the sheared frame), a compression, or a wall whose
// plane offset, axis or radius changed (a translating cylinder, a plane moved along its normal).
#pragma once
#include <cstdint>
#include <vector>

#include "core/system/system.hpp"

namespace demcheck::contact_pass {

class WallCandidates {
 public:
  // The particles (ascending) that can touch wall w this step, or null: evaluate every particle
  // (then the set for the next steps is collected from the current positions).
  const std::vector<std::uint32_t>* get(const System& s, std::size_t w) {
    if (sets_.size() != s.walls.size()) sets_.assign(s.walls.size(), Set{});
    Set& c = sets_[w];
    const Wall& wall = s.walls[w];
    const Key key = key_of(wall);
    if (c.version == s.list.version() && c.n == s.particles.size()) {
      if (c.usable && c.key == key) return &c.members;
      c.usable = false;  // the surface moved since the set was collected: full passes until the next build
      return nullptr;
    }
    const Particles& p = s.particles;
    const double reach = 1.5 * s.list.skin();
    c.members.clear();
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.is_free(i) && !(wall.distance(p.x[i]) >= p.radius[i] + reach)) c.members.push_back(static_cast<std::uint32_t>(i));
    c.version = s.list.version();
    c.key = key;
    c.n = p.size();
    c.usable = !s.box.lees_edwards && !s.compress.active() && s.neighbor_mode == NeighborMode::Verlet;
    return nullptr;
  }

 private:
  // What fixes the surface: the plane's normal and offset, the cylinder's axis, a point on it
  // and its radius (the point compared exactly: a rotation leaves it, a translation moves it).
  struct Key {
    Vec3 normal = Vec3::Zero(), point = Vec3::Zero();
    double offset = 0, radius = 0;
    bool operator==(const Key& o) const {
      return normal == o.normal && point == o.point && offset == o.offset && radius == o.radius;
    }
  };
  static Key key_of(const Wall& w) {
    Key k;
    k.normal = w.normal;
    if (w.shape == Wall::Shape::Plane) {
      k.offset = w.point.dot(w.normal);
    } else {
      k.point = w.point;
      k.radius = w.radius;
    }
    return k;
  }
  struct Set {
    std::vector<std::uint32_t> members;
    std::uint64_t version = ~std::uint64_t{0};
    Key key;
    std::size_t n = 0;
    bool usable = false;
  };
  std::vector<Set> sets_;
};

}  // namespace demcheck::contact_pass
