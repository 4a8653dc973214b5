// SPDX-License-Identifier: MIT
// The mapping table (as data) and the LAMMPS coefficients of a scene's contact model.
#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "core/lammps/translate_detail.hpp"
#include "core/model/damping.hpp"

namespace demcheck {

const std::vector<MappingRow>& lammps_mapping_table() {
  static const std::vector<MappingRow> rows = {
      {"contact.normal.law: linear", "pair_style gran/hooke/history kn kt gamman gammat xmu dampflag",
       "kn = stiffness (force/distance)", "always"},
      {"contact.normal.law: hertz", "pair_style gran/hertz/history (same coefficients)",
       "kn = (4/3) Y* (pressure units; LAMMPS multiplies by sqrt(R_eff delta))",
       "with damping lammps_gamman or none; restitution (constant-e Hertz) is refused"},
      {"contact.normal.damping: lammps_gamman", "gamman", "gamman = gamman", "always"},
      {"contact.normal.damping: restitution", "gamman",
       "gamman = 2 zeta(e) sqrt(kn / m_eff), zeta = -ln e / sqrt(pi^2 + ln^2 e); LAMMPS multiplies by m_eff",
       "when every pair has the same m_eff (walls: every grain the same mass), or e = 1; else refused, or "
       "the mean pair (m_eff of two grains of the mean mass) with allow_approximate and the e range in notes"},
      {"contact.normal.damping: none", "gamman", "gamman = 0", "always"},
      {"contact.normal.clip_attractive: true", "limit_damping (pair_style and fix wall/gran)",
       "the normal force is cut at 0", "always"},
      {"contact.tangential.law: none", "xmu = 0, kt = 2/7 kn, gammat = 0, dampflag 0",
       "LAMMPS's tangential force is then exactly 0 (and so the torque)", "always"},
      {"contact.tangential.law: history", "xmu, kt",
       "xmu = friction; linear: kt = stiffness_ratio * kn; hertz: kt = 8 G* (pressure units)", "always"},
      {"contact.tangential.damping: ratio", "gammat, dampflag 1",
       "gammat = damping_ratio * gamman (the core's gamma_t = damping_ratio * gamma_n)",
       "as the normal damping"},
      {"contact.tangential.damping: lammps_gammat", "gammat, dampflag 1", "gammat = gammat", "always"},
      {"contact.tangential.damping: none", "gammat = 0, dampflag 0", "", "always"},
      {"contact.tangential.convention: lammps", "gran/*/history sliding rule",
       "the dashpot is folded into the history when sliding", "always"},
      {"contact.tangential.convention: coulomb or liggghts", "(none)",
       "LAMMPS has only its own sliding rule",
       "when friction = 0 or gammat = 0 (all rules then coincide); else refused, or approximate"},
      {"time.scheme: lammps", "fix nve/sphere (disc in 2D)",
       "velocity Verlet, dashpots see v(n+1/2); timestep dt; run N", "always"},
      {"time.scheme: consistent", "fix nve/sphere",
       "LAMMPS's dashpots see v(n+1/2): a first-order difference (e, t_c) is expected",
       "when there is no dashpot at all (then both schemes are the same algorithm)"},
      {"dimension: 2", "dimension 2, fix enforce2d, fix nve/sphere disc",
       "core x-z -> LAMMPS x-y: y <-> z for positions, velocities, forces; omega_z(LAMMPS) = -omega_y(core)",
       "always (lammps_xy_to_xz maps dumps back)"},
      {"particles (list or generated)", "read_data data.lammps (Atoms # sphere, Velocities) + masses.txt",
       "the built System's particles at %.17g; id = core id + 1; type 1 free, 2 glued/fixed; exact masses "
       "via variable atomfile + set mass",
       "always"},
      {"domain.periodic", "boundary p or m", "periodic axes p, others m (shrink-wrapped, never lose atoms)",
       "always"},
      {"domain.lees_edwards.shear_rate", "triclinic box, fix deform 1 xz (2D: xy) variable, remap v, comm_modify vel yes",
       "tilt = gdot L (step + 1) dt: LAMMPS's ghosts of step n+1 then sit where the core's images do "
       "(erate would lag one step); flow x, gradient z (2D: LAMMPS y)",
       "from the second step on; in the first step LAMMPS's images still sit at tilt 0 (contacts through the z face "
       "at t = 0 only)"},
      {"walls: plane", "fix wall/gran hooke/history (or hertz/history) ... xplane/yplane/zplane lo NULL (or NULL hi) [shear dim v]",
       "axis-aligned only; m_eff = m_i (gamman for walls computed with it)",
       "axis-aligned, on a non-periodic axis, moving only along the plane (one component); else refused"},
      {"walls: cylinder", "region cylinder dim c1 c2 R lo hi side in open 1 open 2 units box + fix wall/gran/region",
       "axis x, y or z (2D: the core's y is LAMMPS's z); open ends one box length beyond the box; m_eff = m_i",
       "linear law: always; Hertz: approximate (LAMMPS's concave wall radius -2 R_c gives R_eff = R 2R_c/(2R_c - R), "
       "the core R_eff = R), refused unless allow_approximate"},
      {"walls[].rotation_rate (plane or cylinder)",
       "variable theta equal |omega|*step*dt; region ... rotate v_theta cx cy cz ux uy uz; fix wall/gran/region",
       "right-handed about the unit vector of omega in LAMMPS's frame (2D: omega_LAMMPS = -P omega); the unit axis "
       "matters: Region::set_velocity multiplies the rate by the axis as given",
       "from step 1 (LAMMPS's region has omega 0 in the set-up force call: only contacts at t = 0 feel it); a turning "
       "wall that also translates is refused"},
      {"walls: glued", "group, fix move linear v, fix freeze, neigh_modify exclude group glued glued",
       "excluded from nve/sphere; fix freeze makes LAMMPS use m_eff = m_free for free-glued pairs as the core",
       "constant velocity (drive without pressure included); pressure-controlled walls are refused"},
      {"particles.list[].fixed: true", "as a glued wall at rest", "", "always"},
      {"forces: gravity", "fix gravity magnitude(g) vector gx gy gz (free grains)", "", "always"},
      {"neighbor.skin", "neighbor skin bin; neigh_modify delay 0 every 1 check yes", "", "always"},
      {"forces: viscous_drag, fluid, lubrication; time.scheme: overdamped", "—",
       "no counterpart in the GRANULAR package of this version", "refused (forces.viscous_drag, forces.fluid, "
       "forces.lubrication, time.scheme)"},
      {"domain.compress", "—",
       "fix deform remaps positions (remap x) or boundary velocities (remap v), not both: a box compressed while it "
       "shears is not expressible", "refused while the compression runs; translate_state_to_lammps continues a state "
       "after it (the box at its final size, the image offset as the data file's tilt)"},
      {"output", "dump custom (id type radius mass x y z vx vy vz omegax omegay omegaz, %.17g, time yes) "
                 "+ dump local (docs/lammps_dumps.md)",
       "", "wall/gran contacts are not in the dump local (not pair interactions)"},
  };
  return rows;
}

namespace lammps_detail {

std::string num(double x) { return fmt::format("{:.17g}", x); }

namespace {

bool equal_rel(double a, double b) { return std::fabs(a - b) <= 1e-14 * std::max(std::fabs(a), std::fabs(b)); }

double restitution_at(double kn, double gamman, double m_eff) {
  const double zeta = gamman / (2.0 * std::sqrt(kn / m_eff));
  return zeta >= 1.0 ? 0.0 : restitution_from_zeta(zeta);
}

std::string key_for_damping(const Scene& sc) {
  return sc.normal.damping == "restitution" ? "contact.normal.damping" : "contact.tangential.damping";
}

}  // namespace

Derived derive_parameters(const Scene& sc, const System& s, const TranslateOptions& opt) {
  Derived d;
  LammpsParameters& p = d.params;
  const ContactModel& m = s.model;
  const Particles& ps = s.particles;

  // Effective masses: free-free pairs, free-glued pairs (fix freeze: m_eff = m_free), walls (m_i).
  std::vector<double> mf;
  std::size_t nglued = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.is_free(i)) mf.push_back(ps.mass[i]);
    else ++nglued;
  }
  std::sort(mf.begin(), mf.end());
  double mean = 0;
  for (double x : mf) mean += x / static_cast<double>(mf.size());
  double pmin = std::numeric_limits<double>::infinity(), pmax = 0;
  if (mf.size() >= 2) {
    pmin = mf[0] * mf[1] / (mf[0] + mf[1]);
    const std::size_t n = mf.size();
    pmax = mf[n - 1] * mf[n - 2] / (mf[n - 1] + mf[n - 2]);
  }
  if (nglued > 0 && !mf.empty()) {
    pmin = std::min(pmin, mf.front());
    pmax = std::max(pmax, mf.back());
  }
  if (!(pmax > 0)) pmin = pmax = mean / 2;  // a single grain: no pair at all
  // one effective mass: that one (exact); several: the mean pair (approximate)
  const double pair_ref = equal_rel(pmin, pmax) ? pmin : mf.size() >= 2 ? mean / 2 : mean;
  p.meff_pair_min = pmin;
  p.meff_pair_max = pmax;
  p.meff_wall_min = mf.empty() ? 0 : mf.front();
  p.meff_wall_max = mf.empty() ? 0 : mf.back();
  const bool has_walls = !s.walls.empty();

  const bool linear = m.normal == ContactModel::Normal::Linear;
  const bool history = m.tangential == ContactModel::Tangential::History;
  if (linear) {
    p.pair_style = "gran/hooke/history";
    p.kn = m.linear.kn;
    p.limit_damping = m.linear.clip;
  } else {
    p.pair_style = "gran/hertz/history";
    p.kn = 4.0 / 3.0 * m.hertz.y_eff;
    p.limit_damping = m.hertz.clip;
    if (m.hertz.c_sqrt != 0 || (history && m.history.c_sqrt != 0))
      throw TranslateError(
          "contact.normal.damping",
          "restitution with law: hertz (constant restitution, damping ~ sqrt(m_eff k(delta))) has no LAMMPS "
          "29 Sep 2021 equivalent: gran/hertz/history damps with m_eff gamman sqrt(R delta), so e depends on the "
          "impact speed (0.9587 to 0.8469 over v = 0.01..10 for e = 0.9 at v = 1), and pair granular has no "
          "damping coeff_restitution (2024) while its damping tsuji gives e = 0.928 for 0.9. Use damping: "
          "lammps_gamman (exact: gran/hertz/history) or law: linear");
  }
  // gamma_n(m) = c_sqrt sqrt(m kn) + c_mass m  ->  LAMMPS gamman(m) = c_sqrt sqrt(kn / m) + c_mass.
  const double c_sqrt = linear ? m.linear.c_sqrt : 0.0, c_mass = linear ? m.linear.c_mass : m.hertz.c_mass;
  const auto gamman_at = [&](double me) { return c_sqrt * std::sqrt(p.kn / me) + c_mass; };
  p.gamman = gamman_at(pair_ref);
  const double wall_ref = !mf.empty() && equal_rel(mf.front(), mf.back()) ? mf.front() : mean;
  p.gamman_wall = mf.empty() ? 0.0 : gamman_at(wall_ref);
  const bool pair_exact = c_sqrt == 0 || equal_rel(pmin, pmax);
  const bool wall_exact = c_sqrt == 0 || !has_walls || equal_rel(p.meff_wall_min, p.meff_wall_max);

  if (history) {
    p.xmu = m.history.mu;
    p.kt = m.history.kt0;
    const double ct_sqrt = m.history.c_sqrt, ct_mass = m.history.c_mass;
    const auto gammat_at = [&](double me) { return ct_sqrt * std::sqrt(p.kt / me) + ct_mass; };
    p.gammat = gammat_at(pair_ref);
    p.gammat_wall = mf.empty() ? 0.0 : gammat_at(wall_ref);
  } else {
    p.xmu = 0;
    p.kt = p.kn * 2.0 / 7.0;  // any k_t > 0: with xmu = 0 LAMMPS's tangential force is exactly 0
    p.gammat = p.gammat_wall = 0;
  }
  p.dampflag = (p.gammat > 0 || p.gammat_wall > 0) ? 1 : 0;

  if (linear) {
    p.e_pair_min = restitution_at(p.kn, p.gamman, pmax);
    p.e_pair_max = restitution_at(p.kn, p.gamman, pmin);
    p.e_wall_min = has_walls ? restitution_at(p.kn, p.gamman_wall, p.meff_wall_max) : NAN;
    p.e_wall_max = has_walls ? restitution_at(p.kn, p.gamman_wall, p.meff_wall_min) : NAN;
    p.zeta_max = p.gamman / (2.0 * std::sqrt(p.kn / pmax));
    if (has_walls) p.zeta_max = std::max(p.zeta_max, p.gamman_wall / (2.0 * std::sqrt(p.kn / p.meff_wall_max)));
  } else {
    p.e_pair_min = p.e_pair_max = p.e_wall_min = p.e_wall_max = NAN;  // speed-dependent
    p.zeta_max = c_mass > 0 ? 1.0 : 0.0;  // a dashpot, of no fixed ratio
  }

  if (!pair_exact || !wall_exact) {
    const std::string what = fmt::format(
        "restitution {} maps to one LAMMPS gamman only when every contact has the same effective mass "
        "(gran/hooke/history multiplies gamman by m_eff, so e varies with m_eff); this scene's pairs span "
        "m_eff = {:.6g} .. {:.6g}{}: with gamman = {:.6g} (the mean pair, m_eff = {:.6g}) LAMMPS gives "
        "e = {:.4g} .. {:.4g}{}",
        sc.normal.restitution, pmin, pmax,
        has_walls ? fmt::format(", the walls m_eff = {:.6g} .. {:.6g}", p.meff_wall_min, p.meff_wall_max) : "",
        p.gamman, pair_ref, p.e_pair_min, p.e_pair_max,
        has_walls ? fmt::format(" (walls {:.4g} .. {:.4g})", p.e_wall_min, p.e_wall_max) : "");
    if (!opt.allow_approximate)
      throw TranslateError(key_for_damping(sc), what + ". Use damping: lammps_gamman, equal grains, or allow "
                                                       "approximate translations (--allow-approximate)");
    d.exact = false;
    d.notes.push_back("approximate: " + what + ".");
  }

  // The sliding rule matters only when a dashpot acts while sliding.
  const bool sliding_dashpot = history && p.xmu > 0 && (p.gammat > 0 || p.gammat_wall > 0);
  if (history && sliding_dashpot && m.history.convention != TangentialHistory::Convention::Lammps) {
    const std::string what = fmt::format(
        "convention {}: LAMMPS gran/*/history has only its own sliding rule (F_t capped at xmu |F_n| with the "
        "dashpot folded into the history); the core's '{}' rule gives a different tangential force and history "
        "once a contact slides (they agree while it sticks, or with gammat = 0)",
        sc.tangential.convention, sc.tangential.convention);
    if (!opt.allow_approximate)
      throw TranslateError("contact.tangential.convention",
                           what + ". Use convention: lammps, or allow approximate translations (--allow-approximate)");
    d.exact = false;
    d.notes.push_back("approximate: " + what + ".");
  }

  // A concave cylinder under Hertz: fix wall/gran/region gives the contact the wall radius -2 R_c,
  // so LAMMPS's R_eff = R 2R_c / (2R_c - R); the core keeps R_eff = R (the LIGGGHTS mesh rule).
  // The linear law does not see R_eff.
  for (std::size_t k = 0, rigid = 0; k < sc.walls.size() && !linear; ++k) {
    if (sc.walls[k].type == "glued") continue;
    const Wall& w = s.walls[rigid++];
    if (w.shape != Wall::Shape::Cylinder) continue;
    const double r = ps.max_radius(), ratio = std::sqrt(2.0 * w.radius / (2.0 * w.radius - r));
    const std::string what = fmt::format(
        "Hertz on the concave cylinder '{}' (R_c = {:.6g}): fix wall/gran/region uses a wall radius -2 R_c, so its "
        "contacts are stiffer than the core's (R_eff = R) by up to sqrt(2R_c / (2R_c - R)) = {:.6g} for R = {:.6g}",
        w.name, w.radius, ratio, r);
    if (!opt.allow_approximate)
      throw TranslateError(fmt::format("walls[{}].type", k),
                           what + ". Use law: linear (exact), or allow approximate translations (--allow-approximate)");
    d.exact = false;
    d.notes.push_back("approximate: " + what + ".");
  }

  const bool dashpot = p.gamman > 0 || p.gammat > 0 || p.gamman_wall > 0 || p.gammat_wall > 0;
  if (s.scheme == ContactScheme::Consistent && dashpot) {
    d.same_time_scheme = false;
    d.notes.push_back(
        "time.scheme consistent: LAMMPS's fix nve/sphere lets the dashpots see v(n+1/2) (the core's scheme: "
        "lammps); expect a first-order difference in dt/t_c (e, t_c, and every trajectory after a contact).");
  } else if (s.scheme == ContactScheme::Consistent) {
    d.notes.push_back("time.scheme consistent without any dashpot: the same algorithm as LAMMPS's fix nve/sphere.");
  }
  if (!linear && c_mass > 0)
    d.notes.push_back("gran/hertz/history with gamman: the restitution depends on the impact speed in both codes.");
  return d;
}

void check_expressible(const Scene& sc, const System& s) {
  // Physics the GRANULAR package of this LAMMPS has no counterpart for: refused, never dropped.
  if (sc.scheme == "overdamped")
    throw TranslateError("time.scheme", "overdamped dynamics (the Stokes drag balances the forces, no inertia) has no "
                                        "LAMMPS integrator for granular particles in this version");
  if (sc.fluid_viscosity > 0)
    throw TranslateError("forces.viscous_drag",
                         "Stokes drag and torque against the imposed affine flow: LAMMPS's fix viscous drags against rest "
                         "and has no torque against the flow's rotation");
  if (sc.fluid)
    throw TranslateError("forces.fluid", "buoyancy and the Camenen-type drag of a fluid at rest: fix viscous is a "
                                         "linear drag, and this LAMMPS has no Reynolds-number-dependent one");
  if (sc.lubrication)
    throw TranslateError("forces.lubrication", "the Ness & Sun squeeze, shear and pump lubrication with its cut-offs has "
                                               "no pair style combinable with gran/*/history in this LAMMPS");
  if (s.compress.active() && s.time < s.compress.duration)
    throw TranslateError("domain.compress",
                         "a box compressed while it shears: LAMMPS's fix deform remaps either the positions (remap x) or "
                         "the boundary velocities (remap v), not both; translate the state after the compression "
                         "(translate_state_to_lammps)");
  int rigid = 0;
  for (std::size_t k = 0; k < sc.walls.size(); ++k) {
    const WallSpec& w = sc.walls[k];
    const std::string key = fmt::format("walls[{}]", k);
    if (w.type == "glued") {
      if (w.pressure > 0)
        throw TranslateError(key + ".pressure",
                             "a pressure-controlled glued wall (z free under a confining stress) is not translated: "
                             "LAMMPS would need fix rigid with fix aveforce, whose integration differs from the core's "
                             "wall drive");
      continue;
    }
    const Wall& pw = s.walls[static_cast<std::size_t>(rigid++)];
    int axis = -1, nonzero = 0;
    for (int a = 0; a < 3; ++a)
      if (pw.normal[a] != 0) axis = a, ++nonzero;
    const bool cylinder = pw.shape == Wall::Shape::Cylinder;
    if (nonzero != 1 || std::fabs(std::fabs(pw.normal[axis]) - 1.0) > 0)
      throw TranslateError(key + (cylinder ? ".axis" : ".normal"),
                           cylinder ? "LAMMPS region cylinder has its axis along x, y or z only; this one is oblique"
                                    : "LAMMPS fix wall/gran has flat walls only along x, y or z (xplane, yplane, "
                                      "zplane); this wall's normal is not axis-aligned (an oblique region plane is not "
                                      "translated)");
    if (cylinder) {
      for (int a = 0; a < 3; ++a)
        if (a != axis && s.box.periodic[a])
          throw TranslateError(key + ".axis", fmt::format("a cylinder across the periodic axis {}: its region would "
                                                          "not be periodic in LAMMPS", "xyz"[a]));
    } else if (s.box.periodic[axis]) {
      throw TranslateError(key + ".normal", fmt::format("a wall normal to the periodic axis {}: LAMMPS fix wall/gran "
                                                        "refuses a wall in a periodic dimension", "xyz"[axis]));
    }
    if ((cylinder || pw.rotates()) && pw.velocity.squaredNorm() > 0)
      throw TranslateError(key + ".velocity", "a turning or cylindrical wall that also translates: the region would "
                                              "need move and rotate together, which this translator does not write");
    if (pw.velocity[axis] != 0)
      throw TranslateError(key + ".velocity",
                           "a plane wall moving along its normal: fix wall/gran can only wiggle (oscillate) a wall, "
                           "not translate it; use a glued wall or a wall at rest");
    int moving = 0;
    for (int a = 0; a < 3; ++a) moving += pw.velocity[a] != 0 ? 1 : 0;
    if (moving > 1)
      throw TranslateError(key + ".velocity",
                           "fix wall/gran shear moves a wall along one axis only; this wall moves along two");
  }
  if (s.drive.active())
    for (const RigidGroup& g : s.groups)
      if (g.pressure > 0) throw TranslateError("drive.mean_shear_rate", "a drive with a pressure-controlled wall");
}

}  // namespace lammps_detail
}  // namespace demcheck
