// SPDX-License-Identifier: MIT
// `demcheck analyze`: trajectories (H5MD, or LAMMPS per-atom dumps with their per-contact dump
// local) -> time-averaged coarse-grained fields -> local rheology -> c_mu with a bootstrap interval
// over time blocks, yield metrics and collapse scatters. The summary's keys: docs/summary_keys.md.
#pragma once
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/analysis/coarse_grain.hpp"
#include "core/analysis/drum.hpp"
#include "core/analysis/fits.hpp"
#include "core/analysis/layers.hpp"
#include "core/analysis/rheology.hpp"
#include "core/analysis/transport.hpp"

namespace demcheck {

struct AnalyzeInput {
  std::string path;          // .h5 (H5MD, detected by the HDF5 signature) or a LAMMPS text dump
  std::string contacts;      // LAMMPS: the dump local file with the contacts ("" = none)
};

struct AnalyzeOptions {
  std::vector<AnalyzeInput> inputs;
  int dimension = 0;                     // 0: the file's (H5MD), else 3; LAMMPS dumps do not say
  bool plane_xy = false;                 // the input's 2D flow plane is x-y (LAMMPS): map it to x-z
  std::array<bool, 3> axes = {false, false, true};  // gridded axes (default: layers along z)
  std::vector<double> width;             // kernel sd per gridded axis (1 value: all); empty: d
  std::vector<double> spacing;           // cell size per gridded axis; empty: width / 2
  // Layers of variable thickness (layers.hpp; axes z only): their edges from the frames' solid by
  // `layer_rule`, in place of `spacing` along z.
  bool variable_layers = false;
  LayerRule layer_rule;
  std::vector<double> lo, hi;            // region per axis (3 values); empty: the box
  double cutoff = 3.0;                   // kernel cut-off in widths
  double t_from = -std::numeric_limits<double>::infinity();  // frames with t_from <= t <= t_to
  double t_to = std::numeric_limits<double>::infinity();
  std::size_t every = 1;                 // every n-th of the selected frames
  std::size_t blocks = 10;               // time blocks for the bootstrap (fewer if fewer frames)
  // Lees-Edwards shear rate for inputs that do not carry the image velocity (a LAMMPS dump holds
  // the tilt but not its rate): le_velocity = rate * Lz. NaN: as the file says.
  double le_shear_rate = std::numeric_limits<double>::quiet_NaN();
  double particle_density = 0.0;         // rho_p; 0: from the masses
  double diameter = 0.0;                 // d; 0: mean grain diameter
  bool include_fixed = true;
  // P^c from the frames' contact lists even where they carry a contact stress profile sampled in
  // the run (coarse_grain.hpp): the instantaneous stress of each frame, for comparisons.
  bool frame_contacts = false;
  RheologyOptions rheology;
  BootstrapOptions bootstrap;
  YieldOptions yield;
  std::optional<DrumGeometry> drum;      // a rotating drum (axis y): angle of repose and profiles
  bool drum_from_scene = false;          // `drum: scene`: the caller fills `drum` from the scene's cylinder
  // The buoyant gravity's z component g~_z = g_z (1 - rho_f/rho_p), for the overburden of the
  // transport checks (transport.hpp); NaN: not known, the weight balance is skipped. Its x component
  // (along a slope) is the load of a gravity flow's x balance; NaN skips that in a fluid at rest.
  double buoyant_gravity_z = std::numeric_limits<double>::quiet_NaN();
  double buoyant_gravity_x = std::numeric_limits<double>::quiet_NaN();
  std::function<void(std::size_t done, std::size_t total)> progress;  // per frame; may be empty
  // Sees every selected frame as the analysis does (mapped to x-z, masses and image velocity set);
  // may be empty. `demcheck validate` identifies the contact law with it (contact_law.hpp).
  std::function<void(const Snapshot&)> on_frame;
};

struct AnalyzeResult {
  Fields fields;                         // averaged over every selected frame
  LocalRheology rheology;                // of `fields`
  std::vector<LocalRheology> blocks;     // one per time block
  CmuFit fit;
  // The closed-point sums of every bootstrap resample, in draw order (seed opt.bootstrap.seed):
  // simulations analysed with the same seed and block count can be pooled resample by resample
  // (core/sweep/sweep_collect.cpp), which is a bootstrap over joint time blocks.
  std::vector<CmuSums> resample_sums;
  YieldMetrics yield;
  CollapseMetrics collapse;
  std::vector<Bin> mu_vs_pe, mu_vs_i, mu_vs_i_nu, mu_vs_k;  // log bins of mu over the closed cells
  std::size_t frames = 0;
  double t_first = 0, t_last = 0;
  double wall_seconds = 0;
  nlohmann::json inputs;                 // per input: path, format, frames used, provenance
  std::vector<std::string> warnings;     // e.g. "no contacts in the input: P^c = 0"
  std::optional<DrumMetrics> drum;       // with AnalyzeOptions::drum
  TransportMetrics transport;            // when the frames carry a flowing fluid's profile
  // Bulk phi of the second half of the time blocks minus the first (NaN: fewer than 4 blocks);
  // a warning when it is above 0.005 and 4 standard errors.
  double phi_drift = std::numeric_limits<double>::quiet_NaN();
  // Frames whose contact stress came from the profile sampled in the run, and its samples per frame.
  std::size_t sampled_frames = 0;
  double samples_per_frame = 0;
};

// What an analysis takes from the scene of the run it analyses: the drum (with drum_from_scene), the
// fluid's viscosity for I_nu, K and St (unless given), and the buoyant gravity.
void complete_from_scene(AnalyzeOptions& o, const Scene& sc);

// Throws IoError for unreadable input and std::invalid_argument for options that do not fit it.
AnalyzeResult analyze(const AnalyzeOptions& opt);

// The warning an analysis with the momentum-balance checks gives when its frames lie more than 10
// contact durations t_c apart ("" otherwise): a frame sees the force of an impact or a collision
// only if it falls inside it, so the contact stress carries that sampling (golden/README.md,
// "Sampling the contacts": frames 30 t_c apart left the CI viscous saltation's balance at 9 %,
// 3 t_c apart at 1.4 %). Not given where every frame's P^c is the run's sampled profile.
std::string sparse_contact_sampling_warning(double frame_gap, double contact_time);

// The summary.json object: inputs, grid, frames, timing, and the rheology summary.
nlohmann::json summary_json(const AnalyzeResult& r, const AnalyzeOptions& opt);

// Fields and per-cell rheology to HDF5: /grid, /fields/<name>, /rheology/<name>, each dataset
// shaped [nz][ny][nx] (+ [3] vectors, + [3][3] tensors), with a "description" attribute.
void write_fields_h5(const std::string& path, const Fields& f, const LocalRheology& r, const nlohmann::json& summary);

}  // namespace demcheck
