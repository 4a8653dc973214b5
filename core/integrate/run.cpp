// SPDX-License-Identifier: MIT
#include "core/integrate/run.hpp"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <memory>

#include <fmt/format.h>

#include "core/integrate/verlet.hpp"
#include "core/io/checkpoint.hpp"
#include "core/io/h5md_writer.hpp"
#include "core/io/lammps_dump.hpp"
#include "core/io/xdmf.hpp"
#include "core/system/snapshot.hpp"
#include "core/system/stress_sampler.hpp"
#include "core/util/provenance.hpp"

namespace demcheck {

namespace {

std::atomic<int> g_signal{0};
extern "C" void on_signal(int sig) { g_signal.store(sig); }

struct SignalGuard {
  using Handler = void (*)(int);
  Handler old_int, old_term;
  SignalGuard() {
    g_signal.store(0);
    old_int = std::signal(SIGINT, on_signal);
    old_term = std::signal(SIGTERM, on_signal);
  }
  ~SignalGuard() {
    std::signal(SIGINT, old_int);
    std::signal(SIGTERM, old_term);
  }
};

// The largest speed a sane run can reach: 100x every speed the scene imposes or starts with.
double speed_limit(const Scene& sc, const System& s) {
  double v = 0;
  for (const Vec3& vi : s.particles.v) v = std::max(v, vi.norm());
  v = std::max(v, std::fabs(s.box.le_velocity()));
  for (const auto& w : s.walls)
    v = std::max(v, w.velocity.norm() + w.omega.norm() * (w.radius + s.box.length.norm()));
  for (const auto& g : s.groups) v = std::max(v, g.velocity.norm());
  if (sc.gravity) v = std::max(v, std::sqrt(sc.gravity->norm() * s.box.length.maxCoeff()));
  if (v == 0) v = 1.0;
  return 100.0 * v;
}

// A free grain past a bound of the box by more than its diameter has left the domain: every bound of
// a non-periodic axis but the top of z, which is open (vertically unbounded domains: saltation may
// fly above the box; the cell list clamps it to the top cells). In 2D the y slab is not checked.
void check_inside(const System& s, std::size_t i) {
  const Particles& p = s.particles;
  if (!p.is_free(i)) return;
  static constexpr const char* kAxis[3] = {"x", "y", "z"};
  for (int a = 0; a < 3; ++a) {
    if (s.box.periodic[a] || (a == 1 && s.dimension == 2)) continue;
    const double lo = s.box.lo[a], hi = lo + s.box.length[a], margin = 2.0 * p.radius[i];
    const bool below = p.x[i][a] < lo - margin, above = a != 2 && p.x[i][a] > hi + margin;
    if (!below && !above) continue;
    throw StabilityError(fmt::format(
        "step {}: particle {} left the box through its {} {} bound ({} = {:.4g}, the box spans [{:.4g}, {:.4g}]). "
        "Likely cause: it passed through the holes of a glued base (make it thicker: walls[k].thickness) or "
        "through a wall; a non-periodic axis needs a wall or a glued base at each end the grains reach.",
        s.step, p.id[i], below ? "lower" : "upper", kAxis[a], kAxis[a], p.x[i][a], lo, hi));
  }
}

// output.contact_stress's bin: as given, else a twentieth of the free grains' mean diameter.
double stress_bin(const Scene& sc, const System& s) {
  if (sc.contact_stress_bin > 0) return sc.contact_stress_bin;
  double sum = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < s.particles.size(); ++i)
    if (s.particles.is_free(i)) sum += 2.0 * s.particles.radius[i], ++n;
  return n > 0 ? 0.05 * sum / double(n) : 0.05;
}

}  // namespace

void check_stability(const System& s, double max_overlap_fraction, double vmax, const TimestepInfo& info) {
  const Particles& p = s.particles;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!p.x[i].allFinite() || !p.v[i].allFinite() || !p.omega[i].allFinite())
      throw StabilityError(fmt::format(
          "step {}: particle {} has a non-finite position or velocity. Likely cause: the time step is too "
          "large for the stiffest contact (dt/t_c = {:.3g}, dt*omega_max = {:.3g}).",
          s.step, p.id[i], info.dt_over_tc(), info.dt * info.omega_max));
    if (p.v[i].norm() > vmax)
      throw StabilityError(fmt::format(
          "step {}: particle {} moves at {:.4g}, more than 100 times any speed the scene imposes ({:.4g}): "
          "runaway energy. Likely cause: dt too large (dt/t_c = {:.3g}) or an overlap deep enough to launch it.",
          s.step, p.id[i], p.v[i].norm(), vmax / 100.0, info.dt_over_tc()));
    check_inside(s, i);
  }
  check_overlap(s, max_overlap_fraction, info);
}

void check_overlap(const System& s, double max_overlap_fraction, const TimestepInfo& info) {
  const System::Deepest& d = s.deepest;
  if (d.ratio <= max_overlap_fraction) return;
  const std::string what = d.j >= 0 ? fmt::format("particles {} and {} overlap", d.i, d.j)
                                    : fmt::format("particle {} overlaps wall '{}'", d.i, s.walls[-1 - d.j].name);
  throw StabilityError(fmt::format(
      "step {}: {} by {:.3g} of the smaller radius (limit {}). Likely cause: contacts too soft for the load or "
      "impact speed (stiffness), or dt too large (dt/t_c = {:.3g}).",
      s.step, what, d.ratio, max_overlap_fraction, info.dt_over_tc()));
}

RunResult run_scene(const Scene& sc, const RunOptions& opt) {
  RunResult res;
  System s = build_system(sc, &res.timestep);
  const TimestepInfo& ti = res.timestep;
  res.particles = s.particles.size();
  const std::int64_t steps = scene_steps(sc, s.dt);
  if (opt.log) {
    *opt.log << fmt::format("scene {} ({}D, {} particles, {} steps)\n", sc.name, sc.dimension, s.particles.size(), steps);
    *opt.log << fmt::format("dt = {:.6g}, t_c = {:.6g}, dt/t_c = {:.4g}", s.dt, ti.t_contact, ti.dt_over_tc());
    if (ti.t_rayleigh > 0) *opt.log << fmt::format(", dt/t_Rayleigh = {:.4g}", ti.dt_over_tr());
    else *opt.log << ", dt/t_Rayleigh = n/a (linear law: no material)";
    if (ti.impact_speed > 0) *opt.log << fmt::format(" (Hertz t_c at impact speed {:.4g})", ti.impact_speed);
    *opt.log << fmt::format(", dt*omega_max = {:.3g} (limit {})\n", s.dt * ti.omega_max, kStabilityLimit);
  }

  // The contact stress sampled every `sample_every` steps: t_c / samples_per_tc rounded down to
  // whole steps (at least 1; 1e-9 spares a dt/t_c of 0.02 (1 + eps) a step fewer).
  std::unique_ptr<StressSampler> sampler;
  std::int64_t sample_every = 0;
  if (sc.contact_stress) {
    sampler = std::make_unique<StressSampler>(s, stress_bin(sc, s));
    sample_every = std::max<std::int64_t>(
        1, static_cast<std::int64_t>(std::floor((1.0 + 1e-9) / (sc.contact_stress_samples_per_tc * ti.dt_over_tc()))));
    if (opt.log)
      *opt.log << fmt::format("contact stress sampled every {} steps ({:.3g} t_c) in {} bins of {:.4g} along z\n",
                              sample_every, double(sample_every) * ti.dt_over_tc(), sampler->bins(), sampler->bin());
  }

  // A resumed run is restored before any output file is opened: a checkpoint that does not fit,
  // or one already at the run's end, then leaves an existing output as it was.
  VelocityVerlet vv(s);
  if (!opt.resume_from.empty()) {
    if (checkpoint_scene_text(opt.resume_from) != sc.text)
      throw SceneError(opt.resume_from + ": the checkpoint was written by another scene text than " + sc.source +
                       "; resume with the scene it was written with");
    restore_checkpoint(opt.resume_from, s);
    if (s.step >= steps)
      throw SceneError(fmt::format("{}: the checkpoint is at step {} (t = {:.6g}) and this run ends at step {}: "
                                   "nothing is left to run (the steps count from the scene's start; ask for more)",
                                   opt.resume_from, s.step, s.time, steps));
    if (sampler) {
      const std::vector<double> state = checkpoint_sampler_state(opt.resume_from);
      if (!state.empty()) sampler->restore(state);
    }
    if (opt.log) *opt.log << fmt::format("resumed from {} at step {}, t = {:.6g}\n", opt.resume_from, s.step, s.time);
  }
  const std::string out = opt.output_file.empty() ? sc.output_file : opt.output_file;
  std::unique_ptr<H5mdWriter> h5;
  std::unique_ptr<LammpsDumpWriter> dump;
  if (!out.empty()) {
    H5mdMeta meta;
    meta.scene_text = sc.text;
    meta.units_note = sc.units;
    meta.provenance = provenance();
    meta.provenance["seed"] = std::to_string(sc.particles.seed);
    meta.provenance["scene_source"] = sc.source;
    meta.provenance["dt"] = fmt::format("{:.17g}", s.dt);
    meta.provenance["dt_over_tc"] = fmt::format("{:.17g}", ti.dt_over_tc());
    meta.dimension = sc.dimension;
    meta.write_contacts = sc.output_contacts;
    if (sampler) meta.provenance["contact_stress_sample_every"] = std::to_string(sample_every);
    meta.creator_version = provenance().at("version");
    h5 = std::make_unique<H5mdWriter>(out, meta);
  }
  if (!sc.lammps_dump.empty()) dump = std::make_unique<LammpsDumpWriter>(sc.lammps_dump);

  const std::int64_t every = sc.output_every > 0 ? std::max<std::int64_t>(1, std::llround(sc.output_every / s.dt)) : steps;
  std::vector<SnapshotContact> contacts;
  auto emit = [&]() {
    // The frame borrows the particle arrays (no copy); the contacts are this step's, collected for it.
    with_snapshot(
        s, std::move(contacts),
        [&](const Snapshot& snap) {
          if (h5) h5->append(snap);
          if (dump) dump->append(snap);
          if (opt.on_frame) opt.on_frame(snap);
        },
        sampler ? sampler->take() : StressProfile{});
    contacts.clear();
    ++res.frames;
  };
  const bool want_frames = h5 || dump || opt.on_frame;

  if (!want_frames) sampler.reset();  // nothing would read it
  contacts.clear();
  if (opt.resume_from.empty()) {
    vv.setup(want_frames ? &contacts : nullptr);
    if (sampler) sampler->add(s, contacts);  // step 0, the first frame's one sample
    if (want_frames) emit();
  }
  auto checkpoint = [&]() {
    if (!opt.checkpoint_file.empty())
      write_checkpoint(opt.checkpoint_file, sc.text, s, sampler ? sampler->state() : std::vector<double>{});
  };
  const double vmax = speed_limit(sc, s);
  check_stability(s, sc.max_overlap_fraction, vmax, ti);
  const auto watch_deepest = [&]() {
    if (s.deepest.ratio > res.deepest_overlap) res.deepest_overlap = s.deepest.ratio, res.deepest_time = s.time;
  };
  watch_deepest();

  SignalGuard guard;
  const bool tty = opt.progress && isatty(STDERR_FILENO);
  const auto t0 = std::chrono::steady_clock::now();
  auto last = t0;
  const std::int64_t first_step = s.step;
  res.steps = s.step;
  for (std::int64_t k = s.step + 1; k <= steps; ++k) {
    const bool frame = want_frames && (k % every == 0 || k == steps);
    const bool sample = sampler && k % sample_every == 0;
    const bool checkpoint_due = opt.checkpoint_every > 0 && k % opt.checkpoint_every == 0 && k != steps;
    // A step whose state nothing reads leaves its second half kick to the next step's first pass.
    const bool observed = frame || k % sc.check_every == 0 || checkpoint_due || k == steps;
    contacts.clear();
    vv.step(frame || sample ? &contacts : nullptr, !observed);
    if (sample) sampler->add(s, contacts);
    if (observed) check_stability(s, sc.max_overlap_fraction, vmax, ti);
    else check_overlap(s, sc.max_overlap_fraction, ti);  // O(1): the force pass tracked the deepest contact
    watch_deepest();
    if (frame) emit();
    res.steps = k;
    if (checkpoint_due) checkpoint();
    // (A signal during the last step lets the run end as it would have: nothing is left to resume.)
    if (g_signal.load() != 0 && k < steps) {
      vv.complete_kick();
      if (want_frames && !frame) {
        contacts.clear();
        emit();  // finish the current sample so nothing computed is lost (this frame has no contact list)
      }
      res.interrupted = true;
      checkpoint();
      break;
    }
    if (tty && (k & 63) == 0) {
      const auto now = std::chrono::steady_clock::now();
      if (std::chrono::duration<double>(now - last).count() > 0.5) {
        last = now;
        const double el = std::chrono::duration<double>(now - t0).count();
        std::fprintf(stderr, "\r%s: step %lld/%lld (%.1f%%), t = %.4g, %.3g particle-steps/s, ETA %.0f s   ",
                     sc.name.c_str(), static_cast<long long>(k), static_cast<long long>(steps), 100.0 * k / steps,
                     s.time, s.particles.size() * k / el, el * (steps - k) / k);
      }
    }
  }
  if (tty) std::fprintf(stderr, "\r%*s\r", 100, "");
  if (!res.interrupted) checkpoint();
  res.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  res.particle_steps_per_second =
      res.wall_seconds > 0 ? double(s.particles.size()) * double(res.steps - first_step) / res.wall_seconds : 0;
  res.neighbor_builds = s.list.builds();
  res.near_refreshes = s.list.near_refreshes();
  if (h5) {
    h5->close();
    if (sc.xdmf) {
      std::string xmf = out;
      const auto dot = xmf.rfind('.');
      xmf = (dot == std::string::npos ? xmf : xmf.substr(0, dot)) + ".xmf";
      write_xdmf_sidecar(out, xmf);
    }
  }
  return res;
}

}  // namespace demcheck
