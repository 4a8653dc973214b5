// SPDX-License-Identifier: MIT
// Internals of the cross-check shared by compare.cpp and compare_bulk.cpp.
#pragma once
#include <string>
#include <vector>

#include "core/lammps/compare.hpp"

namespace demcheck::lammps_detail {

struct BulkSetup {
  std::string dir;       // DIR/bulk: core/ and lammps/ frames in the core's frame, as dumps
  int dimension = 3;
  double le_rate = 0;    // Lees-Edwards shear rate (0: none)
  Vec3 lo = Vec3::Zero(), hi = Vec3::Ones();  // analysis region
  double t_from = 0, t_to = 0;
  std::size_t blocks = 10;
};

std::vector<CrosscheckRow> bulk_rows(const std::vector<Snapshot>& core, const std::vector<Snapshot>& lmp,
                                     const BulkSetup& setup, std::vector<std::string>& notes);

}  // namespace demcheck::lammps_detail
