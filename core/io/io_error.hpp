// SPDX-License-Identifier: MIT
// The one exception type of core/io: every failure to read or write a trajectory file (HDF5, XDMF,
// LAMMPS dump) throws it, with a message that names the file and the object or line concerned.
#pragma once
#include <stdexcept>
#include <string>

namespace demcheck {

class IoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace demcheck
