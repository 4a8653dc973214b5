// SPDX-License-Identifier: MIT
// A validated scene: what the YAML file says, in the core's terms, before anything is allocated.
// load_scene() fills it (every error names file:line:column and the key); build_system() turns it
// into a System that runs only the physics the scene names.
#pragma once
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "core/forces/fluid_drag.hpp"
#include "core/forces/lubrication.hpp"
#include "core/geometry/vec.hpp"
#include "core/system/particles.hpp"

namespace demcheck {

struct ExplicitParticle {
  Vec3 x = Vec3::Zero(), v = Vec3::Zero(), omega = Vec3::Zero();
  double radius = 0.5;
  bool fixed = false;  // glued in place (rigid group 0 at rest unless the wall says otherwise)
};

struct GeneratedParticles {
  std::size_t count = 0;
  double mean_diameter = 1.0;
  double spread = 0.0;         // diameters uniform in mean * [1 - spread, 1 + spread]
  std::string method = "random";  // random (sequential addition) | lattice
  std::optional<std::array<Vec3, 2>> region;  // default: the domain (between glued walls)
  double temperature = 0.0;    // initial Maxwellian velocity fluctuation variance per component
  bool affine_shear = false;   // start with the Lees-Edwards affine velocity profile
};

struct ParticleSpec {
  Shape shape = Shape::Sphere;
  double density = 1.0;
  std::uint64_t seed = 1;
  std::vector<ExplicitParticle> list;   // explicit particles, or
  std::optional<GeneratedParticles> generate;
};

struct NormalSpec {
  std::string law = "linear";        // linear | hertz
  double stiffness = 0;              // linear: k_n; hertz: k_H of a mean-size pair (F = k_H delta^1.5)
  double youngs_modulus = 0;         // hertz: material Y (alternative to stiffness)
  double poisson_ratio = 0.3;        // hertz
  std::string damping = "restitution";  // restitution | lammps_gamman | none
  double restitution = 1.0;
  double gamman = 0;                 // lammps_gamman: LAMMPS gran/* gamman [1/time]
  bool clip_attractive = false;
};

struct TangentialSpec {
  std::string law = "none";          // none | history
  double friction = 0;               // Coulomb mu_c
  double stiffness_ratio = 0.5;      // linear: k_t / k_n (hertz: k_t = 8 G* a from the material)
  std::string damping = "ratio";     // ratio (gamma_t = damping_ratio * gamma_n) | lammps_gammat | none
  double damping_ratio = 1.0;
  double gammat = 0;                 // lammps_gammat: LAMMPS gammat [1/time]
  std::string convention = "coulomb";  // coulomb | lammps | liggghts (sliding rule, see tangential.hpp)
};

struct WallSpec {
  std::string type = "plane";        // plane | cylinder | glued
  std::string name;
  Vec3 normal = Vec3::UnitZ(), point = Vec3::Zero(), velocity = Vec3::Zero();  // cylinder: normal = axis
  double radius = 0.0;               // cylinder: inner radius (the grains are inside)
  double rotation_rate = 0.0;        // plane, cylinder: angular velocity about normal/axis (right-handed)
  Vec3 center = Vec3::Zero();        // plane: a point on its rotation axis (default: point)
  std::string side = "bottom";       // glued: bottom | top (of the z range)
  double thickness = 3.0;            // glued: band thickness
  // glued: random (sequential addition, rough; in 2D it leaves holes a grain can pass) | lattice
  // (rows at the largest diameter, the period divided evenly: no gap wider than d_max - 2 r_min)
  std::string packing = "random";
  double pressure = 0.0;             // glued: > 0 holds the wall at this confining stress (z free)
  double mass = 0.0;                 // glued + pressure: inertia of the wall (0: its grains' mass)
  double damping = 0.0;              // glued + pressure: viscous damping c of its z motion (force/velocity)
};

struct Scene {
  std::string name;
  std::string source;                // file name (or embedded:NAME)
  std::string text;                  // the YAML text, stored with every output
  std::string units;
  int dimension = 3;
  ParticleSpec particles;
  NormalSpec normal;
  TangentialSpec tangential;
  Vec3 domain = Vec3::Ones();        // box edges (2D: y edge = slab thickness = mean diameter)
  Vec3 origin = Vec3::Zero();
  bool periodic[3] = {false, false, false};
  Vec3 compress_to = Vec3::Zero();    // domain.compress.to (2D: y = the slab)
  double compress_duration = 0;      // domain.compress.duration: > 0 compresses the box affinely
  double lees_edwards_rate = 0;      // > 0: Lees-Edwards images with this shear rate
  std::vector<WallSpec> walls;
  std::optional<Vec3> gravity;
  // forces: [{lubrication: {viscosity: eta_f, h_min: 1e-3, h_max: 5e-2}}]: pair lubrication (drums)
  std::optional<LubricationParams> lubrication;
  // forces: [{fluid: {density: rho_f, viscosity: eta_f}}]: buoyancy and drag of a fluid at rest (gravity flows in air)
  std::optional<FluidParams> fluid;
  double fluid_viscosity_from = 0.0;  // viscous_drag.from: the drag acts from this time on
  double fluid_viscosity = 0.0;      // forces: [{viscous_drag: {viscosity: eta_f}}]: Stokes drag against the imposed shear
  double drive_shear_rate = 0.0;     // drive.mean_shear_rate: > 0 moves the glued walls at -/+ gdot H/2
  // time
  double dt = 0, dt_over_tc = 0;     // one of them > 0
  double duration = 0;
  std::int64_t steps = 0;            // one of duration/steps > 0
  std::string scheme = "consistent";    // consistent | lammps (see ContactScheme) | overdamped (core/integrate/overdamped.hpp)
  double impact_speed = 0;           // Hertz: speed for t_c (default: from the initial velocities)
  // neighbour search
  double skin = 0;                   // default 0.2 * mean diameter
  std::string neighbor_mode = "verlet";
  // output
  std::string output_file;           // empty: no output
  double output_every = 0;           // time between frames (0: first and last only)
  bool output_contacts = true;
  // output.contact_stress (core/system/stress_sampler.hpp): the contact stress along z sampled
  // `contact_stress_samples_per_tc` times a contact duration and averaged between frames, in bins
  // of `contact_stress_bin` (0: a twentieth of the mean diameter).
  bool contact_stress = false;
  double contact_stress_bin = 0;
  double contact_stress_samples_per_tc = 10;
  bool xdmf = true;
  std::string lammps_dump;           // empty: none
  // stability
  double max_overlap_fraction = 0.2; // stop when delta / R_min exceeds it
  std::int64_t check_every = 100;
  std::int64_t max_particles = 5'000'000;  // resource bound, refused before allocating
};

// Parse and validate a scene file or text. Throws InputError (file:line:column, key, expected).
Scene load_scene_file(const std::string& path);
Scene load_scene_text(const std::string& text, const std::string& name);

}  // namespace demcheck
