// SPDX-License-Identifier: MIT
#include "core/io/hdf5_handle.hpp"

#include <algorithm>
#include <functional>

namespace demcheck::h5 {
namespace {

constexpr hsize_t kChunkBytes = 64 * 1024;
constexpr hsize_t kMaxChunkRows = 1024;
constexpr hsize_t kFrameChunkBytes = 1024 * 1024;

void quiet() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }

herr_t innermost(unsigned n, const H5E_error2_t* err, void* out) {
  if (n == 0 && err->desc != nullptr) *static_cast<std::string*>(out) = err->desc;
  return 0;
}

std::string get_name(hid_t id, ssize_t (*getter)(hid_t, char*, size_t)) {
  const ssize_t n = getter(id, nullptr, 0);
  if (n <= 0) return {};
  std::string s(static_cast<std::size_t>(n) + 1, '\0');
  getter(id, s.data(), s.size());
  s.resize(static_cast<std::size_t>(n));
  return s;
}

hid_t native(Type type) { return type == Type::Float64 ? H5T_NATIVE_DOUBLE : H5T_NATIVE_INT64; }

PropList track_times_off(hid_t cls) {
  PropList p(H5Pcreate(cls));
  if (p) H5Pset_obj_track_times(p.id(), false);  // no timestamps: same inputs, same bytes
  return p;
}

Datatype vlen_string() {
  Datatype t(H5Tcopy(H5T_C_S1));
  H5Tset_size(t.id(), H5T_VARIABLE);
  H5Tset_cset(t.id(), H5T_CSET_UTF8);
  return t;
}

// Reads n strings through `read(memtype, buffer)`, whatever the file's string flavour.
std::vector<std::string> read_strings(hid_t ftype, hid_t space, std::size_t n, const std::string& at,
                                      const std::function<herr_t(hid_t, void*)>& read) {
  if (H5Tget_class(ftype) != H5T_STRING) fail(at, "expected a string");
  std::vector<std::string> out;
  if (H5Tis_variable_str(ftype) > 0) {
    Datatype mt(H5Tcopy(H5T_C_S1));
    H5Tset_size(mt.id(), H5T_VARIABLE);
    H5Tset_cset(mt.id(), H5Tget_cset(ftype));
    std::vector<char*> buf(n, nullptr);
    if (read(mt.id(), buf.data()) < 0) fail(at, "cannot read strings");
    for (char* s : buf) out.emplace_back(s != nullptr ? s : "");
    H5Dvlen_reclaim(mt.id(), space, H5P_DEFAULT, buf.data());  // Debian 1.10.8 declares H5Treclaim but does not export it
    return out;
  }
  const std::size_t size = H5Tget_size(ftype);
  Datatype mt(H5Tcopy(ftype));
  std::vector<char> buf(n * size + 1, '\0');
  if (read(mt.id(), buf.data()) < 0) fail(at, "cannot read strings");
  for (std::size_t k = 0; k < n; ++k) {
    std::string s(buf.data() + k * size, size);
    s.erase(std::find(s.begin(), s.end(), '\0'), s.end());
    if (H5Tget_strpad(ftype) == H5T_STR_SPACEPAD) s.erase(s.find_last_not_of(' ') + 1);
    out.push_back(std::move(s));
  }
  return out;
}

Attribute replace_attribute(hid_t obj, const std::string& name, hid_t type, hid_t space) {
  if (H5Aexists(obj, name.c_str()) > 0 && H5Adelete(obj, name.c_str()) < 0)
    fail(where(obj) + "@" + name, "cannot replace attribute");
  Attribute a(H5Acreate2(obj, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT));
  if (!a) fail(where(obj) + "@" + name, "cannot create attribute");
  return a;
}

void write_numeric_attribute(hid_t obj, const std::string& name, hid_t file_type, hid_t mem_type,
                             const void* data, hsize_t n, bool scalar) {
  Dataspace space(scalar ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &n, nullptr));
  Attribute a = replace_attribute(obj, name, file_type, space.id());
  if (H5Awrite(a.id(), mem_type, data) < 0) fail(where(obj) + "@" + name, "cannot write attribute");
}

// Extends `ds` by count[0] rows and writes the slab `count` (rows first, then the inner axes from
// their start) from `data` into them; a slab with a zero extent only extends.
void append_slab(const Dataset& ds, hid_t memtype, const void* data, const std::vector<hsize_t>& count) {
  std::vector<hsize_t> dims = shape(ds);
  std::vector<hsize_t> start(dims.size(), 0);
  start[0] = dims[0];
  dims[0] += count[0];
  if (H5Dset_extent(ds.id(), dims.data()) < 0) fail(where(ds.id()), "cannot extend dataset");
  for (hsize_t c : count)
    if (c == 0) return;
  Dataspace fspace(H5Dget_space(ds.id()));
  Dataspace mspace(H5Screate_simple(static_cast<int>(count.size()), count.data(), nullptr));
  if (!fspace || !mspace ||
      H5Sselect_hyperslab(fspace.id(), H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr) < 0 ||
      H5Dwrite(ds.id(), memtype, mspace.id(), fspace.id(), H5P_DEFAULT, data) < 0)
    fail(where(ds.id()), "cannot append " + std::to_string(count[0]) + " rows");
}

void append_raw(const Dataset& ds, hid_t memtype, const void* data, hsize_t rows) {
  std::vector<hsize_t> count = shape(ds);
  count[0] = rows;
  append_slab(ds, memtype, data, count);
}

void read_raw(const Dataset& ds, hid_t memtype, hsize_t first, hsize_t rows, void* out) {
  std::vector<hsize_t> dims = shape(ds);
  if (dims.empty() || first + rows > dims[0])
    fail(where(ds.id()), "expected at least " + std::to_string(first + rows) + " rows, found " +
                             (dims.empty() ? std::string("a scalar") : std::to_string(dims[0])));
  if (rows == 0) return;
  std::vector<hsize_t> start(dims.size(), 0), count = dims;
  start[0] = first;
  count[0] = rows;
  Dataspace fspace(H5Dget_space(ds.id()));
  Dataspace mspace(H5Screate_simple(static_cast<int>(count.size()), count.data(), nullptr));
  if (!fspace || !mspace ||
      H5Sselect_hyperslab(fspace.id(), H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr) < 0 ||
      H5Dread(ds.id(), memtype, mspace.id(), fspace.id(), H5P_DEFAULT, out) < 0)
    fail(where(ds.id()), "cannot read rows [" + std::to_string(first) + ", " + std::to_string(first + rows) + ")");
}

}  // namespace

std::string where(hid_t loc, const std::string& name) {
  // Every API call clears the error stack, so keep the caller's error for fail() to report.
  const hid_t saved = H5Eget_current_stack();
  std::string file = get_name(loc, H5Fget_name);
  std::string path = get_name(loc, H5Iget_name);
  if (saved >= 0) H5Eset_current_stack(saved);
  if (!name.empty() && name[0] == '/') path = name;
  else if (!name.empty()) path += (path.empty() || path.back() != '/' ? "/" : "") + name;
  return file + ":" + path;
}

void fail(const std::string& at, const std::string& what) {
  std::string detail;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, innermost, &detail);
  H5Eclear2(H5E_DEFAULT);
  throw IoError(at + ": " + what + (detail.empty() ? "" : " (HDF5: " + detail + ")"));
}

File create_file(const std::string& path) {
  quiet();
  PropList fapl(H5Pcreate(H5P_FILE_ACCESS));
  if (!fapl || H5Pset_libver_bounds(fapl.id(), H5F_LIBVER_V18, H5F_LIBVER_LATEST) < 0)
    fail(path + ":/", "cannot set the file format bounds");
  File f(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.id()));
  if (!f) fail(path + ":/", "cannot create HDF5 file");
  return f;
}

File open_file(const std::string& path, bool writable) {
  quiet();
  PropList fapl(H5Pcreate(H5P_FILE_ACCESS));
  if (!fapl || H5Pset_libver_bounds(fapl.id(), H5F_LIBVER_V18, H5F_LIBVER_LATEST) < 0)
    fail(path + ":/", "cannot set the file format bounds");
  File f(H5Fopen(path.c_str(), writable ? H5F_ACC_RDWR : H5F_ACC_RDONLY, fapl.id()));
  if (!f) fail(path + ":/", "cannot open as an HDF5 file");
  return f;
}

void flush(const File& file) {
  if (H5Fflush(file.id(), H5F_SCOPE_GLOBAL) < 0) fail(where(file.id()), "cannot flush file");
}

Group create_group(hid_t loc, const std::string& name) {
  PropList gcpl = track_times_off(H5P_GROUP_CREATE);
  Group g(H5Gcreate2(loc, name.c_str(), H5P_DEFAULT, gcpl.id(), H5P_DEFAULT));
  if (!g) fail(where(loc, name), "cannot create group");
  return g;
}

Group open_group(hid_t loc, const std::string& path) {
  if (!exists(loc, path)) fail(where(loc, path), "expected a group, found nothing");
  Group g(H5Gopen2(loc, path.c_str(), H5P_DEFAULT));
  if (!g) fail(where(loc, path), "expected a group");
  return g;
}

bool exists(hid_t loc, const std::string& path) {
  std::size_t pos = path.empty() || path[0] != '/' ? 0 : 1;
  while (pos <= path.size()) {
    std::size_t next = path.find('/', pos);
    if (next == std::string::npos) next = path.size();
    if (next > pos && H5Lexists(loc, path.substr(0, next).c_str(), H5P_DEFAULT) <= 0) {
      H5Eclear2(H5E_DEFAULT);
      return false;
    }
    pos = next + 1;
  }
  return true;
}

Dataset open_dataset(hid_t loc, const std::string& path) {
  if (!exists(loc, path)) fail(where(loc, path), "expected a dataset, found nothing");
  Dataset d(H5Dopen2(loc, path.c_str(), H5P_DEFAULT));
  if (!d) fail(where(loc, path), "expected a dataset");
  return d;
}

void hard_link(hid_t src_loc, const std::string& src_path, hid_t dst_loc, const std::string& dst_name) {
  if (H5Lcreate_hard(src_loc, src_path.c_str(), dst_loc, dst_name.c_str(), H5P_DEFAULT, H5P_DEFAULT) < 0)
    fail(where(dst_loc, dst_name), "cannot hard-link to " + where(src_loc, src_path));
}

Dataset create_extensible(hid_t loc, const std::string& name, Type type, const std::vector<hsize_t>& inner,
                          hsize_t compress) {
  std::vector<hsize_t> dims{0}, maxdims{H5S_UNLIMITED}, chunk{1};
  hsize_t row_bytes = 8;
  for (hsize_t d : inner) {
    dims.push_back(d);
    maxdims.push_back(d);
    chunk.push_back(std::max<hsize_t>(d, 1));
    row_bytes *= std::max<hsize_t>(d, 1);
  }
  chunk[0] = std::clamp<hsize_t>(kChunkBytes / row_bytes, 1, kMaxChunkRows);
  // A row (a frame of a per-particle element) larger than kFrameChunkBytes is split along its
  // first inner axis, the particles: the filter pipeline and the chunk cache each hold one chunk,
  // and a whole-frame chunk of 1e6 positions made them 48 MB of the run's peak.
  if (!inner.empty() && row_bytes > kFrameChunkBytes) {
    const hsize_t per_particle = row_bytes / chunk[1];
    chunk[1] = std::max<hsize_t>(1, kFrameChunkBytes / per_particle);
  }
  if (compress > 0 && !inner.empty()) {
    chunk[0] = 1;
    chunk[1] = std::min<hsize_t>(compress, std::max<hsize_t>(inner[0], 1));
  }
  Dataspace space(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), maxdims.data()));
  PropList dcpl = track_times_off(H5P_DATASET_CREATE);
  // Fletcher-32 checksums per chunk: a damaged chunk is an error on reading, not silent garbage.
  if (!space || !dcpl || H5Pset_chunk(dcpl.id(), static_cast<int>(chunk.size()), chunk.data()) < 0 ||
      (compress > 0 && (H5Pset_shuffle(dcpl.id()) < 0 || H5Pset_deflate(dcpl.id(), 1) < 0)) ||
      H5Pset_fletcher32(dcpl.id()) < 0)
    fail(where(loc, name), "cannot set up chunked dataset");
  const hid_t ftype = type == Type::Float64 ? H5T_IEEE_F64LE : H5T_STD_I64LE;
  Dataset d(H5Dcreate2(loc, name.c_str(), ftype, space.id(), H5P_DEFAULT, dcpl.id(), H5P_DEFAULT));
  if (!d) fail(where(loc, name), "cannot create dataset");
  return d;
}

void append_rows(const Dataset& ds, const double* data, hsize_t rows) {
  append_raw(ds, native(Type::Float64), data, rows);
}
void append_row_prefix(const Dataset& ds, const double* data, hsize_t prefix) {
  std::vector<hsize_t> count = shape(ds);
  if (count.size() < 2 || prefix > count[1]) fail(where(ds.id()), "a row prefix longer than the row");
  count[0] = 1;
  count[1] = prefix;
  append_slab(ds, native(Type::Float64), data, count);
}
void append_rows(const Dataset& ds, const std::int64_t* data, hsize_t rows) {
  append_raw(ds, native(Type::Int64), data, rows);
}
void read_rows(const Dataset& ds, hsize_t first, hsize_t rows, double* out) {
  read_raw(ds, native(Type::Float64), first, rows, out);
}
void read_rows(const Dataset& ds, hsize_t first, hsize_t rows, std::int64_t* out) {
  read_raw(ds, native(Type::Int64), first, rows, out);
}

std::vector<hsize_t> shape(const Dataset& ds) {
  Dataspace space(H5Dget_space(ds.id()));
  const int rank = space ? H5Sget_simple_extent_ndims(space.id()) : -1;
  if (rank < 0) fail(where(ds.id()), "cannot read the dataset shape");
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  H5Sget_simple_extent_dims(space.id(), dims.data(), nullptr);
  return dims;
}

void write_attribute(hid_t obj, const std::string& name, const std::string& value) {
  Datatype t = vlen_string();
  Dataspace space(H5Screate(H5S_SCALAR));
  Attribute a = replace_attribute(obj, name, t.id(), space.id());
  const char* p = value.c_str();
  if (H5Awrite(a.id(), t.id(), &p) < 0) fail(where(obj) + "@" + name, "cannot write attribute");
}
void write_attribute(hid_t obj, const std::string& name, const char* value) {
  write_attribute(obj, name, std::string(value));
}
void write_attribute(hid_t obj, const std::string& name, const std::vector<std::string>& values) {
  Datatype t = vlen_string();
  const hsize_t n = values.size();
  Dataspace space(H5Screate_simple(1, &n, nullptr));
  Attribute a = replace_attribute(obj, name, t.id(), space.id());
  std::vector<const char*> p;
  for (const auto& v : values) p.push_back(v.c_str());
  if (H5Awrite(a.id(), t.id(), p.data()) < 0) fail(where(obj) + "@" + name, "cannot write attribute");
}
void write_attribute(hid_t obj, const std::string& name, int value) {
  write_numeric_attribute(obj, name, H5T_STD_I32LE, H5T_NATIVE_INT, &value, 1, true);
}
void write_attribute(hid_t obj, const std::string& name, double value) {
  write_numeric_attribute(obj, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &value, 1, true);
}
void write_attribute(hid_t obj, const std::string& name, const std::vector<int>& values) {
  write_numeric_attribute(obj, name, H5T_STD_I32LE, H5T_NATIVE_INT, values.data(), values.size(), false);
}

bool has_attribute(hid_t obj, const std::string& name) { return H5Aexists(obj, name.c_str()) > 0; }

std::vector<std::string> read_string_attribute(hid_t obj, const std::string& name) {
  const std::string at = where(obj) + "@" + name;
  if (!has_attribute(obj, name)) fail(at, "expected a string attribute, found nothing");
  Attribute a(H5Aopen(obj, name.c_str(), H5P_DEFAULT));
  Datatype ftype(H5Aget_type(a.id()));
  Dataspace space(H5Aget_space(a.id()));
  const hssize_t n = H5Sget_simple_extent_npoints(space.id());
  if (!a || !ftype || n < 0) fail(at, "cannot open attribute");
  return read_strings(ftype.id(), space.id(), static_cast<std::size_t>(n), at,
                      [&](hid_t mt, void* buf) { return H5Aread(a.id(), mt, buf); });
}

std::vector<int> read_int_attribute(hid_t obj, const std::string& name) {
  const std::string at = where(obj) + "@" + name;
  if (!has_attribute(obj, name)) fail(at, "expected an integer attribute, found nothing");
  Attribute a(H5Aopen(obj, name.c_str(), H5P_DEFAULT));
  Datatype ftype(H5Aget_type(a.id()));
  Dataspace space(H5Aget_space(a.id()));
  const hssize_t n = H5Sget_simple_extent_npoints(space.id());
  if (!a || !ftype || n < 0 || H5Tget_class(ftype.id()) != H5T_INTEGER) fail(at, "expected an integer attribute");
  std::vector<int> out(static_cast<std::size_t>(n));
  if (H5Aread(a.id(), H5T_NATIVE_INT, out.data()) < 0) fail(at, "cannot read attribute");
  return out;
}

std::vector<std::string> attribute_names(hid_t obj) {
  std::vector<std::string> names;
  auto collect = [](hid_t, const char* name, const H5A_info_t*, void* out) -> herr_t {
    static_cast<std::vector<std::string>*>(out)->emplace_back(name);
    return 0;
  };
  hsize_t idx = 0;
  if (H5Aiterate2(obj, H5_INDEX_NAME, H5_ITER_INC, &idx, collect, &names) < 0)
    fail(where(obj), "cannot list attributes");
  return names;
}

void write_string_dataset(hid_t loc, const std::string& name, const std::string& text) {
  Datatype t = vlen_string();
  Dataspace space(H5Screate(H5S_SCALAR));
  PropList dcpl = track_times_off(H5P_DATASET_CREATE);
  Dataset d(H5Dcreate2(loc, name.c_str(), t.id(), space.id(), H5P_DEFAULT, dcpl.id(), H5P_DEFAULT));
  const char* p = text.c_str();
  if (!d || H5Dwrite(d.id(), t.id(), H5S_ALL, H5S_ALL, H5P_DEFAULT, &p) < 0)
    fail(where(loc, name), "cannot write string dataset");
}

std::string read_string_dataset(hid_t loc, const std::string& path) {
  Dataset d = open_dataset(loc, path);
  Datatype ftype(H5Dget_type(d.id()));
  Dataspace space(H5Dget_space(d.id()));
  if (!ftype || !space || H5Sget_simple_extent_npoints(space.id()) != 1)
    fail(where(loc, path), "expected a single string");
  auto s = read_strings(ftype.id(), space.id(), 1, where(loc, path),
                        [&](hid_t mt, void* buf) { return H5Dread(d.id(), mt, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf); });
  return s.front();
}

namespace {
void write_typed(hid_t loc, const std::string& name, const std::vector<hsize_t>& dims, hid_t file_type,
                 hid_t memory_type, const void* data) {
  Dataspace space(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr));
  PropList dcpl = track_times_off(H5P_DATASET_CREATE);
  Dataset d(H5Dcreate2(loc, name.c_str(), file_type, space.id(), H5P_DEFAULT, dcpl.id(), H5P_DEFAULT));
  hsize_t count = 1;
  for (hsize_t e : dims) count *= e;
  if (!d || (count > 0 && H5Dwrite(d.id(), memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0))
    fail(where(loc, name), "cannot write dataset");
}
}  // namespace

void write_array(hid_t loc, const std::string& name, const std::vector<hsize_t>& dims, const double* data) {
  write_typed(loc, name, dims, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, data);
}

void write_array(hid_t loc, const std::string& name, const std::vector<hsize_t>& dims, const std::int32_t* data) {
  write_typed(loc, name, dims, H5T_STD_I32LE, H5T_NATIVE_INT32, data);
}

std::vector<double> read_array(hid_t loc, const std::string& path, std::vector<hsize_t>* dims) {
  Dataset d = open_dataset(loc, path);
  Dataspace space(H5Dget_space(d.id()));
  const int rank = space ? H5Sget_simple_extent_ndims(space.id()) : -1;
  if (rank < 0) fail(where(loc, path), "cannot read the shape");
  std::vector<hsize_t> shape(static_cast<std::size_t>(rank));
  H5Sget_simple_extent_dims(space.id(), shape.data(), nullptr);
  std::vector<double> out(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space.id())));
  if (!out.empty() && H5Dread(d.id(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) < 0)
    fail(where(loc, path), "cannot read dataset as float64");
  if (dims) *dims = shape;
  return out;
}

}  // namespace demcheck::h5
