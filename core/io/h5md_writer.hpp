// SPDX-License-Identifier: MIT
// H5MD 1.1 trajectory writer (spec: h5md.nongnu.org, release 1.1). One frame per append():
//
//   /h5md                      version = [1,1]; author/name; creator/{name, version}
//   /particles/all/<element>   time-dependent elements {step int64[T], time double[T], value}:
//       position, velocity, omega   value double[T][N][3]
//       radius, mass                value double[T][N]
//       id, fixed                   value int64[T][N]
//       fluid_force                 value double[T][N][3]   (the fluid's drag; only when the first frame has one)
//     every element's step/time is a hard link to position/step and position/time
//   /particles/all/box         @dimension = 3 (positions are 3-vectors; 2D scenes have y = 0),
//                              @boundary = String[3] of "periodic" / "none";
//       edges value[T][3], offset (lower corner) value[T][3],
//       lees_edwards_offset value[T], lees_edwards_velocity value[T]   (linked step/time too)
//   /contacts                  (when meta.write_contacts) rows concatenated over frames:
//       i, j int64[C]; force, branch double[C][3]; overlap double[C];
//       offset int64[T+1] (frame k owns rows offset[k]..offset[k+1]); step int64[T]; time double[T]
//   /observables/fluid         (only when the first frame has a fluid profile, Snapshot::fluid)
//       z double[K] (the grid), top_stress double[1];
//       velocity {step, time (links), value double[T][K]}, stress {step, time, value double[T][K-1]}
//   /observables/contact_stress (only when the first frame has one, Snapshot::contact_stress)
//       grid double[2] = [lo, bin] (bin k spans [lo + k bin, lo + (k + 1) bin]);
//       tensor {step, time (links), value double[T][B][3][3]} (chunks of 128 bins, shuffled and
//       deflated; the bins past a frame's last non-zero one are not stored and read back as 0),
//       samples {.., value int64[T]}, outside {.., value double[T]}
//   /parameters                scene = the scene text; @dimension; @units; provenance/@<key>
//
// Each append writes the values first and position/step last, then flushes the file, so a run
// killed between appends leaves every appended frame readable, and a torn last frame shows up as
// datasets one row longer than position/step (the reader ignores those rows).
#pragma once
#include <cstdint>
#include <map>
#include <string>

#include "core/io/hdf5_handle.hpp"
#include "core/io/snapshot.hpp"

namespace demcheck {

struct H5mdMeta {
  std::string scene_text;                         // stored verbatim in /parameters/scene
  std::string units_note;                         // e.g. "length d, density rho_p, stress P"
  std::map<std::string, std::string> provenance;  // git revision, compiler, flags, seed, threads...
  int dimension = 3;                              // 2 or 3; every appended Snapshot must agree
  bool write_contacts = true;
  std::string creator_version;
};

class H5mdWriter {
 public:
  // Creates (truncates) `path` and writes /h5md and /parameters. Throws IoError.
  H5mdWriter(const std::string& path, const H5mdMeta& meta);
  ~H5mdWriter();  // close(), swallowing errors: call close() to see them
  H5mdWriter(H5mdWriter&&) noexcept = default;
  H5mdWriter& operator=(H5mdWriter&&) noexcept = default;
  H5mdWriter(const H5mdWriter&) = delete;
  H5mdWriter& operator=(const H5mdWriter&) = delete;

  // Appends one frame and flushes. The particle count, the boundary flags and the presence of a
  // fluid force are fixed by the first frame; a later frame that differs throws IoError, as does a
  // frame whose arrays disagree in length or whose dimension differs from meta.dimension.
  void append(const Snapshot& s);
  void flush();
  void close();  // idempotent; append() after close() throws
  std::size_t frames() const { return frames_; }

 private:
  void validate(const Snapshot& s) const;
  void create_elements(const Snapshot& s);
  h5::Dataset element(hid_t parent, const std::string& name, h5::Type type,
                      const std::vector<hsize_t>& inner = {}, hsize_t compress = 0);
  void append_contacts(const Snapshot& s);

  std::string path_;
  int dimension_ = 3;
  bool write_contacts_ = true;
  h5::File file_;
  std::size_t n_ = 0, frames_ = 0;
  std::int64_t contact_rows_ = 0;
  bool started_ = false, fluid_ = false;
  std::size_t fluid_nodes_ = 0;  // 0: no fluid profile
  std::size_t stress_bins_ = 0;  // 0: no contact stress profile
  bool periodic_[3] = {false, false, false};

  struct Particles {
    h5::Dataset step, time, position, velocity, omega, radius, mass, id, fixed, fluid_force;
    h5::Dataset edges, offset, le_offset, le_velocity;
    h5::Dataset fluid_u, fluid_stress;
    h5::Dataset stress_value, stress_samples, stress_outside;  // /observables/contact_stress
  } p_;
  struct Contacts {
    h5::Dataset i, j, force, branch, overlap, offset, step, time;
  } c_;
};

}  // namespace demcheck
