// SPDX-License-Identifier: MIT
// The grains and the 1D RANS fluid coupled (forces: [{fluid: {..., flow: {shields: ...}}}],
// core/forces/fluid_drag.hpp). Over a bed of glued grains the steady fluid hands the whole imposed
// stress to the bed through the drag: sum_i c_i (u(z_i) - v_i) = (tau - tau_f(z0)) L_x L_y, the
// two sides of the exchange computed independently (the grains' drag from the interpolated
// velocity, the fluid's stress from its own profile), with tau = Theta (rho_p - rho_f) g d from the
// Shields number. Free grains over the bed are pushed downstream, a flow started from rest gains
// the imposed stress times the time as momentum, and the scene keys are checked.
#include <gtest/gtest.h>

#include <cmath>

#include "core/forces/fluid_drag.hpp"
#include "core/integrate/run.hpp"
#include "core/scene/build.hpp"
#include "core/scene/scene.hpp"
#include "core/util/input_error.hpp"

namespace demcheck {
namespace {

// s = 2, Ga = 10 (nu = sqrt(s - 1)/Ga = 0.1, eta_f = rho_f nu = 0.05), Theta = 0.2: quasi-2D spheres.
std::string bed_scene(const std::string& particles, const std::string& flow_extra = "") {
  return "scene: fluid-bed\ndimension: 2\ndomain: {size: [20, 40], periodic: [x]}\n" + particles +
         "contact:\n  normal: {law: linear, stiffness: 5000, restitution: 0.9}\n"
         "  tangential: {law: history, friction: 0.5}\n"
         "walls: [{type: glued, side: bottom, thickness: 8.6}]\n"
         "forces: [{gravity: [0, -1]}, {fluid: {density: 0.5, viscosity: 0.05, flow: {shields: 0.2, spacing: 0.05" +
         flow_extra + "}}}]\ntime: {dt_over_tc: 0.02, steps: 10}\n";
}

// A glued band 8.6 d thick (random sequential addition) with 4 grains at rest in the fluid just above it.
const std::string kBed =
    "particles: {shape: sphere, count: 4, diameter: {mean: 1.0, spread: 0.2}, seed: 2, packing: {region: {lo: [0, 9], "
    "hi: [20, 11]}}}\n";

FluidDrag& fluid_term(System& s) {
  for (auto& t : s.terms)
    if (auto* f = dynamic_cast<FluidDrag*>(t.get())) return *f;
  throw std::logic_error("no fluid term");
}

TEST(FluidFlow, AGluedBedTakesTheWholeImposedStressThroughTheDrag) {
  const Scene sc = load_scene_text(bed_scene(kBed), "bed");
  System s = build_system(sc);
  std::size_t glued = 0;
  for (std::size_t i = 0; i < s.particles.size(); ++i) glued += !s.particles.is_free(i);
  ASSERT_GT(glued, 50u);  // 87: random sequential addition fills the band to an area fraction of 0.4
  FluidDrag& f = fluid_term(s);
  // The drag coefficients depend on the flow: 30 couplings reach the fixed point (6 leave 4e-4).
  for (int k = 0; k < 30; ++k) f.couple(s, 0.0);
  const Rans1d& flow = *f.flow();
  const double tau = 0.2 * (1.0 - 0.5) * 1.0 * 1.0;  // Theta (rho_p - rho_f) g d
  EXPECT_DOUBLE_EQ(flow.params().top_stress, tau);
  double drag = 0;
  for (std::size_t i = 0; i < s.particles.size(); ++i) {
    const double u = flow.velocity_at(s.particles.x[i].z());
    drag += fluid_drag(Vec3(u, 0, 0) - s.particles.v[i], 2 * s.particles.radius[i], f.fluid()).x();
  }
  const double area = s.box.length.x() * s.box.length.y();
  const double bottom = flow.stress().front();
  // steady: top stress = drag + the viscous stress left at the grid's bottom (discretely exact at
  // the fixed point; 1e-6 covers the Newton tolerance 1e-8 and the coefficients' last change)
  EXPECT_NEAR(drag / area + bottom, tau, 1e-6 * tau);
  // the bed holds the fluid: next to nothing reaches the bottom of the grid
  EXPECT_LT(std::fabs(bottom), 1e-3 * tau);
  // and above the bed the fluid carries the stress alone: tau_f = tau
  const std::vector<double> t = flow.stress();
  EXPECT_NEAR(t[std::size_t(20.0 / flow.spacing())], tau, 1e-6 * tau);
}

TEST(FluidFlow, GrainsAboveTheBedArePushedDownstream) {
  const std::string particles =
      "particles: {shape: sphere, count: 30, diameter: {mean: 1.0, spread: 0.2}, seed: 3}\n";
  Scene sc = load_scene_text(bed_scene(particles, ", every: 7"), "bed");
  sc.output_file.clear();
  sc.output_every = 0;
  sc.steps = 3000;
  sc.duration = 0;
  Snapshot last;
  RunOptions o;
  o.progress = false;
  o.on_frame = [&](const Snapshot& s) { last = s; };
  run_scene(sc, o);
  double vx = 0;
  std::size_t free = 0;
  for (std::size_t i = 0; i < last.size(); ++i)
    if (!last.fixed[i]) vx += last.velocity[i].x(), ++free;
  ASSERT_GT(free, 0u);
  EXPECT_GT(vx / double(free), 0.0) << "the free grains' mean x velocity";
}

// The fluid's momentum per area, sum over the nodes of rho_f u_k times the node's share of the grid
// (h; the top node h/2: core/fluid/rans1d.cpp).
double fluid_momentum(const Rans1d& flow) {
  const std::vector<double>& u = flow.u();
  double m = 0;
  for (std::size_t k = 1; k < u.size(); ++k) m += (k + 1 == u.size() ? 0.5 : 1.0) * flow.spacing() * u[k];
  return flow.params().density * m;
}

TEST(FluidFlow, AFlowStartedFromRestGainsTheImposedStressTimesTheTimeAsMomentum) {
  // `start: rest`: the fluid starts at u = 0 and the imposed stress accelerates it from the top.
  // Until the motion reaches the bed (diffusion over 0.1 time units reaches about 1 d of the 29 d
  // above the grains) nothing else acts on it, and the implicit step is conservative, so its
  // momentum per area is tau t exactly: within 1e-14 relative as measured; 1e-9 allows the bed's drag on the
  // exponentially small motion the implicit solve spreads down to it.
  const int every = 5, couplings = 40;
  for (const bool rest : {true, false}) {
    const Scene sc = load_scene_text(bed_scene(kBed, ", every: 5" + std::string(rest ? ", start: rest" : "")), "bed");
    System s = build_system(sc);
    FluidDrag& f = fluid_term(s);
    for (int k = 0; k < couplings * every; ++k) {
      s.step = k;
      s.time = k * s.dt;
      f.apply(s);
    }
    const double tau = f.flow()->params().top_stress, t = couplings * every * s.dt;
    if (rest) EXPECT_NEAR(fluid_momentum(*f.flow()), tau * t, 1e-9 * tau * t);
    // the can-fail side: the default start is the steady profile, thousands of times that momentum
    else EXPECT_GT(fluid_momentum(*f.flow()), 1e3 * tau * t);
  }
}

TEST(FluidFlow, TheSceneKeysAreChecked) {
  EXPECT_THROW(load_scene_text(bed_scene(kBed, ", top: -1"), "bed"), InputError);
  EXPECT_THROW(load_scene_text(bed_scene(kBed, ", mixing_length: duran"), "bed"), InputError);
  EXPECT_THROW(load_scene_text(bed_scene(kBed, ", every: 0"), "bed"), InputError);
  EXPECT_THROW(load_scene_text(bed_scene(kBed, ", start: ramp"), "bed"), InputError);
  EXPECT_THROW(load_scene_text(bed_scene(kBed, ", top: 1e300"), "bed"), InputError);  // a grid past 1e5 cells
  EXPECT_THROW(load_scene_text(bed_scene(kBed, ", spacing: 1e-9"), "bed"), InputError);
  std::string no_gravity = bed_scene(kBed);
  no_gravity.replace(no_gravity.find("{gravity: [0, -1]}, "), 20, "");
  EXPECT_THROW(build_system(load_scene_text(no_gravity, "bed")), SceneError);
}

}  // namespace
}  // namespace demcheck
