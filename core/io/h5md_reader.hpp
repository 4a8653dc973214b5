// SPDX-License-Identifier: MIT
// Reads H5MD trajectories back into Snapshots: exactly (bit-identical) for files H5mdWriter wrote,
// and leniently for other producers' H5MD files (see below). The layout is documented in
// core/io/h5md_writer.hpp.
//
// Required in every file: /h5md, /particles/all/position/{step,time,value[T][N][3]} and
// /particles/all/box/edges/value[T][3]. In files whose /h5md/creator@name is "demcheck" every
// element the writer writes is required too; in other files a missing velocity/omega/box offset/
// Lees-Edwards element reads as zeros, radius and mass as 0, id as 0..N-1, fixed as 0.
// The frame count is the length of position/step; longer datasets (a torn last frame of a killed
// run) are accepted, shorter ones are an error. Every problem throws IoError naming the file, the
// dataset path and what was expected.
#pragma once
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "core/io/hdf5_handle.hpp"
#include "core/io/snapshot.hpp"

namespace demcheck {

class H5mdReader {
 public:
  explicit H5mdReader(const std::string& path);  // opens read-only and validates every shape

  std::size_t frames() const { return frames_; }
  std::size_t particles() const { return n_; }
  Snapshot read(std::size_t k) const;            // frame k < frames()
  std::string scene_text() const;                // /parameters/scene, "" when absent
  int dimension() const { return dimension_; }   // /parameters@dimension, else 3
  std::vector<double> times() const;             // position/time of every frame
  std::map<std::string, std::string> provenance() const;  // /parameters/provenance attributes
  bool has_contacts() const { return static_cast<bool>(c_.offset); }

 private:
  h5::Dataset element(const std::string& name, const std::vector<hsize_t>& inner, bool required) const;
  void open_contacts();

  std::string path_;
  h5::File file_;
  std::size_t frames_ = 0, n_ = 0;
  int dimension_ = 3;
  bool strict_ = false;
  bool periodic_[3] = {false, false, false};
  struct Particles {
    h5::Dataset step, time, position, velocity, omega, radius, mass, id, fixed, fluid_force;
    h5::Dataset edges, offset, le_offset, le_velocity;
    h5::Dataset fluid_u, fluid_stress;  // /observables/fluid (optional)
    h5::Dataset stress_tensor, stress_samples, stress_outside;  // /observables/contact_stress (optional)
  } p_;
  double stress_lo_ = 0.0, stress_bin_ = 0.0;
  std::size_t stress_bins_ = 0;
  std::vector<double> fluid_z_;
  double fluid_top_stress_ = 0.0;
  struct Contacts {
    h5::Dataset i, j, force, branch, overlap, offset;
  } c_;
  std::vector<std::int64_t> offsets_;  // contacts/offset, frames + 1 entries
};

// Every frame of `path`.
std::vector<Snapshot> read_h5md(const std::string& path);

}  // namespace demcheck
