// SPDX-License-Identifier: MIT
// The fast path equals the reference path (design.md §7, after OpenMM): the cell + Verlet list
// finds exactly the contacts of the O(N^2) oracle, and the list-driven force loop gives the forces
// of the O(N^2) loop, on random polydisperse configurations: periodic, Lees-Edwards (at several
// image offsets), walls; 2D and 3D; linear and Hertz; with and without friction.
#include <gtest/gtest.h>

#include <cstdio>

#include <algorithm>
#include <set>

#include "core/integrate/verlet.hpp"
#include "verification/support/random_config.hpp"

using namespace demcheck;

namespace {

struct Case {
  const char* name;
  test::ConfigOptions o;
};

std::vector<Case> cases() {
  std::vector<Case> c;
  for (int dim : {2, 3})
    for (int kind = 0; kind < 4; ++kind) {
      test::ConfigOptions o;
      o.dimension = dim;
      o.n = dim == 3 ? 500 : 400;
      o.seed = 11 + dim * 7 + kind;
      o.periodic_z = kind != 1;
      o.lees_edwards = kind >= 2;
      o.le_offset = kind == 3 ? 0.37 : 0.0;  // set below relative to Lx
      o.hertz = kind == 1;
      o.friction = kind != 2;
      c.push_back({"", o});
    }
  return c;
}

std::set<Pair> contacts_in_list(const System& s) {
  std::set<Pair> out;
  const auto& p = s.particles;
  for (const Pair& q : s.list.pairs()) {
    const double rs = p.radius[q.first] + p.radius[q.second];
    if (s.box.separation(p.x[q.first], p.x[q.second]).squaredNorm() < rs * rs) out.insert(q);
  }
  return out;
}

}  // namespace

TEST(FastEqualsReference, ListHoldsExactlyTheOracleContacts) {
  for (const Case& c : cases()) {
    System s = test::random_system(c.o);
    if (c.o.lees_edwards) s.box.le_offset = c.o.le_offset * s.box.length.x();
    VelocityVerlet vv(s);
    vv.setup();
    const auto oracle = brute_force_contacts(s.box, s.particles.x, s.particles.radius);
    const std::set<Pair> want(oracle.begin(), oracle.end());
    ASSERT_GT(want.size(), s.particles.size() / 2) << "configuration too dilute to test anything";
    EXPECT_EQ(contacts_in_list(s), want) << "dim " << c.o.dimension << " seed " << c.o.seed;
    // The list must also stay exact while particles move within the skin: take steps and recheck.
    for (int k = 0; k < 40; ++k) vv.step();
    const auto later = brute_force_contacts(s.box, s.particles.x, s.particles.radius);
    EXPECT_EQ(contacts_in_list(s), std::set<Pair>(later.begin(), later.end()))
        << "after 40 steps, dim " << c.o.dimension << " seed " << c.o.seed;
  }
}

// The contact loop visits only VerletList::near(): every touching pair must be in it at every
// step, across its refilters and the list's rebuilds. The grains start apart on a lattice and move
// with the affine flow of a fast Lees-Edwards shear, so the shear across a pair is what brings
// neighbours into contact: a skin test that forgot it (the sheared frame's |s| (2 R + 2 u) term)
// misses contacts here.
TEST(FastEqualsReference, NearListHoldsEveryContactEveryStep) {
  long refilters = 0, builds = 0, steps = 0, touching = 0;
  for (Case c : cases()) {
    if (!c.o.lees_edwards) continue;
    c.o.phi = 0.2;  // room for the lattice
    System s = test::random_system(c.o);
    s.box.le_offset = c.o.le_offset * s.box.length.x();
    s.box.le_rate = 1.0;
    const double a = 1.25;  // spacing in a layer, above the largest diameter 1.2
    const int nx = int(s.box.length.x() / a), ny = c.o.dimension == 3 ? int(s.box.length.y() / a) : 1;
    const double zc = s.box.lo.z() + 0.5 * s.box.length.z();
    for (std::size_t i = 0; i < s.particles.size(); ++i) {
      const int ix = int(i) % nx, iy = (int(i) / nx) % ny, iz = int(i) / (nx * ny);
      // layers 1 d apart, every other one shifted by half a spacing: apart (but for a rare
      // pair of large grains), and the shear brings grains over each other
      s.particles.x[i] = Vec3((ix + 0.5 + 0.5 * (iz % 2)) * a, c.o.dimension == 3 ? (iy + 0.5) * a : 0.0, iz + 0.5);
      ASSERT_LT(s.particles.x[i].z(), s.box.length.z()) << "lattice does not fit";
      s.particles.v[i] = 0.02 * s.particles.v[i] + Vec3(s.box.le_rate * (s.particles.x[i].z() - zc), 0, 0);
      s.particles.omega[i].setZero();
    }
    VelocityVerlet vv(s);
    vv.setup();
    for (int k = 0; k < 1500; ++k) {
      vv.step();
      std::set<Pair> near;
      for (const std::uint32_t q : s.list.near()) near.insert(s.list.pairs()[q]);
      for (const Pair& q : brute_force_contacts(s.box, s.particles.x, s.particles.radius)) {
        ASSERT_TRUE(near.count(q)) << "pair " << q.first << "-" << q.second << " touches outside near() at step "
                                   << k << ", dim " << c.o.dimension << " seed " << c.o.seed;
        ++touching;
      }
    }
    refilters += s.list.near_refreshes();
    builds += s.list.builds();
    steps += 1500;
  }
  std::printf("%ld steps, %ld builds, %ld refilters, %ld contacts checked\n", steps, builds, refilters, touching);
  EXPECT_GT(touching, steps);          // contacts happen: there is something to miss
  EXPECT_LT(refilters, steps);         // the near list outlives a step
  EXPECT_GT(refilters, builds);        // and is refiltered between the list's builds
}

// Forces of the list-driven loop against the O(N^2) loop on the same state and histories. The two
// sum the same terms in a different order, so they agree to round-off: 1e-12 of the largest force.
TEST(FastEqualsReference, ForcesAndTorquesMatchTheQuadraticLoop) {
  for (const Case& c : cases()) {
    System s = test::random_system(c.o);
    if (c.o.lees_edwards) s.box.le_offset = c.o.le_offset * s.box.length.x();
    VelocityVerlet vv(s);
    vv.setup();
    for (int k = 0; k < 25; ++k) vv.step();  // grow some tangential history first
    // Both loops see the half-step velocities. Reference first: it reads the histories without
    // advancing them.
    s.scheme = ContactScheme::Lammps;
    vv.reference_forces();
    const auto fr = s.particles.f, tr = s.particles.torque;
    // Recompute the fast forces on the very same state: one more step would move particles, so
    // call the step's force pass through a fresh integrator sharing the system.
    auto fast = make_contact_forces(s);
    for (std::size_t i = 0; i < s.particles.size(); ++i) {
      s.particles.f[i].setZero();
      s.particles.torque[i].setZero();
    }
    fast->compute(s, nullptr);
    double fmax = 0;
    for (const Vec3& f : fr) fmax = std::max(fmax, f.norm());
    ASSERT_GT(fmax, 0);
    for (std::size_t i = 0; i < s.particles.size(); ++i) {
      EXPECT_LT((s.particles.f[i] - fr[i]).norm(), 1e-12 * fmax) << "particle " << i;
      EXPECT_LT((s.particles.torque[i] - tr[i]).norm(), 1e-12 * fmax) << "particle " << i;
    }
  }
}

// Whole trajectories: the Verlet list and the brute-force neighbour mode visit the same pairs in
// the same order, so 300 steps give bit-identical positions.
TEST(FastEqualsReference, TrajectoriesAreBitIdenticalToBruteForceNeighbours) {
  for (const Case& c : cases()) {
    System a = test::random_system(c.o), b = test::random_system(c.o);
    b.neighbor_mode = NeighborMode::BruteForce;
    VelocityVerlet va(a), vb(b);
    va.setup();
    vb.setup();
    for (int k = 0; k < 300; ++k) {
      va.step();
      vb.step();
    }
    EXPECT_GT(a.list.builds(), 1);
    for (std::size_t i = 0; i < a.particles.size(); ++i) {
      Vec3 xa = a.particles.x[i], xb = b.particles.x[i], va_ = a.particles.v[i], vb_ = b.particles.v[i];
      a.box.wrap(xa, va_);
      b.box.wrap(xb, vb_);
      ASSERT_EQ(xa, xb) << "particle " << i << " dim " << c.o.dimension << " seed " << c.o.seed;
    }
  }
}
