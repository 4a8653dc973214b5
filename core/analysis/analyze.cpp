// SPDX-License-Identifier: MIT
#include "core/analysis/analyze.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <memory>
#include <stdexcept>

#include <fmt/format.h>

#include "core/io/h5md_reader.hpp"
#include "core/io/io_error.hpp"
#include "core/io/lammps_local.hpp"
#include "core/lammps/translate.hpp"

namespace demcheck {
namespace {

// One input's frames, read on demand (H5MD) or held (LAMMPS text dumps are read whole).
class Source {
 public:
  virtual ~Source() = default;
  virtual std::vector<double> times() const = 0;
  virtual Snapshot read(std::size_t k) const = 0;
  virtual nlohmann::json describe() const = 0;
};

class H5mdSource : public Source {
 public:
  explicit H5mdSource(const std::string& path) : path_(path), reader_(path) {}
  std::vector<double> times() const override { return reader_.times(); }
  Snapshot read(std::size_t k) const override { return reader_.read(k); }
  nlohmann::json describe() const override {
    nlohmann::json j = {{"path", path_}, {"format", "h5md"}, {"frames_in_file", reader_.frames()},
                        {"has_contacts", reader_.has_contacts()}};
    for (const auto& [k, v] : reader_.provenance()) j["provenance"][k] = v;
    return j;
  }

 private:
  std::string path_;
  H5mdReader reader_;
};

class LammpsSource : public Source {
 public:
  LammpsSource(const std::string& atoms, const std::string& contacts)
      : atoms_(atoms), contacts_(contacts), frames_(read_lammps(atoms, contacts)) {}
  std::vector<double> times() const override {
    std::vector<double> t;
    for (const Snapshot& s : frames_) t.push_back(s.time);
    return t;
  }
  Snapshot read(std::size_t k) const override { return frames_[k]; }
  nlohmann::json describe() const override {
    return {{"path", atoms_}, {"contacts", contacts_}, {"format", "lammps-dump"}, {"frames_in_file", frames_.size()},
            {"has_contacts", !contacts_.empty()}};
  }

 private:
  std::string atoms_, contacts_;
  std::vector<Snapshot> frames_;
};

bool is_hdf5(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(path + ": cannot open");
  char sig[8] = {};
  in.read(sig, 8);
  return in.gcount() == 8 && std::string(sig, 8) == std::string("\x89HDF\r\n\x1a\n", 8);
}

double per_axis(const std::vector<double>& v, int a, int axis_count, const char* what) {
  if (v.size() == 1) return v[0];
  if (v.size() == 3) return v[a];
  if (v.size() == std::size_t(axis_count)) return v[a];
  throw std::invalid_argument(fmt::format("{}: give one value or one per axis (3), not {}", what, v.size()));
}

GridSpec make_grid(const AnalyzeOptions& o, const Snapshot& first, double d) {
  GridSpec g;
  g.gridded = o.axes;
  g.cutoff = o.cutoff;
  if (first.dimension == 2 && g.gridded[1])
    throw std::invalid_argument("the flow is 2D (x-z plane): y cannot be gridded (axes: z or xz)");
  for (int a = 0; a < 3; ++a) {
    g.lo[a] = o.lo.empty() ? first.box.lo[a] : per_axis(o.lo, a, 3, "--lo");
    g.hi[a] = o.hi.empty() ? first.box.lo[a] + first.box.length[a] : per_axis(o.hi, a, 3, "--hi");
    if (!g.gridded[a]) continue;
    g.width[a] = o.width.empty() ? d : per_axis(o.width, a, 3, "--width");
    const double h = o.spacing.empty() ? 0.5 * g.width[a] : per_axis(o.spacing, a, 3, "--spacing");
    if (!(h > 0) || !(g.width[a] > 0)) throw std::invalid_argument("kernel width and cell spacing must be > 0");
    if (!(g.hi[a] > g.lo[a])) throw std::invalid_argument(fmt::format("region: axis {} needs hi > lo", "xyz"[a]));
    g.cells[a] = std::max(1, int(std::lround((g.hi[a] - g.lo[a]) / h)));
  }
  return g;
}

struct FrameRef {
  std::size_t source, frame;
  double time;
};

// A number the producer recorded in the first input's provenance (dt, dt_over_tc); NaN if none.
double producer_value(const nlohmann::json& inputs, const char* key) {
  for (const auto& in : inputs)
    if (in.contains("provenance")) {
      const auto& p = in["provenance"];
      return p.contains(key) ? std::stod(p[key].get<std::string>()) : NAN;
    }
  return NAN;
}

// The warning of sparse_contact_sampling_warning (analyze.hpp) for these frames: t_c = dt /
// dt_over_tc from the producer's provenance (none without it), the gap the median of the selected
// frames' spacing.
// With every frame's P^c sampled in the run, the gap is the sampling interval instead (the
// producer's contact_stress_sample_every steps).
std::string sparse_contact_sampling(const nlohmann::json& inputs, const std::vector<FrameRef>& refs, bool sampled) {
  const double dt = producer_value(inputs, "dt"), ratio = producer_value(inputs, "dt_over_tc");
  const double tc = dt > 0 && ratio > 0 ? dt / ratio : NAN;
  if (sampled) {
    const double every = producer_value(inputs, "contact_stress_sample_every");
    return every > 0 && tc > 0 ? sparse_contact_sampling_warning(every * dt, tc) : "";
  }
  std::vector<double> gaps;
  for (std::size_t k = 1; k < refs.size(); ++k)
    if (refs[k].source == refs[k - 1].source && refs[k].time > refs[k - 1].time) gaps.push_back(refs[k].time - refs[k - 1].time);
  if (!(tc > 0) || gaps.empty()) return "";
  std::nth_element(gaps.begin(), gaps.begin() + std::ptrdiff_t(gaps.size() / 2), gaps.end());
  return sparse_contact_sampling_warning(gaps[gaps.size() / 2], tc);
}

}  // namespace

std::string sparse_contact_sampling_warning(double frame_gap, double contact_time) {
  constexpr double kSparse = 10;  // contact durations between frames
  if (!(frame_gap > kSparse * contact_time) || !(contact_time > 0)) return "";
  return fmt::format("the frames are {:.3g} apart, {:.0f} contact durations (t_c = {:.3g}): a frame sees an impact's "
                     "or a collision's force only while it lasts, so the contact stress and the momentum balance "
                     "carry that sampling; output.contact_stress in the scene (the run then samples it between "
                     "frames) or frames a few t_c apart remove it (golden/README.md, \"Sampling the contacts\")",
                     frame_gap, frame_gap / contact_time, contact_time);
}

AnalyzeResult analyze(const AnalyzeOptions& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  if (opt.inputs.empty()) throw std::invalid_argument("no input files");
  AnalyzeResult res;
  std::vector<std::unique_ptr<Source>> sources;
  std::vector<FrameRef> refs;
  for (const AnalyzeInput& in : opt.inputs) {
    if (is_hdf5(in.path)) {
      if (!in.contacts.empty()) throw std::invalid_argument(in.path + ": an H5MD file carries its own contacts");
      sources.push_back(std::make_unique<H5mdSource>(in.path));
    } else {
      sources.push_back(std::make_unique<LammpsSource>(in.path, in.contacts));
    }
    const std::vector<double> t = sources.back()->times();
    std::size_t selected = 0, used = 0;
    for (std::size_t k = 0; k < t.size(); ++k) {
      if (!(t[k] >= opt.t_from && t[k] <= opt.t_to)) continue;
      if (selected++ % std::max<std::size_t>(1, opt.every) != 0) continue;
      refs.push_back({sources.size() - 1, k, t[k]});
      ++used;
    }
    nlohmann::json j = sources.back()->describe();
    j["frames_used"] = used;
    res.inputs.push_back(j);
  }
  if (refs.empty())
    throw std::invalid_argument(fmt::format("no frame lies in the time window [{}, {}]", opt.t_from, opt.t_to));

  Snapshot first = sources[refs[0].source]->read(refs[0].frame);
  if (opt.plane_xy) lammps_xy_to_xz(first);
  if (opt.dimension != 0) first.dimension = opt.dimension;
  double dsum = 0;
  std::size_t nfree = 0;
  for (std::size_t i = 0; i < first.size(); ++i)
    if (i >= first.fixed.size() || !first.fixed[i]) dsum += 2 * first.radius[i], ++nfree;
  const double d = opt.diameter > 0 ? opt.diameter : nfree > 0 ? dsum / nfree : 0.0;
  if (!(d > 0)) throw std::invalid_argument("the grains have no radius: give --diameter");

  CoarseGrainOptions cgo;
  cgo.grid = make_grid(opt, first, d);
  if (opt.variable_layers) {
    GridSpec& g = cgo.grid;
    if (!g.gridded[2] || g.gridded[0] || g.gridded[1])
      throw std::invalid_argument("variable layers are layers along z: give --axes z");
    // A first pass over the frames for their solid (sphere slices), resolving the thinnest layer
    SolidProfile solid(g.lo.z(), g.hi.z(), 0.25 * opt.layer_rule.min * d);
    for (std::size_t k = 0; k < refs.size(); ++k) {
      Snapshot s = k == 0 ? first : sources[refs[k].source]->read(refs[k].frame);
      if (k > 0 && opt.plane_xy) lammps_xy_to_xz(s);
      solid.add(s);
    }
    g.z_edges = solid.edges(opt.layer_rule, d);
    g.cells[2] = int(g.z_edges.size()) - 1;
  }
  cgo.particle_density = opt.particle_density;
  cgo.diameter = opt.diameter;
  cgo.include_fixed = opt.include_fixed;
  cgo.use_profile = !opt.frame_contacts;
  const std::size_t nblocks = std::max<std::size_t>(1, std::min(opt.blocks, refs.size()));
  std::vector<CoarseGrainer> blocks(nblocks, CoarseGrainer(cgo));

  bool warned_mass = false, any_contacts = false, unused_profile = false;
  std::size_t unsampled = 0;  // frames with a profile of no sampled step
  double outside = 0, samples = 0;
  const CoarseGrainer probe(cgo);
  TransportAccumulator transport;
  for (std::size_t k = 0; k < refs.size(); ++k) {
    Snapshot s = k == 0 ? first : sources[refs[k].source]->read(refs[k].frame);
    if (k > 0 && opt.plane_xy) lammps_xy_to_xz(s);  // the first frame was mapped above
    if (s.box.le_gradient != 2 && s.box.le_offset != 0.0)
      throw std::invalid_argument(fmt::format(
          "{}: the box has an xy tilt (a Lees-Edwards gradient along y): that is LAMMPS's 2D box, give --plane-xy "
          "(a 3D shear with its gradient along y is not supported: the core's gradient is z)",
          sources[refs[k].source]->describe().value("path", std::string("input"))));
    if (opt.dimension != 0) s.dimension = opt.dimension;
    if (std::isfinite(opt.le_shear_rate)) s.box.le_velocity = opt.le_shear_rate * s.box.length.z();
    bool massless = true;
    for (double m : s.mass) massless = massless && m == 0.0;
    if (massless) {
      // A dump without a mass column: sphere masses from the given (or unit) material density.
      const double rho_p = opt.particle_density > 0 ? opt.particle_density : 1.0;
      for (std::size_t i = 0; i < s.size(); ++i) s.mass[i] = rho_p * 4.0 / 3.0 * M_PI * std::pow(s.radius[i], 3);
      if (!warned_mass)
        res.warnings.push_back(fmt::format("the input has no masses: using rho_p = {} times the sphere volume", rho_p));
      warned_mass = true;
    }
    any_contacts = any_contacts || !s.contacts.empty() || s.contact_stress.samples > 0;
    if (probe.uses_profile(s)) {
      ++res.sampled_frames;
      samples += double(s.contact_stress.samples);
      outside = std::max(outside, s.contact_stress.outside);
    } else if (!opt.frame_contacts && s.contact_stress.samples > 0) {
      unused_profile = true;
    } else if (!opt.frame_contacts && !s.contact_stress.empty()) {
      ++unsampled;
    }
    blocks[k * nblocks / refs.size()].add(s);
    transport.add(s);
    if (opt.on_frame) opt.on_frame(s);
    if (opt.progress) opt.progress(k + 1, refs.size());
  }
  if (res.sampled_frames > 0) res.samples_per_frame = samples / double(res.sampled_frames);
  if (unused_profile)
    res.warnings.push_back("the frames carry a contact stress profile sampled along z, which a grid with an x or y "
                           "axis cannot use: P^c comes from the frames' contact lists");
  if (unsampled > 0)
    res.warnings.push_back(fmt::format("{} frames carry a contact stress profile of no sampled step (frames closer "
                                       "than the sampling interval, or an interrupted run's last): their P^c comes "
                                       "from their contact lists",
                                       unsampled));
  if (outside > 0)
    res.warnings.push_back(fmt::format("up to {:.3g} contacts a sample lay partly above the sampled profile (the "
                                       "box's z edge): their contact stress is left out",
                                       outside));
  if (!any_contacts)
    res.warnings.push_back("no frame carries contacts: the contact stress is zero and mu undefined "
                           "(H5MD: output.contacts; LAMMPS: give the dump local file)");

  CoarseGrainer total(cgo);
  for (const CoarseGrainer& b : blocks) total.merge(b);
  res.fields = total.fields();
  res.rheology = local_rheology(res.fields, opt.rheology);
  for (const CoarseGrainer& b : blocks) res.blocks.push_back(local_rheology(b.fields(), opt.rheology));

  // c_mu from the time-averaged fields (the paper averages before forming ratios). Its interval:
  // bootstrap over time blocks, each resample the sum of the drawn blocks' kernel sums, so that a
  // resample is averaged over as many frames as the estimate itself (refitting block-averaged
  // fields instead would bias mu, a ratio of noisy stresses, upwards for short blocks).
  res.fit = fit_c_mu(res.rheology);
  res.fit.n_blocks = nblocks;
  res.fit.n_resamples = opt.bootstrap.resamples;
  res.fit.seed = opt.bootstrap.seed;
  res.fit.ci_level = opt.bootstrap.level;
  if (nblocks < 2) {
    res.fit.ci_note = "fewer than 2 time blocks (frames or --blocks): no bootstrap interval";
  } else {
    std::mt19937_64 rng(opt.bootstrap.seed);
    std::vector<double> c;
    std::vector<double> count(nblocks);
    for (std::size_t b = 0; b < opt.bootstrap.resamples; ++b) {
      std::fill(count.begin(), count.end(), 0.0);
      for (std::size_t k = 0; k < nblocks; ++k) count[bootstrap_index(rng, nblocks)] += 1.0;
      CoarseGrainer sum(cgo);
      for (std::size_t k = 0; k < nblocks; ++k)
        if (count[k] > 0) sum.merge(blocks[k], count[k]);
      res.resample_sums.push_back(cmu_sums(local_rheology(sum.fields(), opt.rheology)));
      const CmuSums& rs = res.resample_sums.back();
      if (rs.n > 0 && rs.s_pe > 0) c.push_back(rs.s_mu / rs.s_pe);
    }
    res.fit.n_resamples_used = c.size();
    if (c.size() < 2) {
      res.fit.ci_note = "fewer than 2 resamples held closed points";
    } else if (!std::isfinite(res.fit.c_mu)) {
      // The resamples are still kept (resample_sums): pooled with other simulations they count.
      res.fit.ci_note = "no closed cell in the fields averaged over all frames: no estimate, so no interval";
    } else {
      res.fit.ci_lo = percentile(c, 0.5 * (1 - opt.bootstrap.level));
      res.fit.ci_hi = percentile(c, 0.5 * (1 + opt.bootstrap.level));
      double mean = 0;
      for (double ck : c) mean += ck / double(c.size());
      res.fit.bootstrap_bias = mean - res.fit.c_mu;
      // mu is a ratio of noisy stresses: averaged over too few frames it is biased upwards, and the
      // resamples (with repeated blocks, fewer distinct frames) more so. Say so when it shows.
      if (std::fabs(res.fit.bootstrap_bias) > 0.25 * (res.fit.ci_hi - res.fit.ci_lo))
        res.warnings.push_back(fmt::format(
            "c_mu: the resamples are biased by {:+.3g} against the estimate (more than a quarter of the "
            "interval): the average holds too few independent frames for a reliable interval",
            res.fit.bootstrap_bias));
    }
  }
  // Steadiness: the bulk phi (over the cells valid in the averaged fields) of the first and the
  // second half of the time blocks. A volume change that is still going on (a wall still landing,
  // a suspension still dilating against its drag) biases every averaged number: say so.
  if (res.blocks.size() >= 4) {
    std::vector<double> bphi;
    for (const LocalRheology& b : res.blocks) {
      double sum = 0;
      std::size_t n = 0;
      for (std::size_t k = 0; k < b.size() && k < res.rheology.size(); ++k)
        if (res.rheology.valid[k] && std::isfinite(b.phi[k])) sum += b.phi[k], ++n;
      if (n > 0) bphi.push_back(sum / double(n));
    }
    const HalvesDrift h = compare_halves(bphi);
    if (std::isfinite(h.se)) {
      const double m1 = h.first, m2 = h.second, se = h.se;
      res.phi_drift = h.drift();
      if (std::fabs(m2 - m1) > 0.005 && std::fabs(m2 - m1) > 4.0 * se)
        res.warnings.push_back(fmt::format(
            "not a steady state: the bulk phi moves from {:.4f} (first half of the frames) to {:.4f} (second half), "
            "{:.1f} standard errors; every average is biased by the drift: start later (--from) or run longer",
            m1, m2, se > 0 ? std::fabs(m2 - m1) / se : std::numeric_limits<double>::infinity()));
    }
  }
  res.yield = yield_metrics(res.rheology, res.fit.c_mu, opt.yield);
  res.collapse = collapse_metrics({res.rheology});
  BinOptions bo;
  const LocalRheology& lr = res.rheology;
  res.mu_vs_pe = bin_by(lr.pe, lr.mu, lr.closed, bo);
  res.mu_vs_i = bin_by(lr.inertial, lr.mu, lr.closed, bo);
  res.mu_vs_i_nu = bin_by(lr.viscous, lr.mu, lr.closed, bo);
  res.mu_vs_k = bin_by(lr.viscoinertial, lr.mu, lr.closed, bo);

  if (opt.drum) res.drum = drum_metrics(res.fields, res.rheology, *opt.drum);
  if (transport.present()) {
    const GridSpec& g = res.fields.grid;
    if (g.gridded[2] && !g.gridded[0] && !g.gridded[1])
      res.transport = transport.metrics(res.fields, opt.buoyant_gravity_x, opt.buoyant_gravity_z);
    else
      res.warnings.push_back("the frames carry a fluid: its momentum-balance checks need layers (--axes z)");
  }
  if (res.transport.present)
    if (const std::string w = sparse_contact_sampling(res.inputs, refs, res.sampled_frames == refs.size()); !w.empty())
      res.warnings.push_back(w);

  res.frames = refs.size();
  res.t_first = refs.front().time;
  res.t_last = refs.back().time;
  res.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return res;
}

nlohmann::json summary_json(const AnalyzeResult& r, const AnalyzeOptions& opt) {
  nlohmann::json j = rheology_summary(r.fit, r.yield, r.collapse);
  const Fields& f = r.fields;
  const GridSpec& g = f.grid;
  j["inputs"] = r.inputs;
  j["frames"] = r.frames;
  j["time_first"] = r.t_first;
  j["time_last"] = r.t_last;
  j["dimension"] = f.dimension;
  j["diameter"] = f.diameter;
  j["particle_density"] = f.particle_density;
  std::string axes;
  for (int a = 0; a < 3; ++a)
    if (g.gridded[a]) axes += "xyz"[a];
  j["grid"] = {{"axes", axes.empty() ? "none" : axes},
               {"cells", {g.cells[0], g.cells[1], g.cells[2]}},
               {"lo", {g.lo.x(), g.lo.y(), g.lo.z()}},
               {"z_edges", g.z_edges},
               {"hi", {g.hi.x(), g.hi.y(), g.hi.z()}},
               {"width", {g.width.x(), g.width.y(), g.width.z()}},
               {"cutoff_widths", g.cutoff}};
  j["fluid_viscosity"] = opt.rheology.fluid_viscosity;
  j["closed_pe"] = opt.rheology.closed_pe;
  j["closed_m"] = opt.rheology.closed_m;
  j["max_fixed_fraction"] = opt.rheology.max_fixed_fraction;
  j["n_cells"] = g.size();
  j["n_valid"] = r.rheology.count_valid();
  j["mu_vs_pe_bins"] = r.mu_vs_pe;
  j["mu_vs_i_bins"] = r.mu_vs_i;
  j["mu_vs_i_nu_bins"] = r.mu_vs_i_nu;
  j["mu_vs_k_bins"] = r.mu_vs_k;
  j["analysis_wall_seconds"] = r.wall_seconds;
  // Error against run time: the run's own cost and step, where the producer recorded them.
  for (const char* k : {"dt", "dt_over_tc"})
    if (const double v = producer_value(r.inputs, k); !std::isnan(v)) j["run"][k] = v;
  if (r.drum && opt.drum) j["drum"] = drum_json(*r.drum, *opt.drum);
  if (r.transport.present) j["transport"] = transport_json(r.transport);
  j["contact_stress"] = {{"source", r.sampled_frames == r.frames ? "sampled" : r.sampled_frames > 0 ? "mixed" : "frames"},
                         {"frames_sampled", r.sampled_frames},
                         {"samples_per_frame", r.samples_per_frame}};
  j["phi_drift"] = std::isfinite(r.phi_drift) ? nlohmann::json(r.phi_drift) : nlohmann::json(nullptr);
  j["warnings"] = r.warnings;
  return j;
}

}  // namespace demcheck
