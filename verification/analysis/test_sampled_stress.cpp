// SPDX-License-Identifier: MIT
// P^c of layers from a contact stress profile sampled in the run (coarse_grain.hpp,
// core/system/stress_sampler.hpp) against P^c from the same frame's contact list.
//
// The bound. A contact c, force f on i and branch b (segment [z_i - b_z, z_i] of length L_c), gives
// the layer [a, b] the weight (1/L_c) integral g(z) dz over its segment, with g the layer's mean
// kernel weight, g(x) = (F(b - x) - F(a - x)) / (b - a). The profile spreads each bin's share
// uniformly over the bin: exact for the bins the segment covers whole; each of its (at most two)
// end bins holds a piece of length l < h whose mean of g is replaced by the bin's, off by at most
// h max|g'|, with weight l / L_c, and those weights sum to at most 1. With
// |g'(x)| = |W(a - x) - W(b - x)| / (b - a) <= W(0) / (b - a), W(0) = 1 / (sqrt(2 pi) w erf(c / sqrt 2)),
// every entry of the layer's P^c differs by at most
//   h W(0) / ((b - a) L_x L_y) * sum_c max_ab |f_a b_b|.
#include <gtest/gtest.h>

#include <cmath>

#include "core/analysis/coarse_grain.hpp"
#include "core/integrate/verlet.hpp"
#include "core/system/snapshot.hpp"
#include "core/system/stress_sampler.hpp"
#include "verification/support/random_config.hpp"

using namespace demcheck;

TEST(SampledStress, OneSampleGivesTheLayersTheFrameContactsStressToWithinItsBins) {
  for (const bool periodic : {false, true}) {
    test::ConfigOptions o;
    o.periodic_z = periodic;  // else plane walls at both ends of z: their contacts too
    System s = test::random_system(o);
    VelocityVerlet vv(s);
    vv.setup();
    std::vector<SnapshotContact> contacts;
    vv.step(&contacts);
    ASSERT_GT(contacts.size(), 200u);
    const double h = 1e-4;  // bins (1e5 of them): the bound is linear in h
    StressSampler sampler(s, h);
    sampler.add(s, contacts);
    Snapshot frame = take_snapshot(s);
    frame.contacts = contacts;
    frame.contact_stress = sampler.take();

    CoarseGrainOptions opt;
    opt.grid.gridded = {false, false, true};
    opt.grid.lo = s.box.lo;
    opt.grid.hi = s.box.lo + s.box.length;
    opt.grid.cells = {1, 1, 24};
    opt.grid.width = Vec3(1, 1, 0.4);
    CoarseGrainer sampled(opt);
    opt.use_profile = false;
    CoarseGrainer listed(opt);
    ASSERT_TRUE(sampled.uses_profile(frame));
    ASSERT_FALSE(listed.uses_profile(frame));
    sampled.add(frame);
    listed.add(frame);
    EXPECT_EQ(sampled.profile_frames(), 1.0);
    const Fields a = sampled.fields(), b = listed.fields();

    // The bound per layer, over the contacts whose segment (or a periodic image of it) comes
    // within the kernel's support (plus a bin) of the layer: no other contact reaches it.
    const double w = opt.grid.width.z(), cut = opt.grid.cutoff;
    const double w0 = 1.0 / (std::sqrt(2 * M_PI) * w * std::erf(cut / std::sqrt(2.0)));
    const double layer = opt.grid.spacing(2), lz = s.box.length.z();
    const double per_t = h * w0 / (layer * s.box.length.x() * s.box.length.y());
    std::vector<double> zi(s.particles.size());
    for (std::size_t i = 0; i < zi.size(); ++i) zi[s.particles.id[i]] = s.particles.x[i].z();
    double loosest = 0;
    for (int k = 0; k < opt.grid.cells[2]; ++k) {
      const double lo = opt.grid.edge(2, k) - cut * w - h, hi = opt.grid.upper(2, k) + cut * w + h;
      double sum_t = 0;
      for (const SnapshotContact& c : contacts) {
        double z1 = zi[c.i];
        if (periodic) z1 -= std::floor((z1 - s.box.lo.z()) / lz) * lz;
        const double z0 = z1 - c.branch.z();
        bool near = false;
        for (int image = periodic ? -1 : 0; image <= (periodic ? 1 : 0); ++image)
          near = near || (std::max(z0, z1) + image * lz >= lo && std::min(z0, z1) + image * lz <= hi);
        if (near) sum_t += (c.force * c.branch.transpose()).cwiseAbs().maxCoeff();
      }
      const double bound = per_t * sum_t;
      const double largest = b.contact_stress[k].cwiseAbs().maxCoeff();
      const double diff = (a.contact_stress[k] - b.contact_stress[k]).cwiseAbs().maxCoeff();
      EXPECT_LE(diff, bound) << (periodic ? "periodic z" : "walls") << ", layer " << k;
      loosest = std::max(loosest, bound / largest);
    }
    // The bound means something: at most 0.5 % of any layer's stress (0.15-0.3 % measured; the
    // differences themselves, second order in h, were below 1e-5 of it at h = 0.002).
    EXPECT_LT(loosest, 0.005);
    // The kinetic part and the density are the frame's in both.
    for (std::size_t k = 0; k < b.rho.size(); ++k) {
      EXPECT_EQ(a.rho[k], b.rho[k]);
      EXPECT_EQ(a.kinetic_stress[k], b.kinetic_stress[k]);
    }
  }
}

TEST(SampledStress, AGridAlongXUsesTheContactListAndAnEmptySampleIsIgnored) {
  Snapshot frame;
  frame.contact_stress.value.assign(10, Mat3::Identity());
  frame.contact_stress.bin = 0.1;
  frame.contact_stress.samples = 3;
  CoarseGrainOptions opt;
  opt.grid.gridded = {false, false, true};
  opt.grid.cells = {1, 1, 4};
  opt.grid.width = Vec3(1, 1, 0.2);
  EXPECT_TRUE(CoarseGrainer(opt).uses_profile(frame));
  frame.contact_stress.samples = 0;  // an interrupted run's frame before any sample
  EXPECT_FALSE(CoarseGrainer(opt).uses_profile(frame));
  frame.contact_stress.samples = 3;
  opt.grid.gridded = {true, false, true};
  opt.grid.cells = {4, 1, 4};
  opt.grid.width = Vec3(0.2, 1, 0.2);
  EXPECT_FALSE(CoarseGrainer(opt).uses_profile(frame)) << "the profile holds no x";
}
