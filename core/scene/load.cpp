// SPDX-License-Identifier: MIT
// Scene YAML -> Scene, with every error pointing at file:line:column and the key (design.md §5).
#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "core/scene/scene.hpp"
#include "core/util/input_error.hpp"
#include "core/util/yaml_reader.hpp"

namespace demcheck {

namespace {

// Vectors are written with D components: (x, z) in 2D, (x, y, z) in 3D.
Vec3 read_vec(const MapReader& m, const std::string& key, int dim) {
  const std::vector<double> v = m.list<double>(key, static_cast<std::size_t>(dim));
  return dim == 2 ? Vec3(v[0], 0.0, v[1]) : Vec3(v[0], v[1], v[2]);
}
Vec3 read_vec_or(const MapReader& m, const std::string& key, int dim, const Vec3& fallback) {
  return m.has(key) ? read_vec(m, key, dim) : fallback;
}

void load_particles(const MapReader& m, Scene& sc) {
  ParticleSpec& p = sc.particles;
  p.shape = m.choice("shape", {"sphere", "disk"}, sc.dimension == 2 ? "disk" : "sphere") == "disk"
                ? Shape::Disk : Shape::Sphere;
  if (p.shape == Shape::Disk && sc.dimension == 3) throw m.error("shape", "disks need dimension: 2");
  p.density = m.positive_or<double>("density", 1.0);
  p.seed = static_cast<std::uint64_t>(m.nonnegative_or<std::int64_t>("seed", 1));
  const bool has_list = m.has("list"), has_count = m.has("count");
  if (has_list == has_count)
    throw m.error_here("give either 'list' (explicit particles) or 'count' (a generated packing)");
  if (has_list) {
    for (const MapReader& e : m.list_of_maps("list")) {
      ExplicitParticle q;
      q.x = read_vec(e, "position", sc.dimension);
      q.v = read_vec_or(e, "velocity", sc.dimension, Vec3::Zero());
      if (e.has("omega")) {
        // 2D: rotation about y only, given as one number; 3D: a vector.
        if (sc.dimension == 2) q.omega = Vec3(0, e.required<double>("omega"), 0);
        else q.omega = read_vec(e, "omega", 3);
      }
      q.radius = e.positive<double>("radius");
      q.fixed = e.optional<bool>("fixed", false);
      e.finish();
      p.list.push_back(q);
    }
    if (p.list.empty()) throw m.error("list", "expected at least one particle");
    m.finish();
    return;
  }
  GeneratedParticles g;
  g.count = static_cast<std::size_t>(m.positive<std::int64_t>("count"));
  if (static_cast<std::int64_t>(g.count) > sc.max_particles)
    throw m.error("count", "at most " + std::to_string(sc.max_particles) +
                               " particles (limits.max_particles); refused before allocating");
  const MapReader d = m.map("diameter");
  g.mean_diameter = d.positive<double>("mean");
  g.spread = d.in_range_or<double>("spread", 0.0, 0.9, 0.0);
  d.finish();
  if (auto pk = m.optional_map("packing")) {
    g.method = pk->choice("method", {"random", "lattice"}, "random");
    if (pk->has("region")) {
      const MapReader r = pk->map("region");
      std::array<Vec3, 2> box{read_vec(r, "lo", sc.dimension), read_vec(r, "hi", sc.dimension)};
      for (int a = 0; a < 3; ++a)
        if (!(sc.dimension == 2 && a == 1) && !(box[1][a] > box[0][a]))
          throw pk->error("region", "expected hi > lo on every axis");
      // A region reaching out of the domain would place grains outside it (and, far out, overflow
      // the packing grid's integer cells: found by verification/fuzz).
      for (int a = 0; a < 3; ++a) {
        if (sc.dimension == 2 && a == 1) continue;
        const double dlo = sc.origin[a], dhi = sc.origin[a] + sc.domain[a];
        if (!(box[0][a] >= dlo && box[1][a] <= dhi))
          throw pk->error("region", fmt::format("expected a region inside the domain: along {} it spans [{:.6g}, {:.6g}], "
                                                "the domain [{:.6g}, {:.6g}]",
                                                "xyz"[a], box[0][a], box[1][a], dlo, dhi));
      }
      r.finish();
      g.region = box;
    }
    pk->finish();
  }
  if (auto iv = m.optional_map("initial_velocity")) {
    g.temperature = iv->nonnegative_or<double>("temperature", 0.0);
    g.affine_shear = iv->optional<bool>("affine_shear", false);
    iv->finish();
  }
  p.generate = g;
  m.finish();
}

void load_contact(const MapReader& m, Scene& sc) {
  const MapReader n = m.map("normal");
  NormalSpec& ns = sc.normal;
  ns.law = n.choice("law", {"linear", "hertz"});
  if (ns.law == "linear") {
    ns.stiffness = n.positive<double>("stiffness");
  } else {
    const bool k = n.has("stiffness"), y = n.has("youngs_modulus");
    if (k == y) throw n.error_here("hertz needs exactly one of 'stiffness' (k_H) or 'youngs_modulus'");
    if (k) ns.stiffness = n.positive<double>("stiffness");
    else ns.youngs_modulus = n.positive<double>("youngs_modulus");
    ns.poisson_ratio = n.in_range_or<double>("poisson_ratio", -0.99, 0.4999, 0.3);
  }
  ns.damping = n.choice("damping", {"restitution", "lammps_gamman", "none"},
                        n.has("gamman") ? "lammps_gamman" : (n.has("restitution") ? "restitution" : "none"));
  if (ns.damping == "restitution") {
    ns.restitution = n.required<double>("restitution");
    if (!(ns.restitution > 0 && ns.restitution <= 1))
      throw n.error("restitution", "expected a restitution coefficient in (0, 1], got " + std::to_string(ns.restitution));
  } else if (ns.damping == "lammps_gamman") {
    ns.gamman = n.nonnegative<double>("gamman");
  }
  ns.clip_attractive = n.optional<bool>("clip_attractive", false);
  n.finish();

  TangentialSpec& ts = sc.tangential;
  if (auto t = m.optional_map("tangential")) {
    ts.law = t->choice("law", {"none", "history"});
    if (ts.law == "history") {
      ts.friction = t->nonnegative<double>("friction");
      if (ns.law == "linear") ts.stiffness_ratio = t->positive_or<double>("stiffness_ratio", 0.5);
      ts.damping = t->choice("damping", {"ratio", "lammps_gammat", "none"},
                             t->has("gammat") ? "lammps_gammat" : "ratio");
      if (ts.damping == "ratio") ts.damping_ratio = t->nonnegative_or<double>("damping_ratio", 1.0);
      if (ts.damping == "lammps_gammat") ts.gammat = t->nonnegative<double>("gammat");
      ts.convention = t->choice("convention", {"coulomb", "lammps", "liggghts"}, "coulomb");
      if (ts.friction == 0)
        throw t->error("friction", "friction 0 with law: history stores a history that never acts; use law: none");
    }
    t->finish();
  }
  m.finish();
}

void load_domain(const MapReader& m, Scene& sc) {
  const std::vector<double> size = m.list<double>("size", static_cast<std::size_t>(sc.dimension));
  for (double s : size)
    if (!(s > 0)) throw m.error("size", "expected positive edge lengths");
  sc.domain = sc.dimension == 2 ? Vec3(size[0], 1.0, size[1]) : Vec3(size[0], size[1], size[2]);
  sc.origin = read_vec_or(m, "origin", sc.dimension, Vec3::Zero());
  if (m.has("periodic")) {
    for (const std::string& a : m.list<std::string>("periodic")) {
      const int k = a == "x" ? 0 : a == "y" ? 1 : a == "z" ? 2 : -1;
      if (k < 0 || (sc.dimension == 2 && k == 1))
        throw m.error("periodic", "expected axis names from " + std::string(sc.dimension == 2 ? "[x, z]" : "[x, y, z]") + ", got '" + a + "'");
      sc.periodic[k] = true;
    }
  }
  if (auto c = m.optional_map("compress")) {
    const std::vector<double> to = c->list<double>("to", static_cast<std::size_t>(sc.dimension));
    sc.compress_to = sc.dimension == 2 ? Vec3(to[0], sc.domain.y(), to[1]) : Vec3(to[0], to[1], to[2]);
    sc.compress_duration = c->positive<double>("duration");
    c->finish();
    for (int a = 0; a < 3; ++a) {
      if (sc.dimension == 2 && a == 1) continue;
      if (!(sc.compress_to[a] > 0))
        throw m.error("compress", "expected positive target edges in 'to'");
      if (sc.compress_to[a] != sc.domain[a] && !sc.periodic[a])
        throw m.error("compress", fmt::format("the box can only be compressed along periodic axes; {} is not periodic", "xyz"[a]));
    }
  }
  if (auto le = m.optional_map("lees_edwards")) {
    sc.lees_edwards_rate = le->required<double>("shear_rate");
    le->finish();
    if (!sc.periodic[0] || !sc.periodic[2])
      throw m.error("lees_edwards", "Lees-Edwards images need periodic: [x, z] (flow x, gradient z)");
  }
  m.finish();
}

void load_walls(const MapReader& root, Scene& sc) {
  for (const MapReader& w : root.list_of_maps("walls")) {
    WallSpec ws;
    ws.type = w.choice("type", {"plane", "cylinder", "glued"});
    ws.name = w.optional<std::string>("name", ws.type + std::to_string(sc.walls.size()));
    ws.velocity = read_vec_or(w, "velocity", sc.dimension, Vec3::Zero());
    if (ws.type == "plane" || ws.type == "cylinder") {
      const std::string dir = ws.type == "plane" ? "normal" : "axis";
      // In 2D the flow plane is x-z: a cylinder (a drum of disks) has its axis along y.
      const bool implicit_axis = ws.type == "cylinder" && sc.dimension == 2;
      if (implicit_axis && w.has("axis")) throw w.error("axis", "a 2D cylinder's axis is y, normal to the x-z plane: leave 'axis' out");
      ws.normal = implicit_axis ? Vec3(Vec3::UnitY()) : read_vec(w, dir, sc.dimension);
      if (ws.normal.norm() == 0) throw w.error(dir, "expected a non-zero " + dir);
      ws.normal.normalize();
      ws.point = read_vec(w, "point", sc.dimension);
      ws.center = ws.point;
      if (ws.type == "cylinder") {
        ws.radius = w.positive<double>("radius");
      }
      if (w.has("rotation_rate")) {
        ws.rotation_rate = w.required<double>("rotation_rate");
        if (!std::isfinite(ws.rotation_rate)) throw w.error("rotation_rate", "expected a finite number");
        if (w.has("velocity") && ws.velocity.norm() > 0)
          throw w.error("rotation_rate", "a wall either translates (velocity) or turns about its axis (rotation_rate), not both");
      }
      if (ws.type == "plane" && w.has("center")) {
        if (ws.rotation_rate == 0) throw w.error("center", "a rotation centre only matters with 'rotation_rate'");
        ws.center = read_vec(w, "center", sc.dimension);
      }
    } else {
      ws.side = w.choice("side", {"bottom", "top"});
      ws.thickness = w.positive_or<double>("thickness", 3.0);
      ws.packing = w.choice("packing", {"random", "lattice"}, "random");
      if (sc.periodic[2]) throw w.error("side", "glued walls bound z, which must not be periodic");
      ws.pressure = w.positive_or<double>("pressure", 0.0);
      ws.mass = w.positive_or<double>("mass", 0.0);
      if (ws.mass > 0 && ws.pressure == 0) throw w.error("mass", "a wall mass only matters with 'pressure'");
      ws.damping = w.nonnegative_or<double>("damping", 0.0);
      if (ws.damping > 0 && ws.pressure == 0) throw w.error("damping", "a wall damping only matters with 'pressure'");
      if (ws.pressure > 0 && w.has("velocity") && ws.velocity.z() != 0)
        throw w.error("velocity", "a pressure-controlled wall moves in z by itself; give no z velocity");
    }
    w.finish();
    sc.walls.push_back(ws);
  }
}

void load_time(const MapReader& t, Scene& sc) {
  const bool has_dt = t.has("dt"), has_frac = t.has("dt_over_tc");
  if (has_dt == has_frac) throw t.error_here("give exactly one of 'dt' or 'dt_over_tc'");
  if (has_dt) sc.dt = t.positive<double>("dt");
  else sc.dt_over_tc = t.positive<double>("dt_over_tc");
  const bool has_dur = t.has("duration"), has_steps = t.has("steps");
  if (has_dur == has_steps) throw t.error_here("give exactly one of 'duration' or 'steps'");
  if (has_dur) sc.duration = t.positive<double>("duration");
  else sc.steps = t.positive<std::int64_t>("steps");
  sc.scheme = t.choice("scheme", {"consistent", "lammps", "overdamped"}, "consistent");
  sc.impact_speed = t.positive_or<double>("impact_speed", 0.0);
  t.finish();
}

}  // namespace

Scene load_scene_text(const std::string& text, const std::string& name) {
  const YamlDoc doc = YamlDoc::from_string(text, name);
  const MapReader root = doc.root();
  Scene sc;
  sc.source = name;
  sc.text = text;
  sc.name = root.required<std::string>("scene");
  if (auto u = root.optional_map("units")) {
    for (const std::string& k : u->keys()) sc.units += (sc.units.empty() ? "" : ", ") + k + ": " + u->required<std::string>(k);
    u->finish();
  }
  sc.dimension = root.required<int>("dimension");
  if (sc.dimension != 2 && sc.dimension != 3) throw root.error("dimension", "expected 2 or 3, got " + std::to_string(sc.dimension));
  if (auto lim = root.optional_map("limits")) {
    sc.max_particles = lim->positive_or<std::int64_t>("max_particles", sc.max_particles);
    lim->finish();
  }
  load_domain(root.map("domain"), sc);
  load_particles(root.map("particles"), sc);
  load_contact(root.map("contact"), sc);
  if (root.has("walls")) load_walls(root, sc);
  if (root.has("forces"))
    for (const MapReader& f : root.list_of_maps("forces")) {
      // Each entry names one force term; unknown names are errors (finish() lists the known ones).
      if (f.has("gravity")) {
        if (sc.gravity) throw f.error("gravity", "gravity is given twice");
        sc.gravity = read_vec(f, "gravity", sc.dimension);
      }
      if (f.has("viscous_drag")) {
        if (sc.fluid_viscosity > 0) throw f.error("viscous_drag", "viscous_drag is given twice");
        const MapReader vd = f.map("viscous_drag");
        sc.fluid_viscosity = vd.positive<double>("viscosity");
        sc.fluid_viscosity_from = vd.nonnegative_or<double>("from", 0.0);
      }
      if (f.has("fluid")) {
        if (sc.fluid) throw f.error("fluid", "fluid is given twice");
        const MapReader fl = f.map("fluid");
        FluidParams fp;
        fp.density = fl.positive<double>("density");
        fp.viscosity = fl.positive<double>("viscosity");
        if (auto fw = fl.optional_map("flow")) {
          // The 1D RANS flow driven by the Shields number at its top (core/fluid/rans1d.hpp).
          FluidFlowParams q;
          q.shields = fw->positive<double>("shields");
          q.mixing_length = fw->choice("mixing_length", {"van_driest", "li_sawamoto"}, "van_driest");
          q.kappa = fw->positive_or<double>("kappa", q.kappa);
          q.bottom = fw->optional<double>("bottom", sc.origin.z());
          q.top = fw->optional<double>("top", sc.origin.z() + sc.domain.z());
          if (!(q.top > q.bottom)) throw fw->error("top", "expected top > bottom (the fluid grid's z range)");
          const double spacing = fw->positive_or<double>("spacing", 0.1);
          const double cells = std::ceil((q.top - q.bottom) / spacing);  // checked before the conversion
          if (!(cells <= 100000)) throw fw->error("spacing", "more than 1e5 fluid cells: a coarser spacing");
          q.cells = std::max<std::size_t>(2, std::size_t(cells));
          q.every = fw->in_range_or<int>("every", 1, 100000, q.every);
          q.from = fw->nonnegative_or<double>("from", 0.0);
          q.start_from_rest = fw->choice("start", {"steady", "rest"}, "steady") == "rest";
          fw->finish();
          fp.flow = q;
        }
        fl.finish();
        sc.fluid = fp;
      }
      if (f.has("lubrication")) {
        if (sc.lubrication) throw f.error("lubrication", "lubrication is given twice");
        const MapReader lu = f.map("lubrication");
        LubricationParams lp;
        lp.viscosity = lu.positive<double>("viscosity");
        lp.h_min = lu.positive_or<double>("h_min", lp.h_min);
        lp.h_max = lu.positive_or<double>("h_max", lp.h_max);
        if (!(lp.h_max > lp.h_min)) throw lu.error("h_max", "expected h_max > h_min (both in units of the smaller radius)");
        lu.finish();
        sc.lubrication = lp;
      }
      f.finish();
    }
  if (auto dr = root.optional_map("drive")) {
    sc.drive_shear_rate = dr->positive<double>("mean_shear_rate");
    dr->finish();
    int bottom = 0, top = 0;
    for (const WallSpec& w : sc.walls) {
      if (w.type != "glued") continue;
      (w.side == "bottom" ? bottom : top) += 1;
      if (w.velocity.x() != 0)
        throw dr->error("mean_shear_rate", "the drive sets the glued walls' x velocities (-/+ gdot H / 2); remove "
                                           "the x velocity of wall '" + w.name + "'");
    }
    if (bottom != 1 || top != 1)
      throw dr->error("mean_shear_rate", "a mean shear rate needs one glued wall on each side (bottom and top)");
  }
  if (sc.fluid && sc.fluid_viscosity > 0)
    throw root.error("forces", "fluid (a fluid at rest: buoyancy and drag) and viscous_drag (Stokes drag against the "
                               "imposed shear) are two models of the fluid: give one");
  if (sc.fluid_viscosity > 0 && !(sc.drive_shear_rate > 0 || sc.lees_edwards_rate != 0))
    throw root.error("forces", "viscous_drag acts against the imposed shear flow: it needs drive.mean_shear_rate "
                               "(glued walls) or domain.lees_edwards");

  load_time(root.map("time"), sc);
  if (sc.scheme == "overdamped") {
    const MapReader t = root.map("time");
    if (!(sc.fluid_viscosity > 0))
      throw t.error("scheme", "overdamped dynamics balance the forces with the Stokes drag: give "
                              "forces: [{viscous_drag: {viscosity: eta_f}}] (and an imposed shear)");
    if (sc.fluid_viscosity_from > 0)
      throw t.error("scheme", "overdamped dynamics are the drag: viscous_drag.from cannot switch it off");
    if (sc.gravity || sc.lubrication || sc.fluid)
      throw t.error("scheme", "overdamped dynamics are the eta_f -> infinity suspension: contacts and the drag only, "
                              "no gravity or lubrication");
  }
  if (auto nb = root.optional_map("neighbor")) {
    sc.skin = nb->positive_or<double>("skin", 0.0);
    sc.neighbor_mode = nb->choice("mode", {"verlet", "brute_force"}, "verlet");
    nb->finish();
  }
  if (auto o = root.optional_map("output")) {
    sc.output_file = o->optional<std::string>("file", "");
    sc.output_every = o->nonnegative_or<double>("every", 0.0);
    sc.output_contacts = o->optional<bool>("contacts", true);
    if (auto cs = o->optional_map("contact_stress")) {
      sc.contact_stress = true;
      sc.contact_stress_bin = cs->positive_or<double>("bin", 0.0);
      sc.contact_stress_samples_per_tc = cs->positive_or<double>("samples_per_tc", 10.0);
      cs->finish();
      // The sampler's bins are those of the built box; a compressed box would leave them behind.
      if (sc.compress_duration > 0)
        throw o->error("contact_stress", "the contact stress is sampled in bins of the built box, and domain.compress "
                                         "changes the box: sample a run without compression");
    }
    sc.xdmf = o->optional<bool>("xdmf", true);
    sc.lammps_dump = o->optional<std::string>("lammps_dump", "");
    o->finish();
  }
  if (auto st = root.optional_map("stability")) {
    sc.max_overlap_fraction = st->in_range_or<double>("max_overlap_fraction", 1e-6, 1.0, sc.max_overlap_fraction);
    sc.check_every = st->positive_or<std::int64_t>("check_every", sc.check_every);
    st->finish();
  }
  root.finish();
  return sc;
}

Scene load_scene_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, 0, "", "cannot open the scene file");
  std::stringstream ss;
  ss << in.rdbuf();
  return load_scene_text(ss.str(), path);
}

}  // namespace demcheck
