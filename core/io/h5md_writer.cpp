// SPDX-License-Identifier: MIT
#include "core/io/h5md_writer.hpp"

#include <cstring>
#include <vector>

namespace demcheck {
namespace {

static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 arrays are written as contiguous doubles");

const double* flat(const std::vector<Vec3>& v) { return v.front().data(); }

std::vector<std::string> boundary(const bool periodic[3]) {
  std::vector<std::string> b;
  for (int a = 0; a < 3; ++a) b.emplace_back(periodic[a] ? "periodic" : "none");
  return b;
}

}  // namespace

H5mdWriter::H5mdWriter(const std::string& path, const H5mdMeta& meta)
    : path_(path), dimension_(meta.dimension), write_contacts_(meta.write_contacts) {
  if (meta.dimension != 2 && meta.dimension != 3)
    throw IoError(path + ":/parameters: dimension must be 2 or 3, got " + std::to_string(meta.dimension));
  file_ = h5::create_file(path);
  const hid_t f = file_.id();

  h5::Group h5md = h5::create_group(f, "h5md");
  h5::write_attribute(h5md.id(), "version", std::vector<int>{1, 1});
  h5::write_attribute(h5::create_group(h5md.id(), "author").id(), "name", "demcheck");
  h5::Group creator = h5::create_group(h5md.id(), "creator");
  h5::write_attribute(creator.id(), "name", "demcheck");
  h5::write_attribute(creator.id(), "version", meta.creator_version);

  h5::Group particles = h5::create_group(f, "particles");
  h5::create_group(particles.id(), "all");
  h5::create_group(f, "observables");

  h5::Group params = h5::create_group(f, "parameters");
  h5::write_string_dataset(params.id(), "scene", meta.scene_text);
  h5::write_attribute(params.id(), "dimension", meta.dimension);
  h5::write_attribute(params.id(), "units", meta.units_note);
  h5::Group prov = h5::create_group(params.id(), "provenance");
  for (const auto& [key, value] : meta.provenance) h5::write_attribute(prov.id(), key, value);

  if (write_contacts_) {
    h5::Group c = h5::create_group(f, "contacts");
    c_.i = h5::create_extensible(c.id(), "i", h5::Type::Int64);
    c_.j = h5::create_extensible(c.id(), "j", h5::Type::Int64);
    c_.force = h5::create_extensible(c.id(), "force", h5::Type::Float64, {3});
    c_.branch = h5::create_extensible(c.id(), "branch", h5::Type::Float64, {3});
    c_.overlap = h5::create_extensible(c.id(), "overlap", h5::Type::Float64);
    c_.offset = h5::create_extensible(c.id(), "offset", h5::Type::Int64);
    c_.step = h5::create_extensible(c.id(), "step", h5::Type::Int64);
    c_.time = h5::create_extensible(c.id(), "time", h5::Type::Float64);
    const std::int64_t zero = 0;
    h5::append_rows(c_.offset, &zero, 1);
  }
  h5::flush(file_);
}

H5mdWriter::~H5mdWriter() {
  try {
    close();
  } catch (...) {
  }
}

void H5mdWriter::validate(const Snapshot& s) const {
  const std::string at = path_ + ":/particles/all";
  const std::string frame = "snapshot at step " + std::to_string(s.step) + ": ";
  if (!file_) throw IoError(at + ": " + frame + "append after close()");
  if (s.dimension != dimension_)
    throw IoError(path_ + ":/parameters@dimension: " + frame + "dimension " + std::to_string(s.dimension) +
                  ", the file was opened for " + std::to_string(dimension_));
  const std::size_t n = s.size();
  if (n == 0) throw IoError(at + "/id/value: " + frame + "has no particles");
  auto check = [&](std::size_t size, const char* name) {
    if (size != n)
      throw IoError(at + "/" + name + "/value: " + frame + std::to_string(size) + " " + name +
                    " entries for " + std::to_string(n) + " particle ids");
  };
  check(s.position.size(), "position");
  check(s.velocity.size(), "velocity");
  check(s.omega.size(), "omega");
  check(s.radius.size(), "radius");
  check(s.mass.size(), "mass");
  check(s.fixed.size(), "fixed");
  if (!started_) {
    if (!s.fluid_force.empty()) check(s.fluid_force.size(), "fluid_force");
    return;
  }
  if (n != n_)
    throw IoError(at + "/position/value: " + frame + std::to_string(n) + " particles, the file holds " +
                  std::to_string(n_) + " per frame");
  if (fluid_ != !s.fluid_force.empty())
    throw IoError(at + "/fluid_force/value: " + frame + (fluid_ ? "lacks" : "has") +
                  " a fluid force, unlike the first frame");
  if (fluid_) check(s.fluid_force.size(), "fluid_force");
  if (s.fluid.z.size() != fluid_nodes_ || (fluid_nodes_ > 0 && (s.fluid.u.size() != fluid_nodes_ ||
                                                                 s.fluid.stress.size() + 1 != fluid_nodes_)))
    throw IoError(path_ + ":/observables/fluid: " + frame + "a fluid profile of " + std::to_string(s.fluid.z.size()) +
                  " nodes, the first frame had " + std::to_string(fluid_nodes_));
  if (s.contact_stress.value.size() != stress_bins_)
    throw IoError(path_ + ":/observables/contact_stress: " + frame + "a profile of " +
                  std::to_string(s.contact_stress.value.size()) + " bins, the first frame had " +
                  std::to_string(stress_bins_));
  for (int a = 0; a < 3; ++a)
    if (s.box.periodic[a] != periodic_[a])
      throw IoError(at + "/box@boundary: " + frame + "periodicity differs from the first frame's");
}

h5::Dataset H5mdWriter::element(hid_t parent, const std::string& name, h5::Type type,
                                const std::vector<hsize_t>& inner, hsize_t compress) {
  h5::Group g = h5::create_group(parent, name);
  h5::hard_link(file_.id(), "/particles/all/position/step", g.id(), "step");
  h5::hard_link(file_.id(), "/particles/all/position/time", g.id(), "time");
  return h5::create_extensible(g.id(), "value", type, inner, compress);
}

void H5mdWriter::create_elements(const Snapshot& s) {
  n_ = s.size();
  fluid_ = !s.fluid_force.empty();
  for (int a = 0; a < 3; ++a) periodic_[a] = s.box.periodic[a];
  const hsize_t n = n_;
  h5::Group all = h5::open_group(file_.id(), "/particles/all");
  h5::Group pos = h5::create_group(all.id(), "position");
  p_.step = h5::create_extensible(pos.id(), "step", h5::Type::Int64);
  p_.time = h5::create_extensible(pos.id(), "time", h5::Type::Float64);
  p_.position = h5::create_extensible(pos.id(), "value", h5::Type::Float64, {n, 3});
  p_.velocity = element(all.id(), "velocity", h5::Type::Float64, {n, 3});
  p_.omega = element(all.id(), "omega", h5::Type::Float64, {n, 3});
  p_.radius = element(all.id(), "radius", h5::Type::Float64, {n});
  p_.mass = element(all.id(), "mass", h5::Type::Float64, {n});
  p_.id = element(all.id(), "id", h5::Type::Int64, {n});
  p_.fixed = element(all.id(), "fixed", h5::Type::Int64, {n});
  if (fluid_) p_.fluid_force = element(all.id(), "fluid_force", h5::Type::Float64, {n, 3});

  h5::Group box = h5::create_group(all.id(), "box");
  h5::write_attribute(box.id(), "dimension", 3);
  h5::write_attribute(box.id(), "boundary", boundary(periodic_));
  p_.edges = element(box.id(), "edges", h5::Type::Float64, {3});
  p_.offset = element(box.id(), "offset", h5::Type::Float64, {3});
  p_.le_offset = element(box.id(), "lees_edwards_offset", h5::Type::Float64);
  p_.le_velocity = element(box.id(), "lees_edwards_velocity", h5::Type::Float64);
  fluid_nodes_ = s.fluid.z.size();
  if (fluid_nodes_ > 0) {
    if (s.fluid.u.size() != fluid_nodes_ || s.fluid.stress.size() + 1 != fluid_nodes_)
      throw IoError(path_ + ":/observables/fluid: the profile's arrays disagree in length");
    h5::Group obs = h5::open_group(file_.id(), "/observables");
    h5::Group fl = h5::create_group(obs.id(), "fluid");
    h5::write_array(fl.id(), "z", {hsize_t(fluid_nodes_)}, s.fluid.z.data());
    h5::write_array(fl.id(), "top_stress", {1}, &s.fluid.top_stress);
    p_.fluid_u = element(fl.id(), "velocity", h5::Type::Float64, {hsize_t(fluid_nodes_)});
    p_.fluid_stress = element(fl.id(), "stress", h5::Type::Float64, {hsize_t(fluid_nodes_ - 1)});
  }
  stress_bins_ = s.contact_stress.value.size();
  if (stress_bins_ > 0) {
    static_assert(sizeof(Mat3) == 9 * sizeof(double), "Mat3 arrays are written as contiguous doubles");
    h5::Group obs = h5::open_group(file_.id(), "/observables");
    h5::Group cs = h5::create_group(obs.id(), "contact_stress");
    const double grid[2] = {s.contact_stress.lo, s.contact_stress.bin};
    h5::write_array(cs.id(), "grid", {2}, grid);
    p_.stress_value = element(cs.id(), "tensor", h5::Type::Float64, {hsize_t(stress_bins_), 3, 3}, 128);
    p_.stress_samples = element(cs.id(), "samples", h5::Type::Int64);
    p_.stress_outside = element(cs.id(), "outside", h5::Type::Float64);
  }
  started_ = true;
}

void H5mdWriter::append_contacts(const Snapshot& s) {
  const std::size_t c = s.contacts.size();
  std::vector<std::int64_t> i(c), j(c);
  std::vector<double> force(3 * c), branch(3 * c), overlap(c);
  for (std::size_t k = 0; k < c; ++k) {
    const SnapshotContact& ct = s.contacts[k];
    i[k] = ct.i;
    j[k] = ct.j;
    std::memcpy(&force[3 * k], ct.force.data(), 3 * sizeof(double));
    std::memcpy(&branch[3 * k], ct.branch.data(), 3 * sizeof(double));
    overlap[k] = ct.overlap;
  }
  h5::append_rows(c_.i, i.data(), c);
  h5::append_rows(c_.j, j.data(), c);
  h5::append_rows(c_.force, force.data(), c);
  h5::append_rows(c_.branch, branch.data(), c);
  h5::append_rows(c_.overlap, overlap.data(), c);
  contact_rows_ += static_cast<std::int64_t>(c);
  h5::append_rows(c_.offset, &contact_rows_, 1);
  h5::append_rows(c_.step, &s.step, 1);
  h5::append_rows(c_.time, &s.time, 1);
}

void H5mdWriter::append(const Snapshot& s) {
  validate(s);
  if (!started_) create_elements(s);
  h5::append_rows(p_.position, flat(s.position), 1);
  h5::append_rows(p_.velocity, flat(s.velocity), 1);
  h5::append_rows(p_.omega, flat(s.omega), 1);
  h5::append_rows(p_.radius, s.radius.data(), 1);
  h5::append_rows(p_.mass, s.mass.data(), 1);
  h5::append_rows(p_.id, s.id.data(), 1);
  const std::vector<std::int64_t> fixed(s.fixed.begin(), s.fixed.end());
  h5::append_rows(p_.fixed, fixed.data(), 1);
  if (fluid_) h5::append_rows(p_.fluid_force, flat(s.fluid_force), 1);
  h5::append_rows(p_.edges, s.box.length.data(), 1);
  h5::append_rows(p_.offset, s.box.lo.data(), 1);
  h5::append_rows(p_.le_offset, &s.box.le_offset, 1);
  h5::append_rows(p_.le_velocity, &s.box.le_velocity, 1);
  if (fluid_nodes_ > 0) {
    h5::append_rows(p_.fluid_u, s.fluid.u.data(), 1);
    h5::append_rows(p_.fluid_stress, s.fluid.stress.data(), 1);
  }
  if (stress_bins_ > 0) {
    // Up to the last non-zero bin (above it the flow has no contacts), element by element in row
    // order (Eigen stores a matrix by columns): value[t][k][a][b] = P_ab.
    const std::vector<Mat3>& v = s.contact_stress.value;
    std::size_t used = stress_bins_;
    while (used > 0 && (v[used - 1].array() == 0.0).all()) --used;
    std::vector<double> rows(9 * used);
    for (std::size_t k = 0; k < used; ++k)
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) rows[9 * k + 3 * a + b] = v[k](a, b);
    h5::append_row_prefix(p_.stress_value, rows.data(), used);
    h5::append_rows(p_.stress_samples, &s.contact_stress.samples, 1);
    h5::append_rows(p_.stress_outside, &s.contact_stress.outside, 1);
  }
  if (write_contacts_) append_contacts(s);
  h5::append_rows(p_.time, &s.time, 1);
  h5::append_rows(p_.step, &s.step, 1);  // last: this row makes the frame visible to readers
  ++frames_;
  h5::flush(file_);
}

void H5mdWriter::flush() {
  if (file_) h5::flush(file_);
}

void H5mdWriter::close() {
  if (!file_) return;
  h5::flush(file_);
  p_ = Particles{};
  c_ = Contacts{};
  const hid_t id = file_.release();
  if (H5Fclose(id) < 0) h5::fail(path_ + ":/", "cannot close file");
}

}  // namespace demcheck
