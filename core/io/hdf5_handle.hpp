// SPDX-License-Identifier: MIT
// A small RAII layer over the HDF5 C API: move-only handles that close their identifier when
// destroyed, and the handful of typed operations the H5MD writer and reader need (extensible
// chunked datasets, row appends and reads, attributes, string datasets, hard links).
// Every failure throws demcheck::IoError whose message reads "<file>:<object path>: <what>",
// followed by the innermost HDF5 error description when the library gave one.
#pragma once
#include <hdf5.h>

#include <cstdint>
#include <string>
#include <vector>

#include "core/io/io_error.hpp"

namespace demcheck::h5 {

// Owns one HDF5 identifier; Close is the matching H5?close function.
template <herr_t (*Close)(hid_t)>
class Handle {
 public:
  Handle() = default;
  explicit Handle(hid_t id) : id_(id) {}
  ~Handle() { reset(); }
  Handle(Handle&& other) noexcept : id_(other.release()) {}
  Handle& operator=(Handle&& other) noexcept {
    if (this != &other) {
      reset();
      id_ = other.release();
    }
    return *this;
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;

  hid_t id() const { return id_; }
  explicit operator bool() const { return id_ >= 0; }
  hid_t release() {
    const hid_t id = id_;
    id_ = H5I_INVALID_HID;
    return id;
  }
  void reset() {
    if (id_ >= 0) Close(id_);
    id_ = H5I_INVALID_HID;
  }

 private:
  hid_t id_ = H5I_INVALID_HID;
};

using File = Handle<H5Fclose>;
using Group = Handle<H5Gclose>;
using Dataset = Handle<H5Dclose>;
using Dataspace = Handle<H5Sclose>;
using Attribute = Handle<H5Aclose>;
using PropList = Handle<H5Pclose>;
using Datatype = Handle<H5Tclose>;

enum class Type { Float64, Int64 };

// "<file>:<path of loc>[/name]" for error messages; never throws.
std::string where(hid_t loc, const std::string& name = "");
// Throws IoError("<at>: <what>"), appending the innermost HDF5 error description and clearing the
// HDF5 error stack.
[[noreturn]] void fail(const std::string& at, const std::string& what);

// Files. create_file truncates; both use the H5F_LIBVER_V18..LATEST format bounds and switch
// HDF5's automatic error printing off (the message goes into the IoError instead).
File create_file(const std::string& path);
File open_file(const std::string& path, bool writable = false);
void flush(const File& file);

// Groups and objects. `path` may be relative to loc and contain several components.
Group create_group(hid_t loc, const std::string& name);
Group open_group(hid_t loc, const std::string& path);
bool exists(hid_t loc, const std::string& path);
Dataset open_dataset(hid_t loc, const std::string& path);
void hard_link(hid_t src_loc, const std::string& src_path, hid_t dst_loc, const std::string& dst_name);

// Extensible chunked datasets of shape [rows][inner...] with rows unlimited (starting at 0).
// The chunk holds whole rows: about 64 KiB worth, at least one row and at most 1024. `compress`:
// shuffled and deflated (level 1), one row a chunk and `compress` entries of the first inner axis,
// for rows whose tail is zeros (a profile above its flow): append_row_prefix writes the rest,
// and the chunks it leaves out are neither stored nor compressed (they read back as 0).
Dataset create_extensible(hid_t loc, const std::string& name, Type type,
                          const std::vector<hsize_t>& inner = {}, hsize_t compress = 0);
// Appends `rows` rows of product(inner) values each, stored contiguously in `data`.
void append_rows(const Dataset& ds, const double* data, hsize_t rows);
void append_rows(const Dataset& ds, const std::int64_t* data, hsize_t rows);
// Appends one row of which only the first `prefix` entries of the first inner axis are written
// (`data` holds those, contiguously); the rest reads back as 0.
void append_row_prefix(const Dataset& ds, const double* data, hsize_t prefix);
// Reads rows [first, first + rows) into `out` (room for rows * product(inner) values).
void read_rows(const Dataset& ds, hsize_t first, hsize_t rows, double* out);
void read_rows(const Dataset& ds, hsize_t first, hsize_t rows, std::int64_t* out);
std::vector<hsize_t> shape(const Dataset& ds);

// Attributes (created or replaced). Strings are variable-length UTF-8, as h5py writes them.
void write_attribute(hid_t obj, const std::string& name, const std::string& value);
void write_attribute(hid_t obj, const std::string& name, const char* value);
void write_attribute(hid_t obj, const std::string& name, const std::vector<std::string>& values);
void write_attribute(hid_t obj, const std::string& name, int value);
void write_attribute(hid_t obj, const std::string& name, double value);
void write_attribute(hid_t obj, const std::string& name, const std::vector<int>& values);
bool has_attribute(hid_t obj, const std::string& name);
// Readers accept fixed-length and variable-length strings; numeric ones convert to the asked type.
std::vector<std::string> read_string_attribute(hid_t obj, const std::string& name);
std::vector<int> read_int_attribute(hid_t obj, const std::string& name);
std::vector<std::string> attribute_names(hid_t obj);

// A scalar variable-length UTF-8 string dataset, and its reader (also accepts fixed-length).
void write_string_dataset(hid_t loc, const std::string& name, const std::string& text);
std::string read_string_dataset(hid_t loc, const std::string& path);

// A fixed-shape float64 dataset written whole (row-major `data`), and its reader (any numeric
// stored type converts to double; `dims` receives the shape).
void write_array(hid_t loc, const std::string& name, const std::vector<hsize_t>& dims, const double* data);
// Stored as 32-bit integers; read_array reads them back as doubles (exact).
void write_array(hid_t loc, const std::string& name, const std::vector<hsize_t>& dims, const std::int32_t* data);
std::vector<double> read_array(hid_t loc, const std::string& path, std::vector<hsize_t>* dims = nullptr);

}  // namespace demcheck::h5
