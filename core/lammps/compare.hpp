// SPDX-License-Identifier: MIT
// The cross-check of the reference core against LAMMPS on one scene: both codes run the same
// initial state (translate_to_lammps), then
//   impact scenes (at most two grains, or one and plane walls): rebound velocities, e, the
//     tangential rebound and the contact duration, measured the same way on both trajectories;
//   every scene: positions, velocities and angular velocities after `check_step` steps, before
//     chaos amplifies round-off, against a tolerance from the time schemes' order;
//   scenes with many grains: phi, mu, P, T and c_mu of analyze() over the same time window, with
//     tolerances scaled by the measured fluctuations (time blocks; bootstrap interval for c_mu).
// Every row carries the basis of its tolerance and, when it fails, the symptom it points to.
#pragma once
#include <cstdint>
#include <functional>
#include <limits>
#include <ostream>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/io/snapshot.hpp"
#include "core/lammps/translate.hpp"
#include "core/scene/scene.hpp"

namespace demcheck {

struct CrosscheckOptions {
  std::string dir = "crosscheck";   // LAMMPS files in DIR/lammps, the core's frames in DIR/core
  std::int64_t steps = 0;           // run length of both codes (0: the scene's)
  std::int64_t check_step = 0;      // particle-level comparison step (0: min(steps, 300); impacts: the end)
  bool allow_approximate = false;   // translate approximately instead of refusing
  std::size_t bulk_min_grains = 100;  // bulk comparison from this many free grains on
  std::string lmp = "lmp";          // the LAMMPS executable
  std::function<void(LammpsDeck&)> edit_deck;  // applied before LAMMPS runs (tests: a wrong input)
  std::ostream* log = nullptr;      // progress lines
};

struct CrosscheckRow {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  std::string group;                // impact | particles | bulk
  std::string quantity;
  double core = kNaN, lammps = kNaN, difference = kNaN, tolerance = kNaN;
  std::string basis;                // why the tolerance is what it is
  std::string verdict;              // pass | FAIL | n/a (informational, not counted)
  std::string hint;                 // on failure: the likely cause
};

struct CrosscheckReport {
  std::string scene, source, lammps_version, kind;  // kind: impact | particles | bulk
  bool exact = true, same_time_scheme = true;
  int dimension = 3;
  double dt = 0, t_contact = 0;
  std::int64_t steps = 0, check_step = 0;
  double core_seconds = 0, lammps_seconds = 0;
  LammpsParameters params;
  std::vector<std::string> notes;
  std::vector<CrosscheckRow> rows;
  std::string dir;

  bool passed() const;              // no counted row fails
  std::size_t failures() const;
  nlohmann::json json() const;
  std::string table() const;        // quantity, core, LAMMPS, difference, tolerance, verdict, basis
};

// Runs both codes and compares. Throws TranslateError (refused translation), LammpsRunError,
// StabilityError (the core stopped), SceneError / IoError.
CrosscheckReport crosscheck_lammps(const Scene& scene, const CrosscheckOptions& options);

// ---- the measurements, exposed for tests ----------------------------------------------------------

// One binary impact measured on a trajectory sampled every step: the first contact's start and
// end interpolated to zero overlap, velocities on the last frame before and the first after it.
struct ImpactMeasure {
  bool contact = false, separated = false;
  double t_start = 0, t_contact = 0, e = 0;
  double vt_before = 0, vt_after = 0;   // contact-point tangential speed
  Vec3 n = Vec3::UnitX();
  std::vector<Vec3> v_after, w_after;   // per particle (index = core id)
  std::vector<Vec3> w_before;           // last frame before the contact
  // The force-time curve: the normal force on grain 0 over each step, m0 (v0(k+1) - v0(k)) / dt . n
  // (what velocity Verlet moved it with, gravity included), keyed by the step it starts from.
  std::map<std::int64_t, double> force_n;
};
// `wall_normal`/`wall_point`/`wall_velocity`: used when the trajectory holds a single grain.
ImpactMeasure measure_impact(const std::vector<Snapshot>& frames, const Vec3& wall_normal, const Vec3& wall_point,
                             const Vec3& wall_velocity);

// Largest differences between two states of the same grains (matched by id): positions (minimum
// image; a Lees-Edwards image crossing also shifts x and v_x), velocities, R * omega.
struct StateDifference {
  double dx = 0, dv = 0, dw = 0;
  std::int64_t worst_x = -1, worst_v = -1, worst_w = -1;
  std::size_t missing = 0;              // ids of `a` absent from `b`
};
StateDifference compare_states(const Snapshot& a, const Snapshot& b);

}  // namespace demcheck
