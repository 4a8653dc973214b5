// SPDX-License-Identifier: MIT
#include "core/io/lammps_dump.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <iterator>
#include <map>

namespace demcheck {

// ---- writer -------------------------------------------------------------------------------------

LammpsDumpWriter::LammpsDumpWriter(const std::string& path) : out_(path, "dump file") {}
LammpsDumpWriter::~LammpsDumpWriter() = default;
LammpsDumpWriter::LammpsDumpWriter(LammpsDumpWriter&& other) noexcept = default;
LammpsDumpWriter& LammpsDumpWriter::operator=(LammpsDumpWriter&& other) noexcept = default;

void LammpsDumpWriter::close() { out_.close(); }

void LammpsDumpWriter::append(const Snapshot& s) {
  out_.require_open();
  const std::size_t n = s.size();
  if (s.position.size() != n || s.velocity.size() != n || s.omega.size() != n || s.radius.size() != n ||
      s.fixed.size() != n)
    throw IoError(out_.path() + ": snapshot at step " + std::to_string(s.step) +
                  ": position/velocity/omega/radius/fixed arrays differ in length from id");
  fmt::memory_buffer out;
  auto put = [&out](auto&&... args) { fmt::format_to(std::back_inserter(out), args...); };
  lammps_text::put_frame_head(out, s, "ATOMS", n);
  put("ITEM: ATOMS id type radius mass x y z vx vy vz omegax omegay omegaz\n");
  for (std::size_t q = 0; q < n; ++q) {
    const Vec3 &x = s.position[q], &v = s.velocity[q], &w = s.omega[q];
    put("{} {} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g}\n", s.id[q],
        s.fixed[q] != 0 ? 2 : 1, s.radius[q], s.mass[q], x.x(), x.y(), x.z(), v.x(), v.y(), v.z(), w.x(), w.y(),
        w.z());
  }
  out_.write(out, s.step);
}

// ---- reader -------------------------------------------------------------------------------------

namespace {

using lammps_text::Lines;
using lammps_text::number;
using lammps_text::split;

SnapshotBox snapshot_box(const Lines& in, const lammps_text::BoxBounds& bounds) {
  const auto& b = bounds.b;
  const double xy = b[0][2], xz = b[1][2], yz = b[2][2];
  if (yz != 0.0 || (xy != 0.0 && xz != 0.0))
    in.fail("one tilt factor at most, xz (3D Lees-Edwards, gradient z) or xy (LAMMPS 2D, gradient y); yz and two "
            "tilts do not map to a Lees-Edwards shift");
  const double xlo = b[0][0] - std::min({0.0, xy, xz, xy + xz}), xhi = b[0][1] - std::max({0.0, xy, xz, xy + xz});
  SnapshotBox box;
  for (int a = 0; a < 3; ++a) box.periodic[a] = bounds.periodic[a];
  box.lo = Vec3(xlo, b[1][0], b[2][0]);
  box.length = Vec3(xhi - xlo, b[1][1] - b[1][0], b[2][1] - b[2][0]);
  box.le_offset = xy != 0.0 ? xy : xz;
  box.le_gradient = xy != 0.0 ? 1 : 2;
  box.le_velocity = 0.0;
  return box;
}

void read_atoms(Lines& in, const std::vector<std::string>& cols, std::int64_t n, Snapshot& s) {
  std::map<std::string, std::size_t> at;
  for (std::size_t c = 0; c < cols.size(); ++c)
    if (!at.emplace(cols[c], c).second) in.fail("duplicate column '" + cols[c] + "' in ITEM: ATOMS");
  auto find = [&](std::initializer_list<const char*> names) -> long {
    for (const char* nm : names)
      if (auto it = at.find(nm); it != at.end()) return static_cast<long>(it->second);
    return -1;
  };
  const long id = find({"id"}), type = find({"type"}), radius = find({"radius"}), mass = find({"mass"});
  const long x[3] = {find({"x", "xu"}), find({"y", "yu"}), find({"z", "zu"})};
  const long v[3] = {find({"vx"}), find({"vy"}), find({"vz"})};
  const long w[3] = {find({"omegax"}), find({"omegay"}), find({"omegaz"})};
  if (id < 0) in.fail("missing required column 'id' in ITEM: ATOMS");
  const char* axis[3] = {"x", "y", "z"};
  for (int a = 0; a < 3; ++a)
    if (x[a] < 0) in.fail(std::string("missing required column '") + axis[a] + "' (or '" + axis[a] + "u') in ITEM: ATOMS");

  const std::size_t count = static_cast<std::size_t>(n);
  // The arrays grow with the lines actually read, not with the declared count: a short file that
  // declares 1e18 atoms must fail on its missing lines, not allocate (found by verification/fuzz).
  auto grow = [&s](std::size_t size) {
    s.id.resize(size);
    s.position.resize(size, Vec3::Zero());
    s.velocity.resize(size, Vec3::Zero());
    s.omega.resize(size, Vec3::Zero());
    s.radius.resize(size, 0.0);
    s.mass.resize(size, 0.0);
    s.fixed.resize(size, 0);
  };
  std::string line;
  for (std::size_t q = 0; q < count; ++q) {
    in.need(line, std::to_string(count) + " atom lines, found " + std::to_string(q));
    if (q == s.id.size()) grow(std::min(count, std::max<std::size_t>(1024, 2 * q)));
    const std::vector<std::string> t = split(line);
    if (t.size() != cols.size())
      in.fail("expected " + std::to_string(cols.size()) + " fields, found " + std::to_string(t.size()));
    auto get = [&](long c) { return number<double>(in, t[static_cast<std::size_t>(c)], "column '" + cols[c] + "'"); };
    s.id[q] = number<std::int64_t>(in, t[static_cast<std::size_t>(id)], "column 'id'");
    if (type >= 0) s.fixed[q] = number<int>(in, t[static_cast<std::size_t>(type)], "column 'type'") == 2 ? 1 : 0;
    if (radius >= 0) s.radius[q] = get(radius);
    if (mass >= 0) s.mass[q] = get(mass);
    for (int a = 0; a < 3; ++a) {
      s.position[q][a] = get(x[a]);
      if (v[a] >= 0) s.velocity[q][a] = get(v[a]);
      if (w[a] >= 0) s.omega[q][a] = get(w[a]);
    }
  }
}

}  // namespace

std::vector<Snapshot> read_lammps_dump(const std::string& path) {
  Lines in(path);
  std::vector<Snapshot> frames;
  std::string line;
  while (in.next(line)) {
    if (split(line).empty()) continue;  // blank lines between frames
    Snapshot s;
    s.dimension = 3;
    const lammps_text::FrameHead head = lammps_text::read_frame_head(
        in, line, "ATOMS", false, [&](const lammps_text::BoxBounds& b) { s.box = snapshot_box(in, b); });
    s.time = head.time;
    s.step = head.step;
    read_atoms(in, head.columns, head.count, s);
    frames.push_back(std::move(s));
  }
  return frames;
}

}  // namespace demcheck
