// SPDX-License-Identifier: MIT
// Cases under gravity (verification.md §2): free fall, slide-to-roll, incline, drop until rest.
// Units: d = 1, rho = 1, g = 1 unless stated; one particle on the plane wall z = 0.
#include <fmt/format.h>

#include <chrono>

#include "core/forces/gravity.hpp"
#include "core/integrate/verlet.hpp"
#include "core/verify/cases.hpp"

namespace demcheck {

namespace {

// One particle on (or above) the floor z = 0 under gravity g_vec.
struct Floor {
  System s;
  std::unique_ptr<VelocityVerlet> vv;
  Floor(Shape shape, double k, double e, double mu, const Vec3& g, double z0, const Vec3& v0, bool clip = false) {
    s.dimension = shape == Shape::Disk ? 2 : 3;
    s.box.lo = Vec3(-1e6, s.dimension == 2 ? -0.5 : -1e6, -10);
    s.box.length = Vec3(2e6, s.dimension == 2 ? 1.0 : 2e6, 1e6);
    s.model = linear_model(k, e, mu, clip);
    add_particle(s.particles, Vec3(0, 0, z0), 0.5, 1.0, shape, -1, v0);
    s.walls.push_back(Wall{});
    s.walls[0].name = "floor";
    s.terms.push_back(std::make_unique<Gravity>(g));
    s.list = VerletList(0.1);
    const double m = s.particles.mass[0];
    s.dt = closed::linear_tc(k, m, e) / 50;
    vv = std::make_unique<VelocityVerlet>(s);
    vv->setup();
  }
  const Vec3& x() const { return s.particles.x[0]; }
  const Vec3& v() const { return s.particles.v[0]; }
  const Vec3& w() const { return s.particles.omega[0]; }
  double mass() const { return s.particles.mass[0]; }
};

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

void add_gravity_cases(std::vector<AnalyticCase>& c) {
  c.push_back({"free_fall", "constant gravity, no contact: z = z0 + v0 t - g t^2/2 exactly", [] {
    const auto t0 = std::chrono::steady_clock::now();
    Floor f(Shape::Sphere, 1e4, 0.5, 0, Vec3(0, 0, -9.81), 1e4, Vec3(0.5, 0, 20.0));
    const int n = 20000;
    for (int k = 0; k < n; ++k) f.vv->step();
    const double t = f.s.time;
    const double z = 1e4 + 20.0 * t - 0.5 * 9.81 * t * t;
    return std::vector<AnalyticCheck>{
        {"free fall z(t)", z, f.x().z(), 1e-13, true, "velocity Verlet is exact for constant force: round-off only", seconds_since(t0)},
        {"free fall v(t)", 20.0 - 9.81 * t, f.v().z(), 1e-12, true, "round-off of 2e4 additions", 0}};
  }});
  c.push_back({"slide_to_roll", "launched without spin on a flat: sliding ends at t = 2v0/(7 mu g) with v = 5/7 v0 (disk: v0/(3 mu g), 2/3)", [] {
    std::vector<AnalyticCheck> out;
    for (Shape sh : {Shape::Sphere, Shape::Disk}) {
      const auto t0 = std::chrono::steady_clock::now();
      const double mu = 0.3, v0 = 1.0, k = 1e5;
      const double m = 4.0 / 3.0 * closed::pi * 0.125;
      Floor f(sh, k, 0.5, mu, Vec3(0, 0, -1), 0.5 - m / k, Vec3(v0, 0, 0));
      const double c_rot = sh == Shape::Sphere ? 3.5 : 3.0;  // 1 + m R^2 / I
      const double t_roll = v0 / (c_rot * mu);
      double t_stop = -1;
      while (f.s.time < 3 * t_roll) {
        f.vv->step();
        if (t_stop < 0 && f.v().x() - 0.5 * f.w().y() < 1e-3 * v0) t_stop = f.s.time;
      }
      const char* name = sh == Shape::Sphere ? "sphere" : "disk";
      out.push_back({fmt::format("slide-to-roll {} v_f/v0", name), sh == Shape::Sphere ? 5.0 / 7.0 : 2.0 / 3.0, f.v().x() / v0,
                     5e-3, true, "MFiX DEM04 reports 0.04-0.56 %: the stick transition through the tangential spring", seconds_since(t0)});
      out.push_back({fmt::format("slide-to-roll {} t_roll", name), t_roll, t_stop, 2e-2, true,
                     "slip falls below 1e-3 v0 a little before the rigid-body time: 2 %", 0});
    }
    return out;
  }});
  c.push_back({"incline", "on a slope: rolls with a = 5/7 g sin(theta) iff tan(theta) <= 7/2 mu, else slides with g(sin - mu cos)", [] {
    std::vector<AnalyticCheck> out;
    struct Slope { double theta, mu; bool rolls; };
    for (const Slope& sl : {Slope{15, 0.5, true}, Slope{50, 0.2, false}}) {
      const auto t0 = std::chrono::steady_clock::now();
      const double th = sl.theta * closed::pi / 180, k = 1e5;
      const double m = 4.0 / 3.0 * closed::pi * 0.125;
      const Vec3 g(std::sin(th), 0, -std::cos(th));
      Floor f(Shape::Sphere, k, 0.5, sl.mu, g, 0.5 - m * std::cos(th) / k, Vec3::Zero());
      while (f.s.time < 1.0) f.vv->step();
      const double v1 = f.v().x(), t1 = f.s.time;
      while (f.s.time < 3.0) f.vv->step();
      const double a = (f.v().x() - v1) / (f.s.time - t1);
      const double want = sl.rolls ? 5.0 / 7.0 * std::sin(th) : std::sin(th) - sl.mu * std::cos(th);
      out.push_back({fmt::format("incline {} deg mu = {} ({})", sl.theta, sl.mu, sl.rolls ? "rolls" : "slides"), want, a, 5e-3, true,
                     "MercuryDPM InclinedPlaneUnitTest checks 1e-4 absolute on v; 0.5 % covers the spring's stick oscillation",
                     seconds_since(t0)});
    }
    return out;
  }});
  c.push_back({"drop_to_rest", "dropped from h: rests after T = sqrt(2h/g)(1+e)/(1-e); with clipping e_eff replaces e", [] {
    std::vector<AnalyticCheck> out;
    struct Drop { double e; bool clip; };
    for (const Drop& d : {Drop{0.5, false}, Drop{0.9, false}, Drop{0.5, true}}) {
      const auto t0 = std::chrono::steady_clock::now();
      const double h = 1.0, k = 1e7;
      Floor f(Shape::Sphere, k, d.e, 0, Vec3(0, 0, -1), 0.5 + h, Vec3::Zero(), d.clip);
      const double tc = closed::linear_tc(k, f.mass(), d.e);
      const double e_eff = d.clip ? closed::clipped_linear_e(d.e) : d.e;
      const double T = std::sqrt(2 * h) * (1 + e_eff) / (1 - e_eff);
      // Rest: the contact that lasts longer than 20 t_c; T_rest is its start.
      double t_contact_start = -1, t_rest = -1;
      while (f.s.time < 2 * T + 1 && t_rest < 0) {
        f.vv->step();
        const bool touching = f.x().z() < 0.5;
        if (touching && t_contact_start < 0) t_contact_start = f.s.time;
        if (!touching) t_contact_start = -1;
        if (t_contact_start >= 0 && f.s.time - t_contact_start > 20 * tc) t_rest = t_contact_start;
      }
      out.push_back({fmt::format("drop to rest e = {}{}", d.e, d.clip ? " clipped" : ""), T, t_rest, 1e-2, true,
                     "verification.md §2.7: soft contacts add sum(t_c) and gravity during contact; 1 % with e_eff",
                     seconds_since(t0)});
    }
    return out;
  }});
}

}  // namespace demcheck
