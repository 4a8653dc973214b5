// SPDX-License-Identifier: MIT
// Scene -> LAMMPS input (Debian's "29 Sep 2021 - Update 2"): the input script, a data file with the
// particles the scene's packing generated (build_system(), so both codes start from the same state,
// bit for bit), the dumps the readers of core/io understand, and notes on what is approximate.
// The mapping, row by row: lammps_mapping_table() and docs/lammps_translation.md. A scene the
// translator cannot express throws TranslateError naming the scene key and what LAMMPS lacks.
//
// 2D: LAMMPS's 2D plane is x-y, the core's is x-z. Positions, velocities and forces are written
// with y and z exchanged (P = the reflection y <-> z); angular velocities, pseudovectors, pick up
// the determinant -1 of the reflection: omega_LAMMPS = -P omega_core (rotation about the core's +y
// is rotation about LAMMPS's -z). lammps_xy_to_xz() maps dumps back.
#pragma once
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/io/snapshot.hpp"
#include "core/scene/scene.hpp"

namespace demcheck {

struct System;

// A scene (or a part of it) that LAMMPS cannot run as the core does. key(): the scene key.
class TranslateError : public std::runtime_error {
 public:
  TranslateError(const std::string& key, const std::string& what)
      : std::runtime_error(key + ": " + what), key_(key) {}
  const std::string& key() const noexcept { return key_; }

 private:
  std::string key_;
};

struct TranslateOptions {
  // Translate what can only be approximated (restitution damping over several effective masses,
  // a sliding rule other than LAMMPS's) instead of refusing; every approximation goes into notes.
  bool allow_approximate = false;
  std::int64_t steps = 0;        // run length; 0: the scene's duration or steps
  std::int64_t dump_every = 0;   // atoms.dump + contacts.dump interval; 0: output.every (else only the ends)
  std::int64_t check_every = 0;  // > 0: also check.dump every this many steps (per-atom only)
  bool contacts = true;          // write contacts.dump (compute property/local + pair/local)
};

// The LAMMPS numbers the scene maps to (pair style and its coefficients; the walls' own gamman
// and gammat, which see m_eff = m_i).
struct LammpsParameters {
  std::string pair_style;        // gran/hooke/history | gran/hertz/history
  double kn = 0, kt = 0, gamman = 0, gammat = 0, xmu = 0;
  int dampflag = 0;
  bool limit_damping = false;
  double gamman_wall = 0, gammat_wall = 0;
  // Effective masses the scene's contacts can have, and the restitution LAMMPS then gives
  // (linear law; NaN for Hertz). Pairs include free-glued pairs (m_eff = m_free, fix freeze).
  double meff_pair_min = 0, meff_pair_max = 0, meff_wall_min = 0, meff_wall_max = 0;
  double e_pair_min = 0, e_pair_max = 0, e_wall_min = 0, e_wall_max = 0;
  double zeta_max = 0;           // largest normal damping ratio over those masses (0: no dashpot)
};

struct LammpsDeck {
  std::string input;             // in.lammps
  std::string data;              // data.lammps (Atoms # sphere + Velocities)
  std::string masses;            // masses.txt: exact per-atom masses (variable atomfile, set mass)
  std::vector<std::string> notes;  // what is approximate or differs, one sentence each
  bool exact = true;             // false: some mapping is approximate (see notes)
  bool same_time_scheme = true;  // time.scheme lammps, or no dashpot (then consistent is the same algorithm)
  LammpsParameters params;
  int dimension = 3;
  double dt = 0;
  std::int64_t steps = 0, dump_every = 0, check_every = 0;
  double le_velocity = 0;        // Lees-Edwards gdot * L_gradient (0: none)
  double le_length_x = 0;        // flow-direction edge (to fold the offset)
  std::size_t particles = 0;
  bool contacts = true;
  std::string scene_name;
  static constexpr const char* kInput = "in.lammps";
  static constexpr const char* kData = "data.lammps";
  static constexpr const char* kMasses = "masses.txt";
  static constexpr const char* kLog = "log.lammps";
  static constexpr const char* kAtoms = "atoms.dump";
  static constexpr const char* kContacts = "contacts.dump";
  static constexpr const char* kCheck = "check.dump";
};

// Throws TranslateError (key + what LAMMPS lacks) or SceneError (a scene that does not build).
LammpsDeck translate_to_lammps(const Scene& scene, const TranslateOptions& options = {});
// The same for a state the core has reached (a System built from `scene` and run for s.step steps):
// LAMMPS continues from its positions, velocities, spins, walls and Lees-Edwards offset, for
// options.steps steps (0: the rest of the scene). Tangential contact histories do not carry over
// (LAMMPS starts them at 0), so with friction the deck is approximate (notes).
LammpsDeck translate_state_to_lammps(const Scene& scene, const System& state, const TranslateOptions& options = {});

// One row of the mapping: scene key (and value), the LAMMPS side, the rule, when it is exact.
struct MappingRow {
  const char* scene;
  const char* lammps;
  const char* rule;
  const char* exact;
};
const std::vector<MappingRow>& lammps_mapping_table();

// LAMMPS 2D (x-y plane) -> the core's 2D (x-z plane), in place: positions, velocities, contact
// forces and branches, fluid forces: y <-> z; angular velocities: omega -> -(P omega) (a rotation
// about LAMMPS +z is one about the core's -y); box lo/length exchanged, periodic flags exchanged
// except that y (LAMMPS's z, periodic by necessity) is marked non-periodic; dimension = 2. The
// Lees-Edwards offset is kept (LAMMPS's xy tilt must already sit in le_offset: read_lammps_output
// does that).
void lammps_xy_to_xz(Snapshot& s);

// The core's vector / pseudovector in LAMMPS's frame (identity in 3D).
Vec3 to_lammps_frame(const Vec3& v, int dimension);
Vec3 to_lammps_frame_pseudo(const Vec3& w, int dimension);

}  // namespace demcheck
