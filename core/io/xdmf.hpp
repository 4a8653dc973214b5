// SPDX-License-Identifier: MIT
// XDMF sidecar for an H5MD trajectory, so that ParaView (and VisIt) open it: a temporal collection
// with one Polyvertex grid per frame whose geometry and attributes are HyperSlabs of the H5MD
// value datasets (nothing is copied out of the .h5 file).
#pragma once
#include <string>

#include "core/io/io_error.hpp"

namespace demcheck {

// Reads the frame count, particle count and times of the H5MD file `h5_path` and writes
// `xmf_path`. The HDF5 file is referenced by its path relative to the .xmf's folder. The XML is
// written to a temporary file beside `xmf_path` and renamed over it, so a crash never leaves a torn
// sidecar. Throws IoError.
void write_xdmf_sidecar(const std::string& h5_path, const std::string& xmf_path);

}  // namespace demcheck
