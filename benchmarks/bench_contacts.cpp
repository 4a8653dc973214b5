// SPDX-License-Identifier: MIT
// Contact forces. (1) The pure contact-law evaluators (core/model/*.hpp), linear and Hertz, with
// and without the tangential history, over a prepared array of contact states: contacts/s.
// (2) The full force pass (ContactForces::compute: every Verlet pair tested, forces, torques and
// histories updated) over a prepared random system: pairs/s, contacts/s, particles/s.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "core/forces/contacts.hpp"
#include "core/integrate/verlet.hpp"
#include "core/scene/build.hpp"
#include "verification/support/random_config.hpp"

namespace {

using namespace demcheck;

// The contact model of the embedded shear3d_le scene (k_n = 2e5, e = 0.9, mu = 0.5, k_t = 2/7 k_n),
// and its Hertz counterpart (k_H = 2e5 for a mean pair, nu = 0.3).
ContactModel model(bool hertz, TangentialHistory::Convention convention = TangentialHistory::Convention::Coulomb) {
  NormalSpec n;
  n.law = hertz ? "hertz" : "linear";
  n.stiffness = 2e5;
  n.restitution = 0.9;
  TangentialSpec t;
  t.law = "history";
  t.friction = 0.5;
  t.stiffness_ratio = 2.0 / 7.0;
  ContactModel m = make_contact_model(n, t, 1.0);
  m.history.convention = convention;
  return m;
}

// Contact states of unit spheres in slight overlap with random normals and velocities: about a
// third of the tangential trials exceed the Coulomb cone and slide.
std::vector<ContactState> states(std::size_t n) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0), w(0.0, 1.0);
  std::vector<ContactState> out(n);
  for (ContactState& s : out) {
    s.n = Vec3(u(rng), u(rng), u(rng)).normalized();
    s.delta = 0.01 * w(rng);
    s.v_force = Vec3(u(rng), u(rng), u(rng));
    s.v_incr = s.v_force + 0.01 * Vec3(u(rng), u(rng), u(rng));
    s.m_eff = 0.26 * (0.8 + 0.4 * w(rng));
    s.r_eff = 0.25 * (0.9 + 0.2 * w(rng));
    s.dt = 6e-5;
  }
  return out;
}

constexpr std::size_t kStates = 4096;  // 4096 states + histories: about 0.6 MB, in L2

template <class Normal, class Tangential>
void run_law(benchmark::State& state, const Normal& normal, const Tangential& tang) {
  const std::vector<ContactState> s = states(kStates);
  std::vector<Vec3> hist(kStates, Vec3::Zero());
  for (auto _ : state) {
    Vec3 acc = Vec3::Zero();
    for (std::size_t k = 0; k < kStates; ++k) {
      const NormalResult nr = normal.eval(s[k]);
      acc += nr.fn * s[k].n + tang.eval(s[k], nr, hist[k]);
    }
    benchmark::DoNotOptimize(acc);
    benchmark::ClobberMemory();
  }
  const double n = static_cast<double>(kStates) * static_cast<double>(state.iterations());
  state.SetItemsProcessed(static_cast<std::int64_t>(n));
  state.counters["contacts/s"] = benchmark::Counter(n, benchmark::Counter::kIsRate);
}

void BM_LawLinear(benchmark::State& state) { run_law(state, model(false).linear, TangentialNone{}); }
void BM_LawLinearHistory(benchmark::State& state) { const ContactModel m = model(false); run_law(state, m.linear, m.history); }
void BM_LawLinearHistoryLammps(benchmark::State& state) {
  const ContactModel m = model(false, TangentialHistory::Convention::Lammps);
  run_law(state, m.linear, m.history);
}
void BM_LawHertz(benchmark::State& state) { run_law(state, model(true).hertz, TangentialNone{}); }
void BM_LawHertzHistory(benchmark::State& state) { const ContactModel m = model(true); run_law(state, m.hertz, m.history); }

// The force pass over a random system, its Verlet list and histories set up by VelocityVerlet.
void BM_ForcePass(benchmark::State& state, int dimension, bool hertz, bool friction) {
  test::ConfigOptions o;
  o.dimension = dimension;
  o.n = static_cast<std::size_t>(state.range(0));
  o.phi = 0.5;
  o.hertz = hertz;
  o.friction = friction;
  o.seed = 3;
  System s = test::random_system(o);
  VelocityVerlet vv(s);
  vv.setup();
  const auto forces = make_contact_forces(s);
  std::size_t contacts = 0;
  for (const Pair& p : s.list.pairs()) {
    const double rs = s.particles.radius[p.first] + s.particles.radius[p.second];
    contacts += s.box.separation(s.particles.x[p.first], s.particles.x[p.second]).squaredNorm() < rs * rs;
  }
  for (auto _ : state) {
    forces->compute(s, nullptr);  // forces accumulate (no zeroing): the work is the same
    benchmark::ClobberMemory();
  }
  const double it = static_cast<double>(state.iterations());
  state.SetItemsProcessed(static_cast<std::int64_t>(it * static_cast<double>(contacts)));
  state.counters["contacts/s"] = benchmark::Counter(it * static_cast<double>(contacts), benchmark::Counter::kIsRate);
  state.counters["pairs/s"] =
      benchmark::Counter(it * static_cast<double>(s.list.pairs().size()), benchmark::Counter::kIsRate);
  state.counters["particles/s"] = benchmark::Counter(it * static_cast<double>(o.n), benchmark::Counter::kIsRate);
  state.counters["contacts/particle"] = static_cast<double>(contacts) / static_cast<double>(o.n);
}

}  // namespace

BENCHMARK(BM_LawLinear);
BENCHMARK(BM_LawLinearHistory);
BENCHMARK(BM_LawLinearHistoryLammps);
BENCHMARK(BM_LawHertz);
BENCHMARK(BM_LawHertzHistory);
BENCHMARK_CAPTURE(BM_ForcePass, 3d_linear, 3, false, false)->Arg(4000)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ForcePass, 3d_linear_history, 3, false, true)->Arg(4000)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ForcePass, 3d_hertz, 3, true, false)->Arg(4000)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ForcePass, 3d_hertz_history, 3, true, true)->Arg(4000)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ForcePass, 2d_linear_history, 2, false, true)->Arg(4000)->Unit(benchmark::kMicrosecond);
