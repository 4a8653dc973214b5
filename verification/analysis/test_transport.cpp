// SPDX-License-Identifier: MIT
// Sediment transport analysis (core/analysis/transport.hpp): the regime classifier reproduces the
// paper's Table II for every transport row of its Table S1, and a bed of grains at rest in the
// fluid carries its buoyant weight, P_zz(z) = sum_{above} m g~ / (L_x L_y), layer by layer; the
// fluid stress enters the balance smoothed as the layers' stress is.
#include <gtest/gtest.h>

#include <cmath>

#include "core/analysis/analyze.hpp"
#include "core/analysis/transport.hpp"
#include "core/integrate/run.hpp"
#include "core/scene/build.hpp"
#include "core/scene/scene.hpp"
#include "verification/support/scratch_dir.hpp"

namespace demcheck {
namespace {

TEST(Transport, TheClassifierReproducesTableIIForEveryRowOfTableS1) {
  struct Row {
    double s, ga;
    const char* regime;
  };
  // paper.tex Table S1 (physics.md §2.1), the 18 sediment-transport rows
  const Row rows[] = {{2.65, 2, "viscous bedload"},          {2.65, 5, "viscous bedload"},
                      {2.65, 10, "viscous bedload"},         {100, 0.5, "viscous bedload"},
                      {2000, 0.1, "viscous bedload"},        {2.65, 20, "turbulent bedload"},
                      {2.65, 50, "turbulent bedload"},       {2.65, 100, "turbulent bedload"},
                      {100, 2, "bedload-saltation transition"}, {100, 5, "bedload-saltation transition"},
                      {2000, 0.5, "bedload-saltation transition"}, {100, 10, "viscous saltation"},
                      {2000, 2, "viscous saltation"},        {100, 20, "turbulent saltation"},
                      {100, 50, "turbulent saltation"},      {100, 100, "turbulent saltation"},
                      {2000, 5, "turbulent saltation"},      {2000, 10, "turbulent saltation"}};
  for (const Row& r : rows) EXPECT_EQ(transport_regime(r.s, r.ga), r.regime) << "s = " << r.s << ", Ga = " << r.ga;
  // the boundaries are inclusive on the side Table II says (sqrt(s) Ga >= 20, >= 80; s^(1/4) Ga >= 32)
  EXPECT_EQ(transport_regime(4.0, 10.0), "turbulent bedload");               // sqrt(s) Ga = 20, s < 10
  EXPECT_EQ(transport_regime(16.0, 5.0), "bedload-saltation transition");    // 20, s >= 10
  EXPECT_EQ(transport_regime(16.0, 20.0), "turbulent saltation");            // 80; s^(1/4) Ga = 40 >= 32
  EXPECT_EQ(transport_regime(256.0, 8.0), "turbulent saltation");            // s^(1/4) Ga = 32
  EXPECT_EQ(transport_regime(256.0, 7.9), "viscous saltation");              // 31.6

  EXPECT_THROW(transport_regime(1.0, 5.0), std::invalid_argument);
}

// 190 grains on a glued base, run to t = 70 under `forces` and analysed over layers of width 0.5
// from t = 50 (settled: before t = 45 the surface grains still sink), with the scene's gravity.
AnalyzeOptions settle_bed(const std::string& forces, const test::ScratchDir& dir, Scene& sc,
                          const std::string& output = "{every: 1.0, contacts: true}") {
  const std::string text = R"(
scene: bed
dimension: 2
domain: {size: [20, 30], periodic: [x]}
particles: {shape: sphere, count: 190, diameter: {mean: 1.0, spread: 0.2}, seed: 5,
            packing: {method: lattice, region: {lo: [0, 1.6], hi: [20, 17]}}}
contact:
  normal: {law: linear, stiffness: 2618, restitution: 0.9}
  tangential: {law: history, friction: 0.5}
walls: [{type: glued, side: bottom, thickness: 1.5}]
forces: )" + forces + R"(
time: {dt_over_tc: 0.02, duration: 70}
output: )" + output + R"(
)";
  sc = load_scene_text(text, "bed");
  RunOptions ro;
  ro.progress = false;
  ro.output_file = dir.file("bed.h5");
  run_scene(sc, ro);
  AnalyzeOptions o;
  o.inputs = {{ro.output_file, ""}};
  o.t_from = 50;
  o.width = {0.5};
  complete_from_scene(o, sc);
  return o;
}

TEST(Transport, ABedAtRestCarriesItsBuoyantWeightLayerByLayer) {
  // In a fluid at rest (s = 2.65, Ga = 5; the flow would start only at t = 1000): frames carry the
  // fluid profile, so the analysis runs its balance checks.
  test::ScratchDir dir;
  Scene sc;
  const AnalyzeOptions o = settle_bed(
      "[{gravity: [0, -1]}, {fluid: {density: 0.37736, viscosity: 0.096946, flow: {shields: 0.8, from: 1000}}}]", dir, sc);
  EXPECT_NEAR(o.buoyant_gravity_z, -(1 - 0.37736), 1e-12);  // g~ = (1 - rho_f/rho_p) g
  const AnalyzeResult r = analyze(o);
  ASSERT_TRUE(r.transport.present);
  EXPECT_TRUE(r.transport.flowing);
  EXPECT_GT(r.transport.layers_checked, 10u);
  // At rest the coarse-grained balance is exact but for the kernel's truncation at 3 widths, the
  // overburden's binning on the fluid's 0.1 d nodes (about h^2 / (24 sigma^2) = 2e-3) and how the
  // surface grains came to rest (the top layers, where the load is 5 % of the bed's): the largest
  // deviation is a property of the configuration, as on the slope below. Over the 16 beds of seeds
  // 5-24 that keep their grains (11, 12, 18 and 21 lose one through the base) it was 0.0020-0.0218,
  // mean 0.0088, standard deviation 0.0053; seed 5 gives 0.0105. Bounded at 0.03, the one-sided
  // prediction bound of another bed at 1e-3 (mean + t_15(0.999) = 3.73 sigma sqrt(1 + 1/16) = 0.029):
  // a change that sums the forces in another order gives another bed (one gave 0.025, 2026-12-22).
  EXPECT_LT(r.transport.weight_balance_error, 0.03);
  EXPECT_LT(r.transport.vertical_balance_error, 0.03);  // no drag at rest: the same balance
  EXPECT_NEAR(r.transport.flux, 0.0, 1e-2);
  // frames every 1.0 are some 32 contact durations apart: the analysis says so
  bool sparse = false;
  for (const std::string& w : r.warnings) sparse = sparse || w.find("contact durations") != std::string::npos;
  EXPECT_TRUE(sparse) << "no warning about frames far apart compared with t_c";
  // the test can fail: without buoyancy the grains would have to carry a weight 1/(1 - 1/s) = 1.6x larger
  AnalyzeOptions dry = o;
  dry.buoyant_gravity_z = -1.0;
  EXPECT_GT(analyze(dry).transport.weight_balance_error, 0.3);
}

// The same bed with the contact stress sampled in the run (output.contact_stress): at rest the
// sampled mean and the frames' instants are one static stress, so the balance is the same to the
// bed's residual jiggle, and no warning about frames far apart is given.
TEST(Transport, ABedAtRestSampledBetweenFramesHasTheFramesStressAndNoWarning) {
  const std::string forces =
      "[{gravity: [0, -1]}, {fluid: {density: 0.37736, viscosity: 0.096946, flow: {shields: 0.8, from: 1000}}}]";
  test::ScratchDir dir;
  Scene sc;
  const AnalyzeOptions o = settle_bed(forces, dir, sc, "{every: 1.0, contacts: true, contact_stress: {}}");
  const AnalyzeResult sampled = analyze(o);
  EXPECT_EQ(sampled.sampled_frames, sampled.frames);
  // dt/t_c = 0.02 and 10 samples a t_c: every 5th step, so a frame 1.0 apart averages 1 / (5 dt)
  const System sys = build_system(sc);
  EXPECT_NEAR(sampled.samples_per_frame, 1.0 / (5 * sys.dt), 1.0);
  AnalyzeOptions lists = o;
  lists.frame_contacts = true;
  const AnalyzeResult instants = analyze(lists);
  EXPECT_EQ(instants.sampled_frames, 0u);
  // The beds' balance differs by the residual jiggle between the frames (seed 5: 0.01070 sampled,
  // 0.01048 from the frames' lists; bounded at 3e-3, a tenth of the balance bound above).
  EXPECT_NEAR(sampled.transport.weight_balance_error, instants.transport.weight_balance_error, 3e-3);
  EXPECT_LT(sampled.transport.weight_balance_error, 0.03);
  auto warned = [](const AnalyzeResult& r) {
    for (const std::string& w : r.warnings)
      if (w.find("contact durations") != std::string::npos) return true;
    return false;
  };
  EXPECT_FALSE(warned(sampled)) << "frames far apart, but the run sampled the contacts between them";
  EXPECT_TRUE(warned(instants));
}

// Frames more than 10 contact durations apart get the warning, with the ratio; closer ones, or an
// unknown t_c, none.
TEST(Transport, FramesFarApartComparedWithTheContactDurationAreWarnedOf) {
  const std::string w = sparse_contact_sampling_warning(1.0, 0.0314);
  EXPECT_NE(w.find("32 contact durations"), std::string::npos) << w;
  EXPECT_EQ(sparse_contact_sampling_warning(0.1, 0.0314), "");
  EXPECT_EQ(sparse_contact_sampling_warning(0.3125, 0.03125), "");  // exactly 10 t_c: not more than 10
  EXPECT_NE(sparse_contact_sampling_warning(0.3126, 0.03125), "");
  EXPECT_EQ(sparse_contact_sampling_warning(1.0, std::nan("")), "");
  EXPECT_EQ(sparse_contact_sampling_warning(1.0, 0.0), "");
}

TEST(Transport, ABedAtRestOnASlopeInAirCarriesItsLoadAlongTheSlope) {
  // Gravity tilted by 10 degrees (tan = 0.18, well below the bed's friction) in air at rest
  // (s = 2000, Ga = 5): no flowing fluid, so the x balance is the gravity flows' one,
  // P_xz(z) = S(z) = sum_above (-m g~_x - F_x) / (L_x L_y), with S_0 = S(-inf).
  test::ScratchDir dir;
  Scene sc;
  const AnalyzeOptions o =
      settle_bed("[{gravity: [0.173648, -0.984808]}, {fluid: {density: 0.0005, viscosity: 0.0044710}}]", dir, sc);
  EXPECT_NEAR(o.buoyant_gravity_x, 0.173648 * (1 - 0.0005), 1e-12);
  const AnalyzeResult r = analyze(o);
  ASSERT_TRUE(r.transport.present);
  EXPECT_FALSE(r.transport.flowing);
  EXPECT_GT(r.transport.layers_checked, 10u);
  // S_0 is the free grains' weight along the slope per area (the drag is 0 at rest; the glued base
  // carries its own): the sum over the free grains, but for the drag on the grains' residual
  // jiggle (measured 3e-6 of the load; bounded at 1e-4).
  const System sys = build_system(sc);
  double free_mass = 0;
  for (std::size_t i = 0; i < sys.particles.size(); ++i)
    if (sys.particles.is_free(i)) free_mass += sys.particles.mass[i];
  const double load = o.buoyant_gravity_x * free_mass / 20;
  EXPECT_NEAR(r.transport.imposed_stress, -load, 1e-4 * load);
  // The same bound as the bed at rest above, for the same reasons (kernel truncation, the
  // overburden's 0.1 d bins); the x load is the z load times tan(alpha), so the same relative error.
  EXPECT_LT(r.transport.shear_balance_error, 0.02);
  // The z balance of this bed depends on how its surface grains came to rest: over seeds 5-10 and
  // two neighbour-list schedules (12 beds, each the same bits on any rerun) it was 0.004-0.025,
  // mean 0.012, standard deviation 0.0075, all from the top layers (P_zz falls below the
  // overburden there; x stays within 0.0014 in the same beds). More frames do not change it (4x
  // as many: the same to 3 digits), so it is the configuration, not sampling. Bounded at 0.04,
  // above the largest of the twelve by 2 standard deviations.
  EXPECT_LT(r.transport.weight_balance_error, 0.04);
  EXPECT_NEAR(r.transport.flux, 0.0, 1e-2);
  // the test can fail: a slope twice as steep in the analysis puts a load along x the bed does not carry
  AnalyzeOptions steep = o;
  steep.buoyant_gravity_x *= 2;
  EXPECT_GT(analyze(steep).transport.shear_balance_error, 0.3);
}

TEST(Transport, TheFluidStressIsSmoothedAsTheLayersStressIs) {
  // A fluid stress tau_f(z) = c (z - z0)^2 on faces 0.1 d apart, over layers of variable thickness
  // (0.2 to 2 d) with a kernel of width 0.5 truncated at 3 widths. Smoothed and averaged over the
  // layer [a, b] as the layer's stress is, it is exactly
  //   c (mean of (y - z0)^2 over [a, b] + var + h_f^2 / 12),
  // var the truncated Gaussian's variance sigma^2 (1 - 2 t phi(t) / erf(t / sqrt 2)), t = 3, and
  // h_f^2 / 12 the faces' steps (tau_f constant between the middles of faces: with u = z - z_face,
  // (z_face - z0)^2 - (z - z0)^2 = -2 (z - z0) u + u^2, of mean h_f^2 / 12, since the sawtooth u
  // averages to 0 under a kernel 5 faces wide, to exp(-2 pi^2 sigma^2 / h_f^2) = e^-493). The value
  // at the layer's centre, what the balance compared before, is off by c (var + (b - a)^2 / 12).
  const double c = 0.01, z0 = 7.0, sigma = 0.5, hf = 0.1;
  Snapshot s;
  s.box.length = Vec3(10, 1, 30);
  for (int k = 0; k <= 300; ++k) s.fluid.z.push_back(k * hf);
  for (int k = 0; k < 300; ++k) s.fluid.stress.push_back(c * std::pow((k + 0.5) * hf - z0, 2));
  s.fluid.u.assign(s.fluid.z.size(), 0.0);
  s.fluid.top_stress = s.fluid.stress.back();
  TransportAccumulator acc;
  acc.add(s);
  acc.add(s);
  Fields f;
  f.grid.lo = Vec3(0, 0, 5);
  f.grid.hi = Vec3(10, 1, 25);
  f.grid.width = Vec3(1, 1, sigma);
  for (double z = 5; z < 25 - 1e-9; z += (z < 12 ? 0.2 : 2.0)) f.grid.z_edges.push_back(z);
  f.grid.z_edges.push_back(25);
  f.grid.cells = {1, 1, int(f.grid.z_edges.size()) - 1};
  const std::size_t n = f.grid.size();
  f.rho.assign(n, 0.0);  // no grains: the balance is tau_f alone
  f.fixed_fraction.assign(n, 0.0);
  f.contact_stress.assign(n, Mat3::Zero());
  f.kinetic_stress.assign(n, Mat3::Zero());
  const TransportMetrics m = acc.metrics(f, TransportMetrics::nan, TransportMetrics::nan);
  ASSERT_EQ(m.fluid_stress.size(), n);
  const double t = 3.0;
  const double var = sigma * sigma * (1 - 2 * t * std::exp(-t * t / 2) / std::sqrt(2 * M_PI) / std::erf(t / std::sqrt(2.0)));
  double worst_centre = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double a = f.grid.z_edges[k] - z0, b = f.grid.z_edges[k + 1] - z0;
    const double expected = c * ((a * a + a * b + b * b) / 3 + var + hf * hf / 12);
    // 1e-9 of tau: the kernel's cut at 3 widths is a jump, against which the faces' sawtooth does
    // not average out exponentially (measured 6e-11 of tau, the same in every layer)
    EXPECT_NEAR(m.fluid_stress[k], expected, 1e-9 * s.fluid.top_stress) << "layer " << k;
    EXPECT_NEAR(m.shear_balance[k], expected / s.fluid.top_stress, 1e-9);
    worst_centre = std::max(worst_centre, std::fabs(c * std::pow(0.5 * (a + b), 2) - expected));
  }
  EXPECT_GT(worst_centre, 0.2 * c);  // the can-fail side: tau_f at the centre misses by c var at least
}

}  // namespace
}  // namespace demcheck
