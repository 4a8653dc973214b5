// SPDX-License-Identifier: MIT
// Shared helpers of the io suite: a per-test scratch folder, random snapshot sequences (with the
// awkward doubles: -0.0, subnormals, huge and tiny magnitudes), bitwise comparison.
#pragma once
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "core/io/snapshot.hpp"

#include "verification/support/scratch_dir.hpp"

namespace demcheck::testing_io {

using demcheck::test::ScratchDir;  // verification/support/scratch_dir.hpp

// The whole text of a file ("" when it cannot be read).
inline std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline std::uint64_t bits(double x) {
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

// Distance in units in the last place between two finite doubles (0 when bit-identical).
inline std::uint64_t ulps(double a, double b) {
  auto key = [](double x) {
    const std::uint64_t u = bits(x);
    return (u >> 63) != 0 ? ~u + 1 : u | (std::uint64_t{1} << 63);  // monotonic map to unsigned
  };
  const std::uint64_t ka = bits(a) == bits(-0.0) ? key(0.0) : key(a);
  const std::uint64_t kb = bits(b) == bits(-0.0) ? key(0.0) : key(b);
  return ka > kb ? ka - kb : kb - ka;
}

// A random double, now and then one of the awkward ones.
inline double awkward(std::mt19937_64& rng, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  switch (std::uniform_int_distribution<int>(0, 19)(rng)) {
    case 0: return -0.0;
    case 1: return std::numeric_limits<double>::denorm_min() * 17.0;
    case 2: return 1.0e300 * u(rng);
    case 3: return 1.0e-300 * u(rng);
    default: return u(rng);
  }
}

inline Vec3 random_vec(std::mt19937_64& rng, double scale, int dimension, bool in_plane) {
  Vec3 v(awkward(rng, scale), awkward(rng, scale), awkward(rng, scale));
  if (dimension == 2) {
    if (in_plane) v.y() = 0.0;            // positions, velocities: x-z plane
    else v.x() = v.z() = 0.0;             // angular velocity: about y only
  }
  return v;
}

// One frame of a random sequence; the box flags and N are the caller's.
inline Snapshot random_snapshot(std::mt19937_64& rng, int dimension, std::size_t n, std::int64_t step,
                                const bool periodic[3], bool fluid) {
  std::uniform_real_distribution<double> pos(0.1, 3.0);
  Snapshot s;
  s.step = step;
  s.time = 0.001 * static_cast<double>(step) + 1.0e-17;
  s.dimension = dimension;
  s.box.lo = Vec3(-pos(rng), dimension == 2 ? -0.5 : -pos(rng), -pos(rng));
  s.box.length = Vec3(10.0 + pos(rng), dimension == 2 ? 1.0 : 10.0 + pos(rng), 7.0 + pos(rng));
  for (int a = 0; a < 3; ++a) s.box.periodic[a] = periodic[a];
  s.box.le_offset = step % 2 == 0 ? 0.0 : awkward(rng, 4.0);
  s.box.le_velocity = awkward(rng, 1.0);
  for (std::size_t q = 0; q < n; ++q) {
    s.id.push_back(static_cast<std::int64_t>(1000 + 3 * q));
    s.position.push_back(random_vec(rng, 5.0, dimension, true));
    s.velocity.push_back(random_vec(rng, 1.0, dimension, true));
    s.omega.push_back(random_vec(rng, 2.0, dimension, false));
    s.radius.push_back(pos(rng));
    s.mass.push_back(pos(rng) * 3.0);
    s.fixed.push_back(static_cast<std::uint8_t>(q % 5 == 0 ? 1 : 0));
    if (fluid) s.fluid_force.push_back(random_vec(rng, 1.0, dimension, true));
  }
  const std::size_t c = std::uniform_int_distribution<std::size_t>(0, 2 * n)(rng);
  std::uniform_int_distribution<std::int64_t> who(-3, static_cast<std::int64_t>(n) - 1);
  for (std::size_t k = 0; k < c; ++k) {
    SnapshotContact ct;
    ct.i = who(rng) + 3;
    ct.j = who(rng);  // negative: a wall
    ct.force = random_vec(rng, 100.0, dimension, true);
    ct.branch = random_vec(rng, 1.0, dimension, true);
    ct.overlap = std::abs(awkward(rng, 0.01));
    s.contacts.push_back(ct);
  }
  return s;
}

inline void expect_same_vecs(const std::vector<Vec3>& a, const std::vector<Vec3>& b, const char* what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t q = 0; q < a.size(); ++q)
    for (int c = 0; c < 3; ++c) ASSERT_EQ(bits(a[q][c]), bits(b[q][c])) << what << "[" << q << "][" << c << "]";
}

// Every field bit-identical.
inline void expect_identical(const Snapshot& a, const Snapshot& b) {
  EXPECT_EQ(a.step, b.step);
  EXPECT_EQ(bits(a.time), bits(b.time));
  EXPECT_EQ(a.dimension, b.dimension);
  for (int c = 0; c < 3; ++c) {
    EXPECT_EQ(bits(a.box.lo[c]), bits(b.box.lo[c])) << "box.lo " << c;
    EXPECT_EQ(bits(a.box.length[c]), bits(b.box.length[c])) << "box.length " << c;
    EXPECT_EQ(a.box.periodic[c], b.box.periodic[c]) << "box.periodic " << c;
  }
  EXPECT_EQ(bits(a.box.le_offset), bits(b.box.le_offset));
  EXPECT_EQ(bits(a.box.le_velocity), bits(b.box.le_velocity));
  EXPECT_EQ(a.id, b.id);
  expect_same_vecs(a.position, b.position, "position");
  expect_same_vecs(a.velocity, b.velocity, "velocity");
  expect_same_vecs(a.omega, b.omega, "omega");
  expect_same_vecs(a.fluid_force, b.fluid_force, "fluid_force");
  ASSERT_EQ(a.radius.size(), b.radius.size());
  ASSERT_EQ(a.mass.size(), b.mass.size());
  for (std::size_t q = 0; q < a.radius.size(); ++q) {
    EXPECT_EQ(bits(a.radius[q]), bits(b.radius[q])) << "radius " << q;
    EXPECT_EQ(bits(a.mass[q]), bits(b.mass[q])) << "mass " << q;
  }
  EXPECT_EQ(a.fixed, b.fixed);
  ASSERT_EQ(a.contacts.size(), b.contacts.size());
  for (std::size_t k = 0; k < a.contacts.size(); ++k) {
    const SnapshotContact &x = a.contacts[k], &y = b.contacts[k];
    EXPECT_EQ(x.i, y.i) << "contact " << k;
    EXPECT_EQ(x.j, y.j) << "contact " << k;
    EXPECT_EQ(bits(x.overlap), bits(y.overlap)) << "contact " << k;
    for (int c = 0; c < 3; ++c) {
      EXPECT_EQ(bits(x.force[c]), bits(y.force[c])) << "contact " << k;
      EXPECT_EQ(bits(x.branch[c]), bits(y.branch[c])) << "contact " << k;
    }
  }
}

// Runs a shell command, returning its exit status and (in `out`) its standard output.
inline int run_command(const std::string& cmd, std::string* out = nullptr) {
  std::FILE* p = ::popen(cmd.c_str(), "r");
  if (p == nullptr) return -1;
  char buf[4096];
  std::size_t got;
  while ((got = std::fread(buf, 1, sizeof buf, p)) > 0)
    if (out != nullptr) out->append(buf, got);
  const int status = ::pclose(p);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace demcheck::testing_io
