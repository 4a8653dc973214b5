// SPDX-License-Identifier: MIT
// `demcheck analyze INPUT... -o DIR`: fields (HDF5) and summary.json of one or more trajectories.
#include "core/cli/analyze.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "core/util/atomic_file.hpp"

namespace demcheck {

CLI::App* add_analyze_command(CLI::App& app, AnalyzeCommand& c) {
  AnalyzeOptions& o = c.opt;
  auto* a = app.add_subcommand("analyze", "coarse-grain trajectories into fields, mu, Pe, M, c_mu and yield metrics");
  a->add_option("inputs", c.inputs, "H5MD files, or LAMMPS dump custom files (with --contacts)")->required();
  a->add_option("-o,--output", c.output, "output folder for fields.h5 and summary.json")->capture_default_str();
  a->add_option("--contacts", c.contacts,
                "LAMMPS dump local file with the contacts, one per LAMMPS input, in the same order (see "
                "docs/lammps_dumps.md)");
  a->add_option("--axes", c.axes, "gridded axes: z (layers), x, xz, xyz, ... or none")->capture_default_str();
  a->add_option("--width", o.width, "kernel standard deviation, one value or one per axis x y z (default: d)")
      ->delimiter(',');
  a->add_option("--spacing", o.spacing, "cell size, one value or one per axis (default: width / 2)")->delimiter(',');
  a->add_flag("--variable-layers", o.variable_layers,
              "layers along z of variable thickness, each holding the same solid (physics.md 2.6; --axes z)");
  a->add_option("--layer-solid", o.layer_rule.solid, "variable layers: integral of phi dz per layer, in d")
      ->check(CLI::PositiveNumber)->capture_default_str();
  a->add_option("--layer-min", o.layer_rule.min, "variable layers: thinnest layer, in d")
      ->check(CLI::PositiveNumber)->capture_default_str();
  a->add_option("--layer-max", o.layer_rule.max, "variable layers: thickest layer, in d")
      ->check(CLI::PositiveNumber)->capture_default_str();
  a->add_option("--lo", o.lo, "region lower corner x,y,z (default: the box)")->delimiter(',')->expected(3);
  a->add_option("--hi", o.hi, "region upper corner x,y,z (default: the box)")->delimiter(',')->expected(3);
  a->add_option("--cutoff", o.cutoff, "kernel cut-off in widths")->capture_default_str()->check(CLI::PositiveNumber);
  a->add_option("--from", o.t_from, "first time to average (skip the transient)");
  a->add_option("--to", o.t_to, "last time to average");
  a->add_option("--every", o.every, "use every n-th selected frame")->capture_default_str()->check(CLI::PositiveNumber);
  a->add_flag("--frame-contacts", o.frame_contacts,
              "P^c from each frame's contact list even where the run sampled the contact stress between frames "
              "(output.contact_stress)");
  a->add_option("--blocks", o.blocks, "time blocks for the bootstrap interval of c_mu")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  a->add_option("--resamples", o.bootstrap.resamples, "bootstrap resamples")->capture_default_str();
  a->add_option("--seed", o.bootstrap.seed, "bootstrap seed")->capture_default_str();
  a->add_option("--dimension", o.dimension, "2 or 3 (LAMMPS dumps do not say; H5MD files do)")
      ->check(CLI::IsMember({2, 3}));
  a->add_flag("--plane-xy", o.plane_xy, "2D input in the x-y plane (LAMMPS 2D): mapped to the core's x-z, D = 2");
  a->add_option("--le-shear-rate", o.le_shear_rate,
                "Lees-Edwards shear rate of a LAMMPS input (its dump has the tilt, not the rate)");
  a->add_option("--particle-density", o.particle_density, "rho_p (default: total mass / total sphere volume)");
  a->add_option("--diameter", o.diameter, "d, the unit of Pe, M, I and lambda (default: mean diameter)");
  a->add_flag("--exclude-fixed", c.exclude_fixed, "leave fixed (glued) grains out of rho, phi and P^k");
  a->add_option("--fluid-viscosity", o.rheology.fluid_viscosity, "eta_f for I_nu, K and St (0: dry)")
      ->capture_default_str();
  a->add_option("--closed-pe", o.rheology.closed_pe, "closed point: Pe >= this ...")->capture_default_str();
  a->add_option("--closed-m", o.rheology.closed_m, "... or M >= this")->capture_default_str();
  a->add_option("--c-y", o.rheology.c_Y, "c_Y of P_xx/P_zz - c_Y")->capture_default_str();
  a->add_option("--yield-bins", o.yield.nbins, "log-spaced Pe (and M) bins of the yield metrics (mu_s*, leave points)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  a->add_option("--yield-min-count", o.yield.min_count, "points for a yield-metric bin to count as resolved")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  a->add_option("--yield-plateau-bins", o.yield.plateau_bins, "mu_s* pools the lowest this-many resolved Pe bins")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  a->add_option("--max-fixed-fraction", o.rheology.max_fixed_fraction,
                "cells with more of their density from glued grains are wall, not flow")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0));
  a->add_option("--drum", c.drum, "a rotating drum about y: axis x, axis z and radius; adds the angle of repose and "
                                  "the profiles across the flowing layer (use with --axes xz)")
      ->expected(3);
  a->add_option("--buoyant-gravity-z", o.buoyant_gravity_z,
                "g~_z = g_z (1 - rho_f/rho_p), for the overburden check of a run in a fluid (default: no check)");
  a->add_option("--buoyant-gravity-x", o.buoyant_gravity_x,
                "g~_x = g_x (1 - rho_f/rho_p) along a slope, for the x balance of a gravity flow in a fluid at rest "
                "(default: no check)");
  a->add_flag("--no-progress", c.no_progress, "no progress line even on a terminal");
  return a;
}

int cmd_analyze(AnalyzeCommand& c) {
  AnalyzeOptions& o = c.opt;
  o.axes = {false, false, false};
  if (c.axes != "none")
    for (char ch : c.axes) {
      if (ch < 'x' || ch > 'z') throw std::invalid_argument("--axes: expected letters among x, y, z (or none), got '" + c.axes + "'");
      o.axes[ch - 'x'] = true;
    }
  o.include_fixed = !c.exclude_fixed;
  if (!c.drum.empty()) {
    if (!(c.drum[2] > 0)) throw std::invalid_argument("--drum: the radius (third number) must be positive");
    o.drum = DrumGeometry{c.drum[0], c.drum[1], c.drum[2]};
  }
  o.inputs.clear();
  std::size_t next_contacts = 0;
  for (const std::string& in : c.inputs) {
    AnalyzeInput ai{in, ""};
    std::FILE* f = std::fopen(in.c_str(), "rb");
    char sig[4] = {};
    const bool hdf = f && std::fread(sig, 1, 4, f) == 4 && sig[1] == 'H' && sig[2] == 'D' && sig[3] == 'F';
    if (f) std::fclose(f);
    if (!hdf && next_contacts < c.contacts.size()) ai.contacts = c.contacts[next_contacts++];
    o.inputs.push_back(ai);
  }
  if (next_contacts < c.contacts.size())
    throw std::invalid_argument(fmt::format("{} --contacts files for {} LAMMPS inputs", c.contacts.size(), next_contacts));
  const bool tty = !c.no_progress && isatty(STDERR_FILENO);
  if (tty)
    o.progress = [](std::size_t done, std::size_t total) {
      std::fprintf(stderr, "\ranalyze: frame %zu/%zu", done, total);
      if (done == total) std::fprintf(stderr, "\r%40s\r", "");
    };

  const AnalyzeResult r = analyze(o);
  const nlohmann::json summary = summary_json(r, o);
  std::filesystem::create_directories(c.output);
  write_fields_h5(c.output + "/fields.h5", r.fields, r.rheology, summary);
  write_file_atomically(c.output + "/summary.json", summary.dump(2) + "\n");

  const GridSpec& g = r.fields.grid;
  fmt::print("{} frames (t = {:.6g} .. {:.6g}), {}D, d = {:.4g}, rho_p = {:.4g}; grid {}x{}x{} cells, width {:.3g}\n",
             r.frames, r.t_first, r.t_last, r.fields.dimension, r.fields.diameter, r.fields.particle_density,
             g.cells[0], g.cells[1], g.cells[2], g.width[g.gridded[2] ? 2 : 0]);
  fmt::print("cells: {} valid (lambda < d), {} closed (Pe >= {} or M >= {})\n", r.rheology.count_valid(),
             r.rheology.count_closed(), o.rheology.closed_pe, o.rheology.closed_m);
  auto num = [](double x) { return std::isfinite(x) ? fmt::format("{:.4g}", x) : std::string("n/a"); };
  fmt::print("c_mu = {} (95% bootstrap interval [{}, {}] over {} time blocks), scatter {} rms\n", num(r.fit.c_mu),
             num(r.fit.ci_lo), num(r.fit.ci_hi), r.fit.n_blocks, num(r.fit.scatter_rms));
  fmt::print("mu_s* = {}, leaves the law below Pe = {} / M = {}\n", num(r.yield.mu_s_star), num(r.yield.pe_leave),
             num(r.yield.m_leave));
  if (r.drum) {
    const DrumMetrics& d = *r.drum;
    fmt::print("drum: dynamic angle of repose {:.2f} deg ({} surface columns), flowing layer {} d deep\n", d.angle_deg,
               d.surface_points, num(d.flowing_layer_depth));
    std::size_t closed = 0;
    for (const DrumProfilePoint& p : d.profile) closed += p.closed ? 1 : 0;
    fmt::print("drum: profile of {} points surface to wall ({} closed); summary.json 'drum.profile'\n", d.profile.size(), closed);
  }
  if (r.transport.present) {
    const TransportMetrics& t = r.transport;
    if (t.flowing)
      fmt::print("transport: tau = {:.4g}; over {} layers -P_xz + tau_f = tau within {}, ", t.imposed_stress,
                 t.layers_checked, num(t.shear_balance_error));
    else
      fmt::print("fluid at rest: load along x S_0 = {}; over {} layers P_xz = the load above (gravity + drag) within {} "
                 "of S_0, ", num(t.imposed_stress), t.layers_checked, num(t.shear_balance_error));
    fmt::print("P_zz = buoyant overburden within {} (with the vertical drag: {}); flux {} (second half against "
               "first: {} sigma)\n", num(t.weight_balance_error), num(t.vertical_balance_error), num(t.flux),
               num(t.flux_drift_sigma));
  }
  for (const std::string& w : r.warnings) fmt::print("warning: {}\n", w);
  fmt::print("wrote {0}/fields.h5 and {0}/summary.json in {1:.3g} s\n", c.output, r.wall_seconds);
  return 0;
}

}  // namespace demcheck
