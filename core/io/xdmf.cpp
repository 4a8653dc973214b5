// SPDX-License-Identifier: MIT
#include "core/io/xdmf.hpp"

#include <fmt/format.h>

#include <cstdio>
#include <filesystem>
#include <vector>

#include "core/io/hdf5_handle.hpp"

namespace demcheck {
namespace {

const std::string kAll = "/particles/all/";

std::string xml_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

struct Field {
  std::string name;  // element name under /particles/all
  bool vector;       // value[T][N][3] (Vector) or value[T][N] (Scalar)
};

// A DataItem selecting frame k of `dataset`, whose full shape is [rows][n](*[3]).
void hyperslab(std::string& xml, const std::string& h5_ref, const std::string& dataset, std::size_t k,
               hsize_t rows, hsize_t n, bool vector, const char* indent) {
  if (vector) {
    fmt::format_to(std::back_inserter(xml),
                   "{0}<DataItem ItemType=\"HyperSlab\" Type=\"HyperSlab\" Dimensions=\"{2} 3\">\n"
                   "{0}  <DataItem Dimensions=\"3 3\" Format=\"XML\">{1} 0 0 1 1 1 1 {2} 3</DataItem>\n"
                   "{0}  <DataItem Dimensions=\"{3} {2} 3\" NumberType=\"Float\" Precision=\"8\" "
                   "Format=\"HDF\">{4}:{5}</DataItem>\n{0}</DataItem>\n",
                   indent, k, n, rows, h5_ref, dataset);
  } else {
    fmt::format_to(std::back_inserter(xml),
                   "{0}<DataItem ItemType=\"HyperSlab\" Type=\"HyperSlab\" Dimensions=\"{2}\">\n"
                   "{0}  <DataItem Dimensions=\"3 2\" Format=\"XML\">{1} 0 1 1 1 {2}</DataItem>\n"
                   "{0}  <DataItem Dimensions=\"{3} {2}\" NumberType=\"Float\" Precision=\"8\" "
                   "Format=\"HDF\">{4}:{5}</DataItem>\n{0}</DataItem>\n",
                   indent, k, n, rows, h5_ref, dataset);
  }
}

void write_atomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (f == nullptr) throw IoError(tmp + ": cannot open for writing");
  const bool written = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  const bool closed = std::fclose(f) == 0;
  if (!written || !closed) {
    std::remove(tmp.c_str());
    throw IoError(tmp + ": cannot write the XDMF sidecar");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw IoError(path + ": cannot rename " + tmp + " into place");
  }
}

}  // namespace

void write_xdmf_sidecar(const std::string& h5_path, const std::string& xmf_path) {
  namespace fs = std::filesystem;
  h5::File file = h5::open_file(h5_path);
  const hid_t f = file.id();

  h5::Dataset step = h5::open_dataset(f, kAll + "position/step");
  h5::Dataset time = h5::open_dataset(f, kAll + "position/time");
  h5::Dataset pos = h5::open_dataset(f, kAll + "position/value");
  const std::vector<hsize_t> sd = h5::shape(step), pd = h5::shape(pos);
  if (sd.size() != 1) throw IoError(h5::where(step.id()) + ": expected shape [variable]");
  if (pd.size() != 3 || pd[2] != 3 || pd[0] < sd[0])
    throw IoError(h5::where(pos.id()) + ": expected shape [>=" + std::to_string(sd[0]) + "][N][3]");
  const std::size_t frames = sd[0];
  const hsize_t rows = pd[0], n = pd[1];
  std::vector<double> times(frames);
  h5::read_rows(time, 0, frames, times.data());

  // Attributes: those elements present with the expected shape.
  std::vector<Field> fields;
  std::vector<hsize_t> field_rows;
  for (const Field& fl : {Field{"radius", false}, Field{"velocity", true}, Field{"omega", true}}) {
    const std::string path = kAll + fl.name + "/value";
    if (!h5::exists(f, path)) continue;
    const std::vector<hsize_t> d = h5::shape(h5::open_dataset(f, path));
    const bool ok = d.size() == (fl.vector ? 3u : 2u) && d[0] >= frames && d[1] == n && (!fl.vector || d[2] == 3);
    if (!ok) throw IoError(h5_path + ":" + path + ": expected shape [>=" + std::to_string(frames) + "][" +
                           std::to_string(n) + "]" + (fl.vector ? "[3]" : ""));
    fields.push_back(fl);
    field_rows.push_back(d[0]);
  }

  const fs::path xdir = fs::absolute(fs::path(xmf_path)).lexically_normal().parent_path();
  fs::path rel = fs::absolute(fs::path(h5_path)).lexically_normal().lexically_relative(xdir);
  if (rel.empty()) rel = fs::absolute(fs::path(h5_path));
  const std::string ref = xml_escape(rel.generic_string());

  std::string xml;
  xml += "<?xml version=\"1.0\" ?>\n<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n";
  xml += "<Xdmf Version=\"3.0\" xmlns:xi=\"http://www.w3.org/2001/XInclude\">\n  <Domain>\n";
  fmt::format_to(std::back_inserter(xml),
                 "    <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n"
                 "      <!-- {} frames of {} particles from {} -->\n",
                 frames, n, ref);
  for (std::size_t k = 0; k < frames; ++k) {
    fmt::format_to(std::back_inserter(xml),
                   "      <Grid Name=\"frame_{}\" GridType=\"Uniform\">\n"
                   "        <Time Value=\"{:.17g}\"/>\n"
                   "        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"{}\" NodesPerElement=\"1\"/>\n"
                   "        <Geometry GeometryType=\"XYZ\">\n",
                   k, times[k], n);
    hyperslab(xml, ref, kAll + "position/value", k, rows, n, true, "          ");
    xml += "        </Geometry>\n";
    for (std::size_t a = 0; a < fields.size(); ++a) {
      fmt::format_to(std::back_inserter(xml), "        <Attribute Name=\"{}\" AttributeType=\"{}\" Center=\"Node\">\n",
                     fields[a].name, fields[a].vector ? "Vector" : "Scalar");
      hyperslab(xml, ref, kAll + fields[a].name + "/value", k, field_rows[a], n, fields[a].vector, "          ");
      xml += "        </Attribute>\n";
    }
    xml += "      </Grid>\n";
  }
  xml += "    </Grid>\n  </Domain>\n</Xdmf>\n";
  write_atomically(xmf_path, xml);
}

}  // namespace demcheck
