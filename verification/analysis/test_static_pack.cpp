// SPDX-License-Identifier: MIT
// A pack under gravity, laterally periodic, on a flat plane wall (verification.md section 4 item 3).
//  - Any frame, at rest or not: the layer contact stress is what the contact forces imply,
//      P^c_zz(z) = (1/A) [ sum_i F^c_iz S(z - z_i) - sum_walls f_z S(z - z_contact) ],
//    S the kernel's survival function (the fraction of a grain's kernel above z), exactly.
//  - A settled crystal: P_zz(z) = g integral_z^inf rho dz' to 1e-3 of the base pressure wherever
//    the kernel does not reach the base contacts, and the base force equals the weight to 1e-4.
// Expected values come from the grain heights and contact forces with this file's own quadrature
// of the truncated Gaussian, independent of core/analysis/kernel.hpp.
#include <gtest/gtest.h>

#include <sstream>

#include "core/analysis/coarse_grain.hpp"
#include "core/integrate/run.hpp"
#include "core/scene/scene.hpp"

using namespace demcheck;

namespace {

// A random polydisperse pack dropped onto the base and caught mid-settling (t = 12).
const char* kRandomPack = R"(
scene: random-pack-2d
units: {length: d, density: rho_p, acceleration: g}
dimension: 2
domain: {size: [16, 30], periodic: [x]}
particles:
  shape: disk
  count: 160
  diameter: {mean: 1.0, spread: 0.2}
  seed: 3
  packing: {method: random, region: {lo: [0, 0.6], hi: [16, 30]}}
contact:
  normal: {law: linear, stiffness: 5000, restitution: 0.1}
  tangential: {law: history, friction: 0.5}
walls:
  - {type: plane, name: base, normal: [0, 1], point: [0, 0]}
forces:
  - {gravity: [0, -1]}
time: {dt_over_tc: 0.02, duration: 12}
output: {every: 12.0, contacts: true}
)";

// A triangular crystal of equal disks, 12 per row and 12 rows, on the base: every disk rests in a
// pocket of two below (or on the wall), so it settles without the slow rolling rearrangements of
// a random frictional pack, whose kinetic energy keeps bursting long after it looks at rest.
std::string crystal_scene() {
  std::ostringstream y;
  const int nx = 12, nz = 12;
  const double gap = 1.0 + 1e-6, row = std::sqrt(3.0) / 2.0;
  y << "scene: crystal-pack-2d\nunits: {length: d, density: rho_p, acceleration: g}\ndimension: 2\n"
    << "domain: {size: [" << nx * gap << ", 20], periodic: [x]}\nparticles:\n  shape: disk\n  list:\n";
  for (int k = 0; k < nz; ++k)
    for (int i = 0; i < nx; ++i)
      y << "    - {position: [" << (i + 0.5 * (k % 2) + 0.25) * gap << ", " << 0.5 + k * row * gap
        << "], radius: 0.5}\n";
  y << "contact:\n  normal: {law: linear, stiffness: 5000, restitution: 0.1}\n"
    << "  tangential: {law: history, friction: 0.5}\n"
    << "walls:\n  - {type: plane, name: base, normal: [0, 1], point: [0, 0]}\n"
    << "forces:\n  - {gravity: [0, -1]}\n"
    << "time: {dt_over_tc: 0.02, duration: 40}\noutput: {every: 40.0, contacts: true}\n";
  return y.str();
}

Snapshot last_frame(const std::string& text, const std::string& name) {
  Scene sc = load_scene_text(text, name);
  Snapshot last;
  RunOptions ro;
  ro.progress = false;
  ro.on_frame = [&](const Snapshot& s) { last = s; };
  run_scene(sc, ro);
  return last;
}

// Survival function of the truncated Gaussian kernel (sd w, cut at 3w).
double survival(double t, double w) {
  const double c = 3.0, e = std::erf(c / std::sqrt(2.0));
  const double tc = std::clamp(t, -c * w, c * w);
  return 0.5 - 0.5 * std::erf(tc / (std::sqrt(2.0) * w)) / e;
}

// Mean of sum_k q_k S(z - z_k) over the cell [a, b], by a 400-point midpoint rule (relative
// error ~ h^2 / (24 * 400^2 w^2) < 1e-7 here).
double cell_mean(const std::vector<std::pair<double, double>>& q, double a, double b, double w) {
  const int n = 400;
  double sum = 0;
  for (int j = 0; j < n; ++j) {
    const double z = a + (j + 0.5) * (b - a) / n;
    for (const auto& [zk, qk] : q) sum += qk * survival(z - zk, w);
  }
  return sum / n;
}

GridSpec layers(double zmax, double w) {
  GridSpec g;
  g.gridded = {false, false, true};
  g.lo = Vec3(0, 0, -0.5);
  g.hi = Vec3(0, 0, zmax + 3 * w + 1);
  g.cells = {1, 1, int(std::ceil((g.hi.z() - g.lo.z()) / 0.25))};
  g.width = Vec3::Constant(w);
  return g;
}

}  // namespace

TEST(StaticPack, ContactStressIsWhatTheContactForcesImply) {
  const Snapshot s = last_frame(kRandomPack, "random-pack-2d");
  ASSERT_GT(s.contacts.size(), 100u);
  std::vector<double> fz(s.size(), 0.0);
  std::vector<std::pair<double, double>> q;  // (height, force) terms of the identity
  double zmax = 0, scale = 0;
  for (const auto& c : s.contacts) {
    fz[c.i] += c.force.z();
    if (c.j >= 0) fz[c.j] -= c.force.z();
    else q.push_back({s.position[c.i].z() - c.branch.z(), -c.force.z()});
  }
  for (std::size_t i = 0; i < s.size(); ++i) {
    q.push_back({s.position[i].z(), fz[i]});
    zmax = std::max(zmax, s.position[i].z());
    scale += std::fabs(fz[i]);
  }
  const double area = s.box.length.x() * s.box.length.y();
  for (double w : {0.5, 1.0, 2.0}) {
    CoarseGrainOptions o;
    o.grid = layers(zmax, w);
    const Fields f = coarse_grain({s}, o);
    for (std::size_t k = 0; k < f.rho.size(); ++k) {
      const double a = o.grid.lo.z() + k * o.grid.spacing(2);
      const double expected = cell_mean(q, a, a + o.grid.spacing(2), w) / area;
      EXPECT_NEAR(f.contact_stress[k](2, 2), expected, 1e-6 * scale / area) << "w = " << w << ", z = " << a;
    }
  }
}

TEST(StaticPack, SettledCrystalCarriesItsWeight) {
  const Snapshot last = last_frame(crystal_scene(), "crystal-pack-2d");
  ASSERT_FALSE(last.contacts.empty());
  const double g = 1.0;

  // At rest: the kinetic energy per grain is far below m g d (else the test would be meaningless).
  double weight = 0, ke = 0, zmax = 0;
  for (std::size_t i = 0; i < last.size(); ++i) {
    weight += last.mass[i] * g;
    ke += 0.5 * last.mass[i] * last.velocity[i].squaredNorm();
    zmax = std::max(zmax, last.position[i].z());
  }
  ASSERT_LT(ke / weight, 1e-7) << "the pack has not come to rest";

  // Base force: the z force the wall contacts exert on the grains equals the weight.
  double base = 0;
  for (const auto& c : last.contacts)
    if (c.j < 0) base += c.force.z();
  EXPECT_NEAR(base / weight, 1.0, 1e-4);

  const double area = last.box.length.x() * last.box.length.y();
  for (double w : {0.5, 1.0, 2.0}) {
    CoarseGrainOptions o;
    o.grid = layers(zmax, w);
    const Fields f = coarse_grain({last}, o);
    const double p_base = weight / area;
    std::size_t checked = 0;
    for (std::size_t k = 0; k < f.rho.size(); ++k) {
      const double a = o.grid.lo.z() + k * o.grid.spacing(2), b = a + o.grid.spacing(2);
      if (a < 0.5 + 3 * w + 0.6) continue;  // the kernel reaches the base contacts (centres >= 0.4)
      std::vector<std::pair<double, double>> q;
      for (std::size_t i = 0; i < last.size(); ++i) q.push_back({last.position[i].z(), last.mass[i] * g});
      const double expected = cell_mean(q, a, b, w) / area;
      const double pzz = f.contact_stress[k](2, 2) + f.kinetic_stress[k](2, 2);
      EXPECT_NEAR(pzz, expected, 1e-3 * p_base) << "w = " << w << ", z = " << 0.5 * (a + b);
      ++checked;
    }
    EXPECT_GT(checked, 20u);
  }
}
