// SPDX-License-Identifier: MIT
#include "core/forces/fluid_drag.hpp"

#include <algorithm>
#include <cmath>

#include "core/io/snapshot.hpp"
#include "core/system/system.hpp"
#include "core/util/threads.hpp"

namespace demcheck {

namespace {

// F_D = A (b + c sqrt|u|)^2 u_r with A = pi d^2 rho_f / 8, b = sqrt(Re_c nu / d), c = sqrt(C_inf).
struct DragShape {
  double a, b, c;
  DragShape(double d, const FluidParams& f)
      : a(M_PI * d * d * f.density / 8.0), b(std::sqrt(f.re_c * f.nu() / d)), c(std::sqrt(f.c_inf)) {}
};

}  // namespace

Vec3 fluid_drag(const Vec3& u_r, double d, const FluidParams& f) {
  const DragShape k(d, f);
  const double s = k.b + k.c * std::sqrt(u_r.norm());
  return k.a * s * s * u_r;
}

double fluid_drag_coefficient(double u, double d, const FluidParams& f) {
  const DragShape k(d, f);
  const double s = k.b + k.c * std::sqrt(std::max(0.0, u));
  return k.a * s * s;
}

double fluid_drag_slope(double u, double d, const FluidParams& f) {
  const DragShape k(d, f);
  const double r = std::sqrt(std::max(0.0, u));
  return k.a * (k.b + k.c * r) * (k.b + 2.0 * k.c * r);
}

double terminal_speed(double d, double rho_p, double g, const FluidParams& f) {
  // (b + c y)^2 y^2 = R with y = sqrt(v), R = (4/3) (rho_p / rho_f - 1) g d: c y^2 + b y - sqrt(R) = 0,
  // y = 2 sqrt(R) / (b + sqrt(b^2 + 4 c sqrt(R))) (the root without cancellation).
  const DragShape k(d, f);
  const double R = 4.0 / 3.0 * (rho_p / f.density - 1.0) * g * d;
  if (!(R > 0)) return 0.0;
  const double q = std::sqrt(R), y = 2.0 * q / (k.b + std::sqrt(k.b * k.b + 4.0 * k.c * q));
  return y * y;
}

FluidDrag::FluidDrag(const FluidParams& fluid, const Vec3& gravity, double top_stress) : fluid_(fluid), g_(gravity) {
  if (!fluid.flow) return;
  const FluidFlowParams& fl = *fluid.flow;
  RansParams rp;
  rp.density = fluid.density;
  rp.viscosity = fluid.viscosity;
  rp.top_stress = top_stress;
  rp.kappa = fl.kappa;
  rp.mixing_length = fl.mixing_length;
  flow_.emplace(rp, fl.bottom, fl.top, fl.cells);
}

void FluidDrag::couple(const System& s, double dt_fluid) {
  const Particles& p = s.particles;
  const std::size_t nodes = flow_->z().size();
  const double h = flow_->spacing(), z0 = flow_->z().front();
  const double per_node = 1.0 / (s.box.length.x() * s.box.length.y() * h);  // 1 / (node volume)
  std::vector<double> phi(nodes, 0.0), beta(nodes, 0.0), bv(nodes, 0.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double at = (p.x[i].z() - z0) / h;
    if (!(at >= 0) || at >= double(nodes - 1)) continue;  // below or above the fluid
    const std::size_t k = std::size_t(at);
    const double w1 = at - double(k), w0 = 1.0 - w1;
    const double d = 2.0 * p.radius[i];
    const Vec3 u_r = Vec3(flow_->velocity_at(p.x[i].z()), 0, 0) - p.v[i];
    const double c = fluid_drag_coefficient(u_r.norm(), d, fluid_) * per_node;
    const double v = M_PI * d * d * d / 6.0 * per_node;
    phi[k] += w0 * v, phi[k + 1] += w1 * v;
    beta[k] += w0 * c, beta[k + 1] += w1 * c;
    bv[k] += w0 * c * p.v[i].x(), bv[k + 1] += w1 * c * p.v[i].x();
  }
  std::vector<double> vp(nodes, 0.0);
  for (std::size_t k = 0; k < nodes; ++k) vp[k] = beta[k] > 0 ? bv[k] / beta[k] : 0.0;
  flow_->set_phi(phi);
  flow_->set_drag(beta, vp);
  if (dt_fluid > 0)
    flow_->step(dt_fluid);
  else
    flow_->relax(1e9, 1e-8, 200);  // Newton steps to the steady profile
}

void FluidDrag::apply(System& s) {
  if (flow_ && s.time >= fluid_.flow->from && (!started_ || s.step % fluid_.flow->every == 0)) {
    couple(s, started_ || fluid_.flow->start_from_rest ? double(fluid_.flow->every) * s.dt : 0.0);
    started_ = true;
  }
  Particles& p = s.particles;
  const Rans1d* flow = started_ ? this->flow() : nullptr;
  parallel_for(p.size(), [&](std::size_t i) {
    if (!p.is_free(i)) return;
    const double d = 2.0 * p.radius[i];
    const double volume = M_PI * d * d * d / 6.0;
    const Vec3 u_f(flow ? flow->velocity_at(p.x[i].z()) : 0.0, 0.0, 0.0);
    p.f[i] += fluid_drag(u_f - p.v[i], d, fluid_) - fluid_.density * volume * g_;
  });
}

void FluidDrag::describe(Snapshot& frame) const {
  // The drag on each free grain as the current state gives it (buoyancy, the fluid's hydrostatic
  // part, is not in it; glued grains 0): what the analysis needs for the grains' vertical balance.
  const Rans1d* flow = started_ ? this->flow() : nullptr;
  frame.fluid_force.assign(frame.size(), Vec3::Zero());
  for (std::size_t i = 0; i < frame.size(); ++i) {
    if (frame.fixed[i]) continue;
    const Vec3 u_f(flow ? flow->velocity_at(frame.position[i].z()) : 0.0, 0.0, 0.0);
    frame.fluid_force[i] = fluid_drag(u_f - frame.velocity[i], 2.0 * frame.radius[i], fluid_);
  }
  if (!flow_) return;
  frame.fluid.z = flow_->z();
  frame.fluid.u = flow_->u();
  frame.fluid.stress = flow_->stress();
  frame.fluid.top_stress = flow_->params().top_stress;
}

std::vector<double> FluidDrag::state() const {
  if (!flow_) return {};
  std::vector<double> st = flow_->u();
  st.push_back(started_ ? 1.0 : 0.0);
  return st;
}

void FluidDrag::restore(const std::vector<double>& st) {
  if (!flow_) return;
  if (st.size() != flow_->z().size() + 1) throw std::invalid_argument("fluid: the checkpointed profile does not match the grid");
  flow_->set_u(std::vector<double>(st.begin(), st.end() - 1));
  started_ = st.back() != 0.0;
}

double fluid_drag_rate_max(const System& s, const FluidParams& f, double g, double flow_speed) {
  const Particles& p = s.particles;
  double rate = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!p.is_free(i)) continue;
    const double d = 2.0 * p.radius[i];
    const double rho_p = p.mass[i] / (M_PI * d * d * d / 6.0);
    const double u = std::max(10.0 * std::max(terminal_speed(d, rho_p, g, f), std::sqrt(g * d)), flow_speed);
    rate = std::max(rate, fluid_drag_slope(u, d, f) / p.mass[i]);
  }
  return rate;
}

}  // namespace demcheck
