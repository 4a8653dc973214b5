// SPDX-License-Identifier: MIT
#include "core/scene/build.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/forces/gravity.hpp"
#include "core/forces/fluid_drag.hpp"
#include "core/forces/viscous_drag.hpp"
#include "core/integrate/overdamped.hpp"
#include "core/model/damping.hpp"
#include "core/scene/packing.hpp"

namespace demcheck {

namespace {

// The plane and cylinder walls of the scene (glued walls are rigid groups of grains instead).
std::vector<Wall> rigid_walls(const Scene& sc) {
  std::vector<Wall> out;
  for (const WallSpec& w : sc.walls) {
    if (w.type != "plane" && w.type != "cylinder") continue;
    Wall rw;
    rw.name = w.name;
    rw.shape = w.type == "plane" ? Wall::Shape::Plane : Wall::Shape::Cylinder;
    rw.normal = w.normal;
    rw.point = w.point;
    rw.radius = w.radius;
    rw.velocity = w.velocity;
    rw.omega = w.rotation_rate * w.normal;
    rw.center = w.center;
    out.push_back(rw);
  }
  return out;
}



// Y* of a pair of identical particles of the scene's material.
double hertz_y_eff(const NormalSpec& n, double d) {
  if (n.youngs_modulus > 0) return n.youngs_modulus / (2.0 * (1.0 - n.poisson_ratio * n.poisson_ratio));
  // F = k_H delta^{3/2} for a mean-size pair, k_H = (4/3) Y* sqrt(R*), R* = d/4 (physics.md §1.4).
  return 3.0 * n.stiffness / (4.0 * std::sqrt(d / 4.0));
}

// The material Young's modulus: given, or back from Y* = Y / (2 (1 - nu^2)) when k_H was given.
double hertz_youngs(const NormalSpec& n, double y_eff) {
  return n.youngs_modulus > 0 ? n.youngs_modulus : y_eff * 2.0 * (1.0 - n.poisson_ratio * n.poisson_ratio);
}

}  // namespace

double mean_diameter(const Scene& sc) {
  if (sc.particles.generate) return sc.particles.generate->mean_diameter;
  double s = 0;
  for (const auto& q : sc.particles.list) s += 2.0 * q.radius;
  return s / static_cast<double>(sc.particles.list.size());
}

ContactModel make_contact_model(const NormalSpec& n, const TangentialSpec& t, double mean_diameter) {
  ContactModel m;
  const double zeta = n.damping == "restitution" ? zeta_from_restitution(n.restitution) : 0.0;
  if (n.law == "linear") {
    m.normal = ContactModel::Normal::Linear;
    m.linear.kn = n.stiffness;
    m.linear.c_sqrt = 2.0 * zeta;
    m.linear.c_mass = n.damping == "lammps_gamman" ? n.gamman : 0.0;
    m.linear.clip = n.clip_attractive;
  } else {
    m.normal = ContactModel::Normal::Hertz;
    m.hertz.y_eff = hertz_y_eff(n, mean_diameter);
    m.hertz.c_sqrt = 2.0 * std::sqrt(5.0 / 3.0) * zeta;  // LIGGGHTS: -2 sqrt(5/6) beta sqrt(2 Y* a m)
    m.hertz.c_mass = n.damping == "lammps_gamman" ? n.gamman : 0.0;
    m.hertz.clip = n.clip_attractive;
    m.wall_y_eff = m.hertz.y_eff;  // a wall of the same material: Y* as for a pair, R* = R
  }
  if (t.law == "none") {
    m.tangential = ContactModel::Tangential::None;
    return m;
  }
  m.tangential = ContactModel::Tangential::History;
  TangentialHistory& h = m.history;
  h.mu = t.friction;
  h.convention = t.convention == "lammps"     ? TangentialHistory::Convention::Lammps
                 : t.convention == "liggghts" ? TangentialHistory::Convention::Liggghts
                                              : TangentialHistory::Convention::Coulomb;
  if (n.law == "linear") {
    h.kt0 = t.stiffness_ratio * n.stiffness;
    // gamma_t = r gamma_n: r c_sqrt sqrt(m k_n) = c_sqrt_t sqrt(m k_t)
    h.c_sqrt = t.damping == "ratio" ? t.damping_ratio * m.linear.c_sqrt * std::sqrt(n.stiffness / h.kt0) : 0.0;
    h.c_mass = t.damping == "ratio" ? t.damping_ratio * m.linear.c_mass : 0.0;
  } else {
    const double nu = n.poisson_ratio;
    const double y = hertz_youngs(n, m.hertz.y_eff);
    const double g_eff = y / (4.0 * (2.0 - nu) * (1.0 + nu));  // G* of two identical particles
    h.kt0 = 8.0 * g_eff;                                        // k_t = 8 G* sqrt(R* delta)
    // LIGGGHTS: gamma_t = -2 sqrt(5/6) beta sqrt(S_t m) with S_t = k_t (scaled by damping_ratio);
    // with LAMMPS gamman the tangential dashpot follows the same mass-proportional form.
    h.c_sqrt = t.damping == "ratio" ? t.damping_ratio * 2.0 * std::sqrt(5.0 / 6.0) * zeta : 0.0;
    h.c_mass = t.damping == "ratio" ? t.damping_ratio * m.hertz.c_mass : 0.0;
  }
  if (t.damping == "lammps_gammat") h.c_mass = t.gammat;
  return m;
}

namespace {

std::vector<double> draw_radii(const GeneratedParticles& g, std::size_t n, Random& rng) {
  std::vector<double> r(n);
  for (double& ri : r) ri = 0.5 * g.mean_diameter * (1.0 + g.spread * (2.0 * rng.uniform() - 1.0));
  std::sort(r.begin(), r.end(), std::greater<>());  // large first: sequential addition packs denser
  return r;
}

// Large-first helps sequential addition only; a lattice must not grade sizes: shuffle for it.
void ungrade(std::vector<double>& r, Random& rng) {
  for (std::size_t k = r.size(); k > 1; --k)
    std::swap(r[k - 1], r[static_cast<std::size_t>(rng.uniform() * static_cast<double>(k))]);
}

void add_particles(const Scene& sc, System& s) {
  const ParticleSpec& ps = sc.particles;
  Particles& p = s.particles;
  Random rng(ps.seed);
  std::vector<Vec3> obstacles;
  std::vector<double> obstacle_r;
  double zlo = s.box.lo.z(), zhi = s.box.lo.z() + s.box.length.z();
  // Glued walls first: a band of grains packed as densely as sequential addition allows.
  for (const WallSpec& w : sc.walls) {
    if (w.type != "glued") continue;
    if (!ps.generate) throw SceneError("glued walls need generated particles (their size distribution)");
    const int group = static_cast<int>(s.groups.size());
    RigidGroup rg;
    rg.velocity = w.velocity;
    rg.pressure = w.pressure;
    rg.mass = w.mass;
    rg.damping = w.damping;
    rg.side = w.side == "bottom" ? -1 : +1;
    rg.area = s.box.length.x() * s.box.length.y();  // 2D: Lx times the slab (sphere-equivalent stress)
    s.groups.push_back(rg);
    if (sc.drive_shear_rate > 0) {
      s.drive.rate = sc.drive_shear_rate;
      (w.side == "bottom" ? s.drive.bottom : s.drive.top) = group;
    }
    PackingRequest req;
    req.dimension = sc.dimension;
    req.method = w.packing;
    req.fill = true;
    req.lo = s.box.lo;
    req.hi = s.box.lo + s.box.length;
    if (w.side == "bottom") { req.hi.z() = s.box.lo.z() + w.thickness; zlo = std::max(zlo, req.hi.z()); }
    else { req.lo.z() = s.box.lo.z() + s.box.length.z() - w.thickness; zhi = std::min(zhi, req.lo.z()); }
    const double area = sc.dimension == 2 ? s.box.length.x() : s.box.length.x() * s.box.length.y();
    const double d = ps.generate->mean_diameter;
    const double pool_d = 4.0 * area * w.thickness / (d * d * (sc.dimension == 2 ? 1.0 : d)) + 8;
    // The wall's grains count against limits.max_particles too: refuse before allocating.
    if (!(pool_d <= double(sc.max_particles)))
      throw SceneError(fmt::format("{}: walls: the glued wall '{}' would need up to {:.3g} grains, more than "
                                   "limits.max_particles = {}", sc.source, w.name, pool_d, sc.max_particles));
    const std::size_t pool = static_cast<std::size_t>(pool_d);
    req.radii = draw_radii(*ps.generate, pool, rng);
    if (w.packing == "lattice") ungrade(req.radii, rng);  // else the rows take the pool's largest
    std::vector<double> radii;
    std::vector<Vec3> xs;
    try {
      xs = place_particles(s.box, req, rng, obstacles, obstacle_r, &radii);
    } catch (const std::runtime_error& e) {  // as for the free grains: a scene error, naming the wall
      throw SceneError(fmt::format("{}: walls: the glued wall '{}': {}", sc.source, w.name, e.what()));
    }
    for (std::size_t k = 0; k < xs.size(); ++k) {
      add_particle(p, xs[k], radii[k], ps.density, ps.shape, group, w.velocity);
      obstacles.push_back(xs[k]);
      obstacle_r.push_back(radii[k]);
    }
  }
  if (!ps.generate) {
    bool any_fixed = false;
    for (const auto& q : ps.list) any_fixed = any_fixed || q.fixed;
    if (any_fixed) s.groups.push_back({Vec3::Zero(), Vec3::Zero()});
    const int fixed_group = static_cast<int>(s.groups.size()) - 1;
    for (const auto& q : ps.list)
      add_particle(p, q.x, q.radius, ps.density, ps.shape, q.fixed ? fixed_group : -1, q.v, q.omega);
    return;
  }
  const GeneratedParticles& g = *ps.generate;
  PackingRequest req;
  req.dimension = sc.dimension;
  req.method = g.method;
  req.lo = s.box.lo;
  req.hi = s.box.lo + s.box.length;
  req.lo.z() = zlo;
  req.hi.z() = zhi;
  if (g.region) {
    req.lo = (*g.region)[0];
    req.hi = (*g.region)[1];
  }
  req.radii = draw_radii(g, g.count, rng);
  // No grain starts touching a plane or cylinder wall (a drum is filled inside its cylinder).
  const std::vector<Wall> walls = rigid_walls(sc);
  if (!walls.empty())
    req.admissible = [&walls](const Vec3& x, double r) {
      for (const Wall& w : walls)
        if (!(w.distance(x) >= r)) return false;
      return true;
    };
  if (g.method == "lattice") ungrade(req.radii, rng);
  std::vector<Vec3> xs;
  try {
    xs = place_particles(s.box, req, rng, obstacles, obstacle_r);
  } catch (const std::runtime_error& e) {
    throw SceneError(fmt::format("{}: particles: {}", sc.source, e.what()));
  }
  const double zmid = s.box.lo.z() + 0.5 * s.box.length.z();
  for (std::size_t k = 0; k < xs.size(); ++k) {
    Vec3 v = Vec3::Zero(), w = Vec3::Zero();
    if (g.temperature > 0) {
      const double sd = std::sqrt(g.temperature);
      v = Vec3(sd * rng.normal(), sc.dimension == 2 ? 0.0 : sd * rng.normal(), sd * rng.normal());
    }
    if (g.affine_shear) v.x() += sc.lees_edwards_rate * (xs[k].z() - zmid);
    add_particle(p, xs[k], req.radii[k], ps.density, ps.shape, -1, v, w);
  }
}

}  // namespace

std::int64_t scene_steps(const Scene& sc, double dt) {
  if (sc.steps > 0) return sc.steps;
  return static_cast<std::int64_t>(std::llround(sc.duration / dt));
}

TimestepInfo timestep_info(const Scene& sc, const System& s) {
  TimestepInfo info;
  info.dt = s.dt;
  const Particles& p = s.particles;
  // The stiffest, lightest contact: the two smallest free particles (m_eff = m/2), or one
  // against a wall or glued grain (m_eff = m) -- take the smaller m_eff.
  double m_min = 0, r_min = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.is_free(i) && (m_min == 0 || p.mass[i] < m_min)) {
      m_min = p.mass[i];
      r_min = p.radius[i];
    }
  if (m_min == 0) return info;
  const double m_eff = 0.5 * m_min;
  double kt = 0;
  if (s.model.normal == ContactModel::Normal::Linear) {
    const NormalLinear& L = s.model.linear;
    const double zeta = std::min(0.999, L.c_sqrt / 2.0 + L.c_mass * m_eff / (2.0 * std::sqrt(m_eff * L.kn)));
    info.t_contact = linear_contact_time(L.kn, m_eff, zeta);
    info.omega_max = std::sqrt(L.kn / m_eff);
    kt = s.model.history.kt0;
  } else {
    double v = sc.impact_speed;
    if (v <= 0) {
      for (std::size_t i = 0; i < p.size(); ++i) v = std::max(v, 2.0 * p.v[i].norm());
      if (v <= 0) v = 1.0;
    }
    info.impact_speed = v;
    const double y = s.model.hertz.y_eff, r_eff = 0.5 * r_min;
    info.t_contact = hertz_contact_time(y, r_eff, m_eff, v);
    const double dmax = hertz_max_overlap(y, r_eff, m_eff, v);
    info.omega_max = std::sqrt(s.model.hertz.stiffness(r_eff, dmax) / m_eff);
    kt = s.model.history.kt0 * std::sqrt(r_eff * dmax);
    info.t_rayleigh = rayleigh_time(r_min, sc.particles.density, hertz_youngs(sc.normal, y), sc.normal.poisson_ratio);
  }
  if (s.model.tangential == ContactModel::Tangential::History) {
    // The tangential spring drives translation and rotation of both particles:
    // omega_t^2 = k_t (1/m_i + 1/m_j + R_i^2/I_i + R_j^2/I_j); R^2/I = 1/(c m), c = 2/5 or 1/2.
    const double c = sc.particles.shape == Shape::Disk ? 0.5 : 0.4;
    info.omega_max = std::max(info.omega_max, std::sqrt(kt * 2.0 * (1.0 + 1.0 / c) / m_min));
  }
  return info;
}

System build_system(const Scene& sc, TimestepInfo* out) {
  System s;
  s.dimension = sc.dimension;
  const double d = mean_diameter(sc);
  s.box.lo = sc.origin;
  s.box.length = sc.domain;
  if (sc.compress_duration > 0) {
    if (!sc.walls.empty())
      throw SceneError(sc.source + ": domain.compress remaps a periodic box without walls; this scene has walls");
    s.compress = System::Compression{sc.domain, sc.compress_to, sc.compress_duration};
  }
  if (sc.dimension == 2) {  // the slab: thickness one mean diameter, centred on y = 0
    s.box.lo.y() = -0.5 * d;
    s.box.length.y() = d;
  }
  for (int a = 0; a < 3; ++a) s.box.periodic[a] = sc.periodic[a];
  if (sc.lees_edwards_rate != 0) {
    s.box.lees_edwards = true;
    s.box.le_rate = sc.lees_edwards_rate;
  }
  // Resource bound: refuse before allocating (limits.max_particles).
  if (sc.particles.generate && static_cast<std::int64_t>(sc.particles.generate->count) > sc.max_particles)
    throw SceneError(fmt::format("{}: {} particles asked for, limit {}", sc.source, sc.particles.generate->count, sc.max_particles));
  add_particles(sc, s);
  s.particles.shrink_to_fit();
  // Glued groups: centre-of-mass height (the drive's gap) and, unless given, the wall's mass.
  {
    std::vector<double> m(s.groups.size(), 0.0), mz(s.groups.size(), 0.0);
    const Particles& p = s.particles;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (!p.is_free(i)) m[p.group[i]] += p.mass[i], mz[p.group[i]] += p.mass[i] * p.x[i].z();
    for (std::size_t g = 0; g < s.groups.size(); ++g) {
      if (m[g] > 0) s.groups[g].z = mz[g] / m[g];
      if (s.groups[g].pressure > 0 && s.groups[g].mass == 0) s.groups[g].mass = m[g];
      if (s.groups[g].pressure > 0 && !(s.groups[g].mass > 0))
        throw SceneError(sc.source + ": a pressure-controlled wall holds no grains: widen its thickness");
    }
  }
  s.model = make_contact_model(sc.normal, sc.tangential, d);
  s.walls = rigid_walls(sc);
  const bool overdamped = sc.scheme == "overdamped";
  if (overdamped) {
    // The drag is the dynamics (core/integrate/overdamped.hpp), not a force term; the dashpots are
    // off and the contacts see the grains' current (overdamped) velocities.
    if (s.model.normal != ContactModel::Normal::Linear)
      throw SceneError(sc.source + ": time.scheme overdamped supports linear contacts (the paper's suspensions)");
    s.overdamped_viscosity = sc.fluid_viscosity;
    s.model.linear.c_sqrt = s.model.linear.c_mass = 0.0;
    s.model.history.c_sqrt = s.model.history.c_mass = 0.0;
  }
  if (sc.gravity) s.terms.push_back(std::make_unique<Gravity>(*sc.gravity));
  if (sc.fluid_viscosity > 0 && !overdamped) s.terms.push_back(std::make_unique<ViscousDrag>(sc.fluid_viscosity, sc.fluid_viscosity_from));
  if (sc.lubrication) s.terms.push_back(std::make_unique<Lubrication>(*sc.lubrication));
  // A flowing fluid: the Shields number sets the imposed stress, tau = Theta (rho_p - rho_f) |g| d.
  double flow_stress = 0.0, flow_speed = 0.0;
  if (sc.fluid && sc.fluid->flow) {
    if (!sc.gravity || sc.gravity->norm() == 0)
      throw SceneError(sc.source + ": forces.fluid.flow: the Shields number needs gravity (forces: [{gravity: ...}])");
    const double rho_p = sc.particles.density;
    if (!(rho_p > sc.fluid->density))
      throw SceneError(sc.source + ": forces.fluid.flow: the grains must be denser than the fluid (Theta > 0)");
    flow_stress = sc.fluid->flow->shields * (rho_p - sc.fluid->density) * sc.gravity->norm() * d;
    // The fastest the fluid can flow: its steady clear-fluid profile at the top, for the drag's dt check.
    FluidDrag clear(*sc.fluid, *sc.gravity, flow_stress);
    System none;
    none.box.length = s.box.length;
    clear.couple(none, 0.0);
    flow_speed = clear.flow()->u().back();
  }
  if (sc.fluid) s.terms.push_back(std::make_unique<FluidDrag>(*sc.fluid, sc.gravity ? *sc.gravity : Vec3::Zero(), flow_stress));
  s.scheme = sc.scheme == "consistent" ? ContactScheme::Consistent : ContactScheme::Lammps;
  s.neighbor_mode = sc.neighbor_mode == "brute_force" ? NeighborMode::BruteForce : NeighborMode::Verlet;
  s.list = VerletList(sc.skin > 0 ? sc.skin : 0.2 * d);
  // Periodic axes must hold the interaction range twice, or the minimum image is ambiguous.
  const double reach = 2.0 * s.particles.max_radius() + s.list.skin();
  for (int a = 0; a < 3; ++a)
    if (s.box.periodic[a] && std::min(s.box.length[a], s.compress.active() ? s.compress.to[a] : s.box.length[a]) < 2.0 * reach)
      throw SceneError(fmt::format("{}: domain: the periodic {} edge {:.4g} is shorter than twice the interaction range "
                                   "(largest diameter + skin = {:.4g})", sc.source, "xyz"[a], s.box.length[a], reach));

  s.dt = sc.dt;
  TimestepInfo info = timestep_info(sc, s);
  if (sc.dt_over_tc > 0) {
    s.dt = sc.dt_over_tc * info.t_contact;
    info.dt = s.dt;
  }
  if (overdamped) {
    const double kt = s.model.tangential == ContactModel::Tangential::History ? s.model.history.kt0 : 0.0;
    const double g = overdamped_rate_max(s, s.model.linear.kn, kt);
    if (s.dt * g > kStabilityLimit)
      throw SceneError(fmt::format(
          "{}: time: dt = {:.4g} is past the overdamped contact relaxation limit: dt * rate = {:.3g} > {} (rate = "
          "max(2 k_n, 3.5 k_t) / (3 pi eta_f d_min) = {:.4g}). Lower dt below {:.4g}.",
          sc.source, s.dt, s.dt * g, kStabilityLimit, g, kStabilityLimit / g));
  } else if (info.omega_max > 0 && s.dt * info.omega_max > kStabilityLimit)
    throw SceneError(fmt::format(
        "{}: time: dt = {:.4g} is past the stability limit: dt * omega_max = {:.3g} > {} "
        "(omega_max = sqrt(k/m_eff) = {:.4g}; dt/t_c = {:.3g}, t_c = {:.4g}). Lower dt below {:.4g} "
        "(dt_over_tc <= {:.3g}) or soften the contacts.",
        sc.source, s.dt, s.dt * info.omega_max, kStabilityLimit, info.omega_max, info.dt_over_tc(), info.t_contact,
        kStabilityLimit / info.omega_max, kStabilityLimit / info.omega_max / info.t_contact));
  // The drag is explicit too (core/forces/viscous_drag.hpp): the same margin on its relaxation rate.
  if (sc.fluid_viscosity > 0 && !overdamped) {
    const double g = drag_rate_max(s, sc.fluid_viscosity);
    if (s.dt * g > kStabilityLimit)
      throw SceneError(fmt::format(
          "{}: time: dt = {:.4g} is past the viscous drag's stability limit: dt * gamma_max = {:.3g} > {} "
          "(gamma_max = max(3 pi eta d / m, pi eta d^3 / I) = {:.4g} of the lightest grain, eta_f = {:.4g}). "
          "Lower dt below {:.4g}, or, for eta_f -> infinity, use overdamped dynamics.",
          sc.source, s.dt, s.dt * g, kStabilityLimit, g, sc.fluid_viscosity, kStabilityLimit / g));
  }
  if (sc.fluid) {  // explicit as well (core/forces/fluid_drag.hpp)
    const double g = fluid_drag_rate_max(s, *sc.fluid, sc.gravity ? sc.gravity->norm() : 0.0, flow_speed);
    if (s.dt * g > kStabilityLimit)
      throw SceneError(fmt::format(
          "{}: time: dt = {:.4g} is past the fluid drag's stability limit: dt * gamma_max = {:.3g} > {} (gamma_max = "
          "(dF/du) / m = {:.4g} at ten times the terminal settling speed or the clear fluid's top speed, rho_f = {:.4g}, "
          "eta_f = {:.4g}). Lower dt "
          "below {:.4g}.",
          sc.source, s.dt, s.dt * g, kStabilityLimit, g, sc.fluid->density, sc.fluid->viscosity, kStabilityLimit / g));
  }
  if (sc.lubrication) {
    const LubricationParams& lp = *sc.lubrication;
    // The Verlet list must hold every pair the term acts on: gaps up to h_max a.
    if (s.list.skin() < lp.h_max * s.particles.max_radius())
      throw SceneError(fmt::format("{}: neighbor.skin = {:.4g} is shorter than the lubrication range h_max a = {:.4g}: "
                                   "pairs in range would be missed; widen the skin",
                                   sc.source, s.list.skin(), lp.h_max * s.particles.max_radius()));
    const double g = lubrication_rate_max(s, lp);
    if (s.dt * g > kStabilityLimit)
      throw SceneError(fmt::format(
          "{}: time: dt = {:.4g} is past the lubrication's stability limit: dt * gamma_max = {:.3g} > {} "
          "(gamma_max = {:.4g}: the squeeze, shear or pump resistance at h_min = {:.3g} a over the lightest "
          "grains, eta_f = {:.4g}). Lower dt below {:.4g} or raise h_min.",
          sc.source, s.dt, s.dt * g, kStabilityLimit, g, lp.h_min, lp.viscosity, kStabilityLimit / g));
  }
  if (out) *out = info;
  return s;
}

}  // namespace demcheck
