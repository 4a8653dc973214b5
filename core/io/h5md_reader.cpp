// SPDX-License-Identifier: MIT
#include "core/io/h5md_reader.hpp"

#include <cmath>

namespace demcheck {
namespace {

const std::string kAll = "/particles/all/";

std::string dims_text(const std::vector<hsize_t>& d) {
  std::string s;
  for (hsize_t x : d) s += "[" + std::to_string(x) + "]";
  return d.empty() ? "a scalar" : s;
}

// Checks `ds` has rank 1 + inner.size(), the given inner dimensions and at least `rows` rows.
void expect_shape(const h5::Dataset& ds, const std::string& at, hsize_t rows, const std::vector<hsize_t>& inner) {
  const std::vector<hsize_t> d = h5::shape(ds);
  std::vector<hsize_t> want{rows};
  want.insert(want.end(), inner.begin(), inner.end());
  bool ok = d.size() == want.size() && d[0] >= rows;
  for (std::size_t a = 1; ok && a < d.size(); ++a) ok = d[a] == want[a];
  if (!ok) {
    std::string w = "[>=" + std::to_string(rows) + "]";
    for (hsize_t x : inner) w += "[" + std::to_string(x) + "]";
    throw IoError(at + ": expected shape " + w + ", found " + dims_text(d));
  }
}

std::vector<Vec3> read_vec3(const h5::Dataset& ds, std::size_t k, std::size_t n) {
  std::vector<Vec3> v(n, Vec3::Zero());
  if (ds) h5::read_rows(ds, k, 1, v.front().data());
  return v;
}

}  // namespace

H5mdReader::H5mdReader(const std::string& path) : path_(path) {
  file_ = h5::open_file(path);
  const hid_t f = file_.id();
  if (!h5::exists(f, "/h5md")) throw IoError(path + ":/h5md: expected the H5MD root group, found nothing");
  if (h5::exists(f, "/h5md/creator")) {
    h5::Group creator = h5::open_group(f, "/h5md/creator");
    strict_ = h5::has_attribute(creator.id(), "name") &&
              h5::read_string_attribute(creator.id(), "name") == std::vector<std::string>{"demcheck"};
  }

  p_.step = h5::open_dataset(f, kAll + "position/step");
  const std::vector<hsize_t> steps = h5::shape(p_.step);
  if (steps.size() != 1)
    throw IoError(path + ":" + kAll + "position/step: expected shape [variable], found " + dims_text(steps));
  frames_ = steps[0];
  p_.time = h5::open_dataset(f, kAll + "position/time");
  expect_shape(p_.time, path + ":" + kAll + "position/time", frames_, {});
  p_.position = h5::open_dataset(f, kAll + "position/value");
  const std::vector<hsize_t> pd = h5::shape(p_.position);
  if (pd.size() != 3 || pd[2] != 3)
    throw IoError(path + ":" + kAll + "position/value: expected shape [variable][N][3], found " + dims_text(pd));
  n_ = pd[1];
  expect_shape(p_.position, path + ":" + kAll + "position/value", frames_, {n_, 3});

  const hsize_t n = n_;
  p_.velocity = element("velocity", {n, 3}, strict_);
  p_.omega = element("omega", {n, 3}, strict_);
  p_.radius = element("radius", {n}, strict_);
  p_.mass = element("mass", {n}, strict_);
  p_.id = element("id", {n}, strict_);
  p_.fixed = element("fixed", {n}, strict_);
  p_.fluid_force = element("fluid_force", {n, 3}, false);
  p_.edges = element("box/edges", {3}, true);
  p_.offset = element("box/offset", {3}, strict_);
  p_.le_offset = element("box/lees_edwards_offset", {}, strict_);
  p_.le_velocity = element("box/lees_edwards_velocity", {}, strict_);
  if (h5::exists(f, "/observables/fluid/velocity/value")) {
    std::vector<hsize_t> dims;
    fluid_z_ = h5::read_array(f, "/observables/fluid/z", &dims);
    if (dims.size() != 1 || fluid_z_.size() < 2)
      throw IoError(path + ":/observables/fluid/z: expected at least 2 grid nodes, found " + dims_text(dims));
    const std::vector<double> ts = h5::read_array(f, "/observables/fluid/top_stress");
    if (ts.size() != 1) throw IoError(path + ":/observables/fluid/top_stress: expected 1 value");
    fluid_top_stress_ = ts[0];
    const hsize_t k = fluid_z_.size();
    p_.fluid_u = h5::open_dataset(f, "/observables/fluid/velocity/value");
    expect_shape(p_.fluid_u, path + ":/observables/fluid/velocity/value", frames_, {k});
    p_.fluid_stress = h5::open_dataset(f, "/observables/fluid/stress/value");
    expect_shape(p_.fluid_stress, path + ":/observables/fluid/stress/value", frames_, {k - 1});
  }
  if (h5::exists(f, "/observables/contact_stress/tensor/value")) {
    const std::string at = path + ":/observables/contact_stress/";
    const std::vector<double> grid = h5::read_array(f, "/observables/contact_stress/grid");
    if (grid.size() != 2 || !(grid[1] > 0) || !std::isfinite(grid[0]))
      throw IoError(at + "grid: expected [lo, bin] with bin > 0");
    stress_lo_ = grid[0];
    stress_bin_ = grid[1];
    p_.stress_tensor = h5::open_dataset(f, "/observables/contact_stress/tensor/value");
    const std::vector<hsize_t> dims = h5::shape(p_.stress_tensor);
    if (dims.size() != 4 || dims[1] == 0)
      throw IoError(at + "tensor/value: expected [frames][bins][3][3], found " + dims_text(dims));
    stress_bins_ = dims[1];
    expect_shape(p_.stress_tensor, at + "tensor/value", frames_, {stress_bins_, 3, 3});
    p_.stress_samples = h5::open_dataset(f, "/observables/contact_stress/samples/value");
    expect_shape(p_.stress_samples, at + "samples/value", frames_, {});
    p_.stress_outside = h5::open_dataset(f, "/observables/contact_stress/outside/value");
    expect_shape(p_.stress_outside, at + "outside/value", frames_, {});
  }

  h5::Group box = h5::open_group(f, kAll + "box");
  if (h5::has_attribute(box.id(), "boundary") || strict_) {
    const std::vector<std::string> b = h5::read_string_attribute(box.id(), "boundary");
    if (b.size() != 3) throw IoError(path + ":" + kAll + "box@boundary: expected 3 strings, found " + std::to_string(b.size()));
    for (int a = 0; a < 3; ++a) {
      if (b[a] != "periodic" && b[a] != "none")
        throw IoError(path + ":" + kAll + "box@boundary: expected \"periodic\" or \"none\", found \"" + b[a] + "\"");
      periodic_[a] = b[a] == "periodic";
    }
  }
  if (h5::exists(f, "/parameters")) {
    h5::Group params = h5::open_group(f, "/parameters");
    if (h5::has_attribute(params.id(), "dimension")) {
      const std::vector<int> d = h5::read_int_attribute(params.id(), "dimension");
      if (d.size() != 1 || (d[0] != 2 && d[0] != 3))
        throw IoError(path + ":/parameters@dimension: expected 2 or 3");
      dimension_ = d[0];
    }
  }
  if (h5::exists(f, "/contacts")) open_contacts();
}

h5::Dataset H5mdReader::element(const std::string& name, const std::vector<hsize_t>& inner, bool required) const {
  const std::string at = path_ + ":" + kAll + name + "/value";
  if (!required && !h5::exists(file_.id(), kAll + name + "/value")) return {};
  h5::Dataset ds = h5::open_dataset(file_.id(), kAll + name + "/value");
  expect_shape(ds, at, frames_, inner);
  return ds;
}

void H5mdReader::open_contacts() {
  const hid_t f = file_.id();
  const std::string at = path_ + ":/contacts/";
  c_.offset = h5::open_dataset(f, "/contacts/offset");
  expect_shape(c_.offset, at + "offset", frames_ + 1, {});
  offsets_.resize(frames_ + 1);
  h5::read_rows(c_.offset, 0, frames_ + 1, offsets_.data());
  if (offsets_[0] != 0) throw IoError(at + "offset: expected offset[0] = 0, found " + std::to_string(offsets_[0]));
  for (std::size_t k = 0; k < frames_; ++k)
    if (offsets_[k + 1] < offsets_[k])
      throw IoError(at + "offset: expected non-decreasing offsets, found offset[" + std::to_string(k + 1) +
                    "] = " + std::to_string(offsets_[k + 1]) + " < offset[" + std::to_string(k) +
                    "] = " + std::to_string(offsets_[k]));
  const hsize_t rows = static_cast<hsize_t>(offsets_.back());
  auto open = [&](const char* name, const std::vector<hsize_t>& inner) {
    h5::Dataset ds = h5::open_dataset(f, std::string("/contacts/") + name);
    expect_shape(ds, at + name, rows, inner);
    return ds;
  };
  c_.i = open("i", {});
  c_.j = open("j", {});
  c_.force = open("force", {3});
  c_.branch = open("branch", {3});
  c_.overlap = open("overlap", {});
  h5::Dataset cstep = h5::open_dataset(f, "/contacts/step");
  expect_shape(cstep, at + "step", frames_, {});
  expect_shape(h5::open_dataset(f, "/contacts/time"), at + "time", frames_, {});
  std::vector<std::int64_t> a(frames_), b(frames_);
  h5::read_rows(cstep, 0, frames_, a.data());
  h5::read_rows(p_.step, 0, frames_, b.data());
  for (std::size_t k = 0; k < frames_; ++k)
    if (a[k] != b[k])
      throw IoError(at + "step: expected the steps of " + kAll + "position/step, frame " + std::to_string(k) +
                    " has " + std::to_string(a[k]) + " instead of " + std::to_string(b[k]));
}

Snapshot H5mdReader::read(std::size_t k) const {
  if (k >= frames_)
    throw IoError(path_ + ":" + kAll + "position/step: frame " + std::to_string(k) + " requested, the file has " +
                  std::to_string(frames_));
  const std::size_t n = n_;
  Snapshot s;
  h5::read_rows(p_.step, k, 1, &s.step);
  h5::read_rows(p_.time, k, 1, &s.time);
  s.dimension = dimension_;
  s.position = read_vec3(p_.position, k, n);
  s.velocity = read_vec3(p_.velocity, k, n);
  s.omega = read_vec3(p_.omega, k, n);
  if (p_.fluid_force) s.fluid_force = read_vec3(p_.fluid_force, k, n);
  if (p_.fluid_u) {
    s.fluid.z = fluid_z_;
    s.fluid.top_stress = fluid_top_stress_;
    s.fluid.u.resize(fluid_z_.size());
    s.fluid.stress.resize(fluid_z_.size() - 1);
    h5::read_rows(p_.fluid_u, k, 1, s.fluid.u.data());
    h5::read_rows(p_.fluid_stress, k, 1, s.fluid.stress.data());
  }
  if (p_.stress_tensor) {
    StressProfile& cs = s.contact_stress;
    cs.lo = stress_lo_;
    cs.bin = stress_bin_;
    std::vector<double> rows(9 * stress_bins_);
    h5::read_rows(p_.stress_tensor, k, 1, rows.data());
    cs.value.resize(stress_bins_);
    for (std::size_t b = 0; b < stress_bins_; ++b)
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) cs.value[b](r, c) = rows[9 * b + 3 * r + c];
    h5::read_rows(p_.stress_samples, k, 1, &cs.samples);
    h5::read_rows(p_.stress_outside, k, 1, &cs.outside);
    if (cs.samples < 0)
      throw IoError(path_ + ":/observables/contact_stress/samples/value: frame " + std::to_string(k) +
                    " has a negative sample count");
  }
  s.radius.assign(n, 0.0);
  s.mass.assign(n, 0.0);
  if (p_.radius) h5::read_rows(p_.radius, k, 1, s.radius.data());
  if (p_.mass) h5::read_rows(p_.mass, k, 1, s.mass.data());
  s.id.resize(n);
  for (std::size_t q = 0; q < n; ++q) s.id[q] = static_cast<std::int64_t>(q);
  if (p_.id) h5::read_rows(p_.id, k, 1, s.id.data());
  std::vector<std::int64_t> fixed(n, 0);
  if (p_.fixed) h5::read_rows(p_.fixed, k, 1, fixed.data());
  s.fixed.resize(n);
  for (std::size_t q = 0; q < n; ++q) {
    if (fixed[q] < 0 || fixed[q] > 255)
      throw IoError(path_ + ":" + kAll + "fixed/value: expected 0 or 1, found " + std::to_string(fixed[q]));
    s.fixed[q] = static_cast<std::uint8_t>(fixed[q]);
  }
  h5::read_rows(p_.edges, k, 1, s.box.length.data());
  if (p_.offset) h5::read_rows(p_.offset, k, 1, s.box.lo.data());
  if (p_.le_offset) h5::read_rows(p_.le_offset, k, 1, &s.box.le_offset);
  if (p_.le_velocity) h5::read_rows(p_.le_velocity, k, 1, &s.box.le_velocity);
  for (int a = 0; a < 3; ++a) s.box.periodic[a] = periodic_[a];

  if (c_.offset) {
    const std::size_t first = static_cast<std::size_t>(offsets_[k]);
    const std::size_t c = static_cast<std::size_t>(offsets_[k + 1]) - first;
    std::vector<std::int64_t> i(c), j(c);
    std::vector<double> force(3 * c), branch(3 * c), overlap(c);
    h5::read_rows(c_.i, first, c, i.data());
    h5::read_rows(c_.j, first, c, j.data());
    h5::read_rows(c_.force, first, c, force.data());
    h5::read_rows(c_.branch, first, c, branch.data());
    h5::read_rows(c_.overlap, first, c, overlap.data());
    s.contacts.resize(c);
    for (std::size_t q = 0; q < c; ++q) {
      SnapshotContact& ct = s.contacts[q];
      ct.i = i[q];
      ct.j = j[q];
      ct.force = Vec3(force[3 * q], force[3 * q + 1], force[3 * q + 2]);
      ct.branch = Vec3(branch[3 * q], branch[3 * q + 1], branch[3 * q + 2]);
      ct.overlap = overlap[q];
    }
  }
  return s;
}

std::string H5mdReader::scene_text() const {
  if (!h5::exists(file_.id(), "/parameters/scene")) return {};
  return h5::read_string_dataset(file_.id(), "/parameters/scene");
}

std::vector<double> H5mdReader::times() const {
  std::vector<double> t(frames_);
  h5::read_rows(p_.time, 0, frames_, t.data());
  return t;
}

std::map<std::string, std::string> H5mdReader::provenance() const {
  std::map<std::string, std::string> out;
  if (!h5::exists(file_.id(), "/parameters/provenance")) return out;
  h5::Group g = h5::open_group(file_.id(), "/parameters/provenance");
  for (const std::string& name : h5::attribute_names(g.id())) {
    const std::vector<std::string> v = h5::read_string_attribute(g.id(), name);
    out[name] = v.empty() ? std::string() : v.front();
  }
  return out;
}

std::vector<Snapshot> read_h5md(const std::string& path) {
  H5mdReader reader(path);
  std::vector<Snapshot> out;
  out.reserve(reader.frames());
  for (std::size_t k = 0; k < reader.frames(); ++k) out.push_back(reader.read(k));
  return out;
}

}  // namespace demcheck
