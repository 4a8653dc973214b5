// SPDX-License-Identifier: MIT
// translate_to_lammps: the input script, data file and masses of a scene (see translate.hpp).
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/integrate/wall_drive.hpp"
#include "core/lammps/translate_detail.hpp"
#include "core/model/damping.hpp"
#include "core/scene/build.hpp"

namespace demcheck {

Vec3 to_lammps_frame(const Vec3& v, int dimension) {
  return dimension == 2 ? Vec3(v.x(), v.z(), v.y()) : v;
}
Vec3 to_lammps_frame_pseudo(const Vec3& w, int dimension) {
  return dimension == 2 ? Vec3(-w.x(), -w.z(), -w.y()) : w;
}

namespace {

using lammps_detail::num;

// LAMMPS axis of the core's axis a.
int lammps_axis(int a, int dimension) { return dimension == 2 && a > 0 ? 3 - a : a; }

// "1:40 43 50:61" for a sorted list of LAMMPS ids.
std::string id_ranges(const std::vector<std::int64_t>& ids) {
  std::string out;
  for (std::size_t k = 0; k < ids.size();) {
    std::size_t e = k;
    while (e + 1 < ids.size() && ids[e + 1] == ids[e] + 1) ++e;
    out += (out.empty() ? "" : " ") + (e == k ? std::to_string(ids[k]) : fmt::format("{}:{}", ids[k], ids[e]));
    k = e + 1;
  }
  return out;
}

// The image offset folded into LAMMPS's allowed tilt range [-Lx/2, Lx/2] (the data file's tilt and
// the start of the deck's tilt variable).
double lammps_tilt(const Box& box) {
  const double lx = box.length.x();
  double tilt = std::fmod(box.le_offset, lx);
  if (tilt > 0.5 * lx) tilt -= lx;
  if (tilt < -0.5 * lx) tilt += lx;
  return tilt;
}

std::string data_file(const Scene& sc, const System& s) {
  const Particles& p = s.particles;
  const int D = s.dimension;
  const Vec3 lo = to_lammps_frame(s.box.lo, D), len = to_lammps_frame(s.box.length, D);
  std::string t = fmt::format("LAMMPS data file: demcheck scene {} ({}D, {} particles; written by demcheck)\n\n",
                              sc.name, D, p.size());
  t += fmt::format("{} atoms\n2 atom types\n\n", p.size());
  for (int a = 0; a < 3; ++a)
    t += fmt::format("{} {} {}lo {}hi\n", num(lo[a]), num(lo[a] + len[a]), "xyz"[a], "xyz"[a]);
  if (s.box.lees_edwards) {
    const double tilt = lammps_tilt(s.box);
    t += D == 2 ? fmt::format("{} 0 0 xy xz yz\n", num(tilt)) : fmt::format("0 {} 0 xy xz yz\n", num(tilt));
  }
  t += "\nAtoms # sphere\n\n";
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec3 x = to_lammps_frame(p.x[i], D);
    // density only seeds rmass; masses.txt then sets the core's mass exactly
    const double rho = p.mass[i] / (4.0 / 3.0 * kPi * p.radius[i] * p.radius[i] * p.radius[i]);
    t += fmt::format("{} {} {} {} {} {} {}\n", p.id[i] + 1, p.is_free(i) ? 1 : 2, num(2.0 * p.radius[i]), num(rho),
                     num(x.x()), num(x.y()), num(x.z()));
  }
  t += "\nVelocities\n\n";
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec3 v = to_lammps_frame(p.v[i], D), w = to_lammps_frame_pseudo(p.omega[i], D);
    t += fmt::format("{} {} {} {} {} {} {}\n", p.id[i] + 1, num(v.x()), num(v.y()), num(v.z()), num(w.x()),
                     num(w.y()), num(w.z()));
  }
  return t;
}

std::string masses_file(const System& s) {
  const Particles& p = s.particles;
  std::string t = fmt::format("# exact per-atom masses (variable atomfile)\n{}\n", p.size());
  for (std::size_t i = 0; i < p.size(); ++i) t += fmt::format("{} {}\n", p.id[i] + 1, num(p.mass[i]));
  return t;
}

std::string coefficients(const LammpsParameters& q, double gamman, double gammat) {
  return fmt::format("{} {} {} {} {} {}{}", num(q.kn), num(q.kt), num(gamman), num(gammat), num(q.xmu), q.dampflag,
                     q.limit_damping ? " limit_damping" : "");
}

// A turning plane or a cylinder: a LAMMPS region (rotating rigidly with the wall's omega about its
// centre; a cylinder open at both ends, as the core's is infinite) and fix wall/gran/region on it.
std::string region_wall(const Wall& w, std::size_t k, const Box& box, int D, double dt, const std::string& style,
                        const std::string& coeffs) {
  std::string t;
  std::string shape;
  if (w.shape == Wall::Shape::Cylinder) {
    const Vec3 axis = to_lammps_frame(w.normal, D), c = to_lammps_frame(w.point, D);
    int a = 0;
    for (int q = 0; q < 3; ++q)
      if (axis[q] != 0) a = q;
    const int c1 = a == 0 ? 1 : 0, c2 = a == 2 ? 1 : 2;
    // this LAMMPS takes no INF bounds here: open ends one box length beyond the box
    const Vec3 lo = to_lammps_frame(box.lo, D), len = to_lammps_frame(box.length, D);
    shape = fmt::format("cylinder {} {} {} {} {} {} side in open 1 open 2", "xyz"[a], num(c[c1]), num(c[c2]),
                        num(w.radius), num(lo[a] - len[a]), num(lo[a] + 2.0 * len[a]));
  } else {
    const Vec3 n = to_lammps_frame(w.normal, D), x = to_lammps_frame(w.point, D);
    shape = fmt::format("plane {} {} {} {} {} {} side in", num(x.x()), num(x.y()), num(x.z()), num(n.x()), num(n.y()),
                        num(n.z()));
  }
  std::string rotate;
  if (w.rotates()) {
    // Right-handed about the pseudovector omega in LAMMPS's frame; theta(step n) = |omega| n dt.
    // The axis must be a unit vector: Region::set_velocity multiplies the angular rate by the axis
    // as given, not by its normalised copy (an axis (0, 0.2, 0) would turn the wall 5 times slower).
    const Vec3 om = to_lammps_frame_pseudo(w.omega, D), c = to_lammps_frame(w.center, D);
    const Vec3 u = om.normalized();
    t += fmt::format("variable theta{} equal {}*step*{}\n", k, num(om.norm()), num(dt));
    rotate = fmt::format(" rotate v_theta{} {} {} {} {} {} {}", k, num(c.x()), num(c.y()), num(c.z()), num(u.x()),
                         num(u.y()), num(u.z()));
  }
  t += fmt::format("region wall{} {}{} units box\n", k, shape, rotate);
  t += fmt::format("fix wall{} free wall/gran/region {} {} region wall{}  # {}\n", k, style, coeffs, k, w.name);
  return t;
}

}  // namespace

LammpsDeck translate_to_lammps(const Scene& sc, const TranslateOptions& opt) {
  System s = build_system(sc);
  apply_shear_drive(s);  // a drive's wall speeds (constant without pressure control)
  sync_glued_velocities(s);
  return translate_state_to_lammps(sc, s, opt);
}

LammpsDeck translate_state_to_lammps(const Scene& sc, const System& s, const TranslateOptions& opt) {
  lammps_detail::check_expressible(sc, s);
  lammps_detail::Derived der = lammps_detail::derive_parameters(sc, s, opt);
  const LammpsParameters& q = der.params;
  const int D = s.dimension;
  const Particles& p = s.particles;

  LammpsDeck deck;
  deck.params = q;
  deck.notes = der.notes;
  deck.exact = der.exact;
  deck.same_time_scheme = der.same_time_scheme;
  deck.dimension = D;
  deck.dt = s.dt;
  deck.steps = opt.steps > 0 ? opt.steps : std::max<std::int64_t>(0, scene_steps(sc, s.dt) - s.step);
  deck.dump_every = opt.dump_every > 0 ? opt.dump_every
                    : sc.output_every > 0 ? std::max<std::int64_t>(1, std::llround(sc.output_every / s.dt))
                                          : deck.steps;
  deck.check_every = opt.check_every;
  deck.particles = p.size();
  deck.contacts = opt.contacts;
  deck.scene_name = sc.name;
  deck.le_velocity = s.box.le_velocity();
  deck.le_length_x = s.box.length.x();
  deck.data = data_file(sc, s);
  deck.masses = masses_file(s);

  bool any_glued = false;
  for (std::size_t i = 0; i < p.size(); ++i) any_glued = any_glued || !p.is_free(i);
  std::string t;
  const auto line = [&t](const std::string& l) { t += l + "\n"; };
  line(fmt::format("# demcheck: scene {} ({}) translated for LAMMPS 29 Sep 2021 - Update 2", sc.name, sc.source));
  line(fmt::format("# {} translation; notes in crosscheck.json / LammpsDeck::notes", deck.exact ? "exact" : "APPROXIMATE"));
  line("units lj");
  line(fmt::format("dimension {}", D));
  line("atom_style sphere");
  line("atom_modify map array");
  std::string bc = "boundary";
  for (int a = 0; a < 3; ++a) {
    const int core_axis = D == 2 && a > 0 ? 3 - a : a;
    bc += (D == 2 && a == 2) || s.box.periodic[core_axis] ? " p" : " m";
  }
  line(bc);
  line("newton on");
  line("comm_modify vel yes");
  line(fmt::format("read_data {}", LammpsDeck::kData));
  line(fmt::format("variable mass atomfile {}", LammpsDeck::kMasses));
  line("set group all mass v_mass");
  line("group free type 1");
  if (any_glued) line("group glued type 2");
  line(fmt::format("pair_style {} {}", q.pair_style, coefficients(q, q.gamman, q.gammat)));
  line("pair_coeff * *");
  line(fmt::format("neighbor {} bin", num(s.list.skin())));
  line(std::string("neigh_modify delay 0 every 1 check yes") + (any_glued ? " exclude group glued glued" : ""));
  line(fmt::format("timestep {}", num(s.dt)));
  line(fmt::format("fix integrate free nve/sphere{}", sc.particles.shape == Shape::Disk ? " disc" : ""));
  for (std::size_t g = 0; g < s.groups.size(); ++g) {
    std::vector<std::int64_t> ids;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.group[i] == static_cast<std::int32_t>(g)) ids.push_back(p.id[i] + 1);
    if (ids.empty()) continue;
    const Vec3 v = to_lammps_frame(s.groups[g].velocity, D);
    line(fmt::format("group rigid{} id {}", g, id_ranges(ids)));
    line(fmt::format("fix move{} rigid{} move linear {} {} {}", g, g, num(v.x()), num(v.y()), num(v.z())));
  }
  if (any_glued) line("fix freeze glued freeze  # m_eff = m_free for free-glued pairs, as in the core");
  const std::string wall_style = q.pair_style == "gran/hooke/history" ? "hooke/history" : "hertz/history";
  for (std::size_t k = 0; k < s.walls.size(); ++k) {
    const Wall& w = s.walls[k];
    const std::string coeffs = coefficients(q, q.gamman_wall, q.gammat_wall);
    if (w.shape == Wall::Shape::Cylinder || w.rotates()) {
      t += region_wall(w, k, s.box, D, s.dt, wall_style, coeffs);
      continue;
    }
    int axis = 0;
    for (int a = 0; a < 3; ++a)
      if (w.normal[a] != 0) axis = a;
    const int la = lammps_axis(axis, D);
    const std::string at = num(w.point[axis]);
    std::string shear;
    for (int a = 0; a < 3; ++a)
      if (w.velocity[a] != 0) shear = fmt::format(" shear {} {}", "xyz"[lammps_axis(a, D)], num(w.velocity[a]));
    line(fmt::format("fix wall{} free wall/gran {} {} {}plane {} {}{}  # {}", k, wall_style, coeffs, "xyz"[la],
                     w.normal[axis] > 0 ? at : "NULL", w.normal[axis] > 0 ? "NULL" : at, shear, w.name));
  }
  if (sc.gravity && sc.gravity->norm() > 0) {
    const Vec3 g = to_lammps_frame(*sc.gravity, D);
    line(fmt::format("fix gravity free gravity {} vector {} {} {}", num(g.norm()), num(g.x()), num(g.y()), num(g.z())));
  }
  if (s.box.lees_edwards) {
    // tilt(step n) = gdot L (n + 1) dt: the ghosts that step n+1's forces see then carry the core's
    // offset gdot L t_{n+1}; erate would leave them one step behind (fix deform acts at end of step).
    // fix deform's variable style gives the change of the tilt from its initial value: a state taken
    // mid-run starts from its own offset through the data file's tilt, not through the variable.
    line(fmt::format("variable le_tilt equal {}*(step+1)*{}", num(deck.le_velocity), num(s.dt)));
    line(fmt::format("variable le_rate equal {}", num(deck.le_velocity)));
    line(fmt::format("fix lees_edwards all deform 1 {} variable v_le_tilt v_le_rate remap v", D == 2 ? "xy" : "xz"));
  }
  if (D == 2) line("fix plane all enforce2d");
  const std::string cols = "id type radius mass x y z vx vy vz omegax omegay omegaz";
  line(fmt::format("dump atoms all custom {} {} {}", deck.dump_every, LammpsDeck::kAtoms, cols));
  line("dump_modify atoms time yes format float %.17g sort id");
  if (opt.contacts) {
    line("compute pid all property/local patom1 patom2 cutoff radius");
    line("compute pf all pair/local dist fx fy fz p1 p2 p3 cutoff radius");
    line(fmt::format("dump contacts all local {} {} c_pid[1] c_pid[2] c_pf[1] c_pf[2] c_pf[3] c_pf[4] c_pf[5] "
                     "c_pf[6] c_pf[7]", deck.dump_every, LammpsDeck::kContacts));
    line("dump_modify contacts time yes format float %.17g");
  }
  if (opt.check_every > 0) {
    line(fmt::format("dump check all custom {} {} {}", opt.check_every, LammpsDeck::kCheck, cols));
    line("dump_modify check time yes format float %.17g sort id");
  }
  line("thermo_style custom step atoms ke");
  line(fmt::format("thermo {}", std::max<std::int64_t>(1, deck.steps)));
  line(fmt::format("run {}", deck.steps));
  deck.input = t;

  if (s.box.lees_edwards)
    deck.notes.push_back("Lees-Edwards: LAMMPS's first step still sees the initial tilt 0 where the core's images have "
                         "moved by gdot L dt (from the second step on they agree); only contacts through the z face that "
                         "exist at t = 0 feel it.");
  if (sc.neighbor_mode == "brute_force")
    deck.notes.push_back("neighbor.mode brute_force: LAMMPS uses its binned list (the contacts found are the same).");
  deck.notes.push_back(fmt::format("dt = {} ({} steps): LAMMPS runs without the core's stability checks (overlap, "
                                   "runaway speed).", num(s.dt), deck.steps));
  if (!s.walls.empty())
    deck.notes.push_back("wall contacts (fix wall/gran, fix wall/gran/region) are not pair interactions: they are absent "
                         "from LAMMPS's contacts.dump, so its contact stress misses them.");
  for (const Wall& w : s.walls)
    if (w.rotates()) {
      deck.notes.push_back("turning walls: LAMMPS's region takes its angular velocity from the change of its angle over "
                           "the last step, so it is 0 in the set-up force call of step 0 (the core's is omega from the "
                           "start); a generated packing starts clear of every wall, so only a state with wall contacts "
                           "at its first step feels it.");
      break;
    }
  if (s.step > 0) {
    deck.notes.push_back(fmt::format("started from the core's state at step {} (t = {}); LAMMPS counts steps and time from "
                                     "0.", s.step, num(s.time)));
    if (q.gamman > 0 || q.gammat > 0 || q.gamman_wall > 0 || q.gammat_wall > 0) {
      deck.exact = false;
      deck.notes.push_back("approximate: LAMMPS's set-up force pass gives the dashpots the state's full-step velocities, "
                           "where the core's next step uses the forces of its last step (half-step velocities): the "
                           "first kick differs at first order in dt/t_c.");
    }
    if (s.model.tangential == ContactModel::Tangential::History) {
      deck.exact = false;
      deck.notes.push_back("approximate: LAMMPS starts every contact's tangential history from 0, where the core's "
                           "contacts carry theirs: the trajectories part from the first step (bulk rows only).");
    }
  }
  if (deck.contacts)
    deck.notes.push_back("LAMMPS's compute pair/local recomputes contact forces at output from end-of-step velocities; "
                         "with dashpots they differ slightly from the forces that moved the grains (the core's).");
  return deck;
}

}  // namespace demcheck
