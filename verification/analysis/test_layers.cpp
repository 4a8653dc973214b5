// SPDX-License-Identifier: MIT
// Layers of variable thickness (core/analysis/layers.hpp, physics.md §2.6): the coarse-graining's
// exact identities hold on them as on equal cells, the grains' sphere slices give each grain's
// volume back, and the rule cuts each layer where it holds its solid.
#include <gtest/gtest.h>

#include <cmath>

#include "core/analysis/coarse_grain.hpp"
#include "core/analysis/layers.hpp"
#include "core/scene/packing.hpp"
#include "verification/analysis/cg_test_util.hpp"

using namespace demcheck;
using namespace demcheck::test;

namespace {

// Random increasing edges from lo to hi, thicknesses drawn in [0.1, 3] (the last one whatever is left).
std::vector<double> random_edges(double lo, double hi, unsigned seed) {
  demcheck::Random rng(seed);
  std::vector<double> e{lo};
  while (e.back() + 3.1 < hi) e.push_back(e.back() + 0.1 + 2.9 * rng.uniform());
  e.push_back(hi);
  return e;
}

struct LayerCase {
  const char* name;
  int dimension;
  bool periodic_z;
  double le_offset;
};
const LayerCase kLayerCases[] = {
    {"3D, bounded z", 3, false, 0.0},
    {"2D, bounded z", 2, false, 0.0},
    {"3D, Lees-Edwards", 3, true, 2.3},
    {"2D, periodic z", 2, true, 0.0},
};

}  // namespace

// Sum over the layers of rho (and P^c) times the layer's volume equals the total mass (and the
// virial sum_c f_c (x) b_c): the identities of the equal cells (test_coarse_grain.cpp), for the
// same reason (each grain's kernel, and each branch's line integral, is split between cells in
// closed form), whatever the cells' thicknesses. Tolerance 1e-12 relative, as there.
TEST(Layers, MassAndVirialIntegralsAreExactOnLayersOfVariableThickness) {
  for (const LayerCase& c : kLayerCases)
    for (double w : {0.1, 0.5, 1.5}) {
      SnapOptions so;
      so.dimension = c.dimension;
      so.n = c.dimension == 3 ? 300 : 150;
      if (c.dimension == 2) so.length = Vec3(14, 1.0, 12);
      so.periodic[2] = c.periodic_z;
      so.le_offset = c.le_offset;
      so.le_velocity = c.le_offset != 0 ? 0.9 : 0.0;
      so.seed = 7;
      const Snapshot s = random_snapshot(so);
      ASSERT_GT(s.contacts.size(), 50u) << c.name;
      GridSpec g = full_grid(s, {false, false, true}, w, 1.0);
      if (!c.periodic_z) {  // a bounded axis: the grid holds every kernel whole
        g.lo.z() -= g.cutoff * w + 1.0;
        g.hi.z() += g.cutoff * w + 1.0;
      }
      g.z_edges = random_edges(g.lo.z(), g.hi.z(), 11);
      g.cells[2] = int(g.z_edges.size()) - 1;
      CoarseGrainOptions o;
      o.grid = g;
      const Fields f = coarse_grain({s}, o);
      const double area = s.box.length.x() * s.box.length.y();
      double mass = 0, mass_cg = 0;
      for (std::size_t i = 0; i < s.size(); ++i) mass += s.mass[i];
      Mat3 virial = Mat3::Zero(), integral = Mat3::Zero();
      for (const auto& ct : s.contacts) virial += ct.force * ct.branch.transpose();
      for (std::size_t k = 0; k < f.rho.size(); ++k) {
        const double v = area * (g.z_edges[k + 1] - g.z_edges[k]);
        mass_cg += f.rho[k] * v;
        integral += f.contact_stress[k] * v;
      }
      EXPECT_NEAR(mass_cg / mass, 1.0, 1e-12) << c.name << ", w = " << w;
      EXPECT_LT((integral - virial).cwiseAbs().maxCoeff(), 1e-12 * virial.cwiseAbs().maxCoeff()) << c.name << ", w = " << w;
      // the layers' centres are the middles of their edges
      for (std::size_t k = 0; k < f.rho.size(); ++k)
        EXPECT_DOUBLE_EQ(g.center(k).z(), 0.5 * (g.z_edges[k] + g.z_edges[k + 1]));
    }
}

TEST(Layers, BadEdgesAreRefused) {
  SnapOptions so;
  so.seed = 3;
  const Snapshot s = random_snapshot(so);
  GridSpec g = full_grid(s, {false, false, true}, 0.5, 1.0);
  CoarseGrainOptions o;
  o.grid = g;
  o.grid.z_edges = {g.lo.z(), g.lo.z() + 1, g.hi.z()};  // 2 layers, but cells[2] says otherwise
  EXPECT_THROW(CoarseGrainer{o}, std::invalid_argument);
  o.grid.cells[2] = 2;
  EXPECT_NO_THROW(CoarseGrainer{o});
  o.grid.z_edges = {g.lo.z(), g.hi.z() + 1, g.hi.z()};  // not increasing
  EXPECT_THROW(CoarseGrainer{o}, std::invalid_argument);
}

// Each grain's slices add up to its volume: sum_j phi_j * bin_j * L_x L_y = sum_i 4/3 pi r_i^3,
// for grains anywhere in the region (bins cut their spheres at every height). Tolerance 1e-12.
TEST(Layers, SphereSlicesGiveEachGrainsVolume) {
  SnapOptions so;
  so.seed = 5;
  const Snapshot s = random_snapshot(so);
  const double lo = s.box.lo.z() - 1, hi = s.box.lo.z() + s.box.length.z() + 1, bin = 0.037;
  SolidProfile p(lo, hi, bin);
  p.add(s);
  double volume = 0, sum = 0;
  for (std::size_t i = 0; i < s.size(); ++i) volume += 4.0 / 3.0 * M_PI * std::pow(s.radius[i], 3);
  for (std::size_t j = 0; j < p.bins(); ++j)
    sum += p.phi(j) * (std::min(hi, lo + double(j + 1) * bin) - (lo + double(j) * bin)) * s.box.length.x() * s.box.length.y();
  EXPECT_NEAR(sum / volume, 1.0, 1e-12);
}

// The rule on a bed (dense, phi ~ 0.5, below z = 8) under a dilute layer: every layer but the
// last holds the solid it is cut at (to one fine bin), is no thinner than min and no thicker than
// max, and only the layers that reach max hold less. The dense layers are then about solid / phi
// thick and the empty ones max thick.
TEST(Layers, EachLayerHoldsItsSolidWithinTheBounds) {
  Snapshot s;
  s.dimension = 3;
  s.box.lo = Vec3(0, 0, 0);
  s.box.length = Vec3(10, 10, 30);
  demcheck::Random rng(9);
  const auto grain = [&](double zlo, double zhi) {
    s.position.push_back(Vec3(10 * rng.uniform(), 10 * rng.uniform(), zlo + (zhi - zlo) * rng.uniform()));
    s.radius.push_back(0.4 + 0.2 * rng.uniform());
  };
  // phi = N (4/3 pi <r^3>) / (100 * 8): about 0.5 for N = 750 over z in [0.5, 8.5]
  for (int i = 0; i < 750; ++i) grain(0.5, 8.5);
  for (int i = 0; i < 20; ++i) grain(9, 20);
  for (std::size_t i = 0; i < s.position.size(); ++i) s.id.push_back(std::int64_t(i));
  s.velocity.assign(s.position.size(), Vec3::Zero());
  s.mass.assign(s.position.size(), 1.0);
  const double bin = 0.025;
  SolidProfile p(0, 30, bin);
  p.add(s);
  LayerRule rule;  // solid 0.125, min 0.1, max 5
  const std::vector<double> e = p.edges(rule, 1.0);
  ASSERT_GE(e.size(), 3u);
  EXPECT_EQ(e.front(), 0.0);
  EXPECT_EQ(e.back(), 30.0);
  const auto solid = [&](double a, double b) {  // integral of phi over [a, b], from the fine bins
    double sum = 0;
    for (std::size_t j = 0; j < p.bins(); ++j) {
      const double z1 = j * bin, z2 = std::min(30.0, z1 + bin);
      if (z1 >= a - 1e-12 && z2 <= b + 1e-12) sum += p.phi(j) * (z2 - z1);
    }
    return sum;
  };
  std::size_t dense = 0;
  for (std::size_t k = 0; k + 2 < e.size(); ++k) {  // all but the last layer
    const double h = e[k + 1] - e[k], held = solid(e[k], e[k + 1]);
    EXPECT_GE(h, rule.min - 1e-9) << "layer " << k;
    EXPECT_LE(h, rule.max + bin) << "layer " << k;
    if (h < rule.max - 1e-9) {
      EXPECT_GE(held, rule.solid - 1e-12) << "layer " << k;
      // cut at the first fine bin that reached it: one bin less held less (unless min held it back)
      if (h > rule.min + bin) {
        EXPECT_LT(solid(e[k], e[k + 1] - bin), rule.solid) << "layer " << k;
      }
    }
    if (e[k + 1] < 8 && e[k] > 1) {
      ++dense;
      EXPECT_NEAR(h, rule.solid / 0.5, 0.15) << "layer " << k << " (phi = " << held / h << ")";
    }
  }
  EXPECT_GT(dense, 20u);
  EXPECT_GE(e[e.size() - 1] - e[e.size() - 2], rule.min);
  // above the grains (z > 21) every layer is max thick but for the last
  for (std::size_t k = 0; k + 2 < e.size(); ++k)
    if (e[k] > 21) {
      EXPECT_NEAR(e[k + 1] - e[k], rule.max, bin) << "layer " << k;
    }
}
