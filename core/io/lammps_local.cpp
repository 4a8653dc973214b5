// SPDX-License-Identifier: MIT
#include "core/io/lammps_local.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <iterator>
#include <map>
#include <unordered_map>
#include <utility>

#include "core/geometry/box.hpp"
#include "core/io/lammps_dump.hpp"

namespace demcheck {

// ---- writer -------------------------------------------------------------------------------------

LammpsLocalWriter::LammpsLocalWriter(const std::string& path) : out_(path, "dump local file") {}
LammpsLocalWriter::~LammpsLocalWriter() = default;
LammpsLocalWriter::LammpsLocalWriter(LammpsLocalWriter&& other) noexcept = default;
LammpsLocalWriter& LammpsLocalWriter::operator=(LammpsLocalWriter&& other) noexcept = default;

void LammpsLocalWriter::close() { out_.close(); }

void LammpsLocalWriter::append(const Snapshot& s) {
  out_.require_open();
  fmt::memory_buffer out;
  auto put = [&out](auto&&... args) { fmt::format_to(std::back_inserter(out), args...); };
  lammps_text::put_frame_head(out, s, "ENTRIES", s.contacts.size());  // the box lines of LammpsDumpWriter
  put("ITEM: ENTRIES id1 id2 fx fy fz branchx branchy branchz overlap\n");
  for (const SnapshotContact& c : s.contacts)
    put("{} {} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g}\n", c.i, c.j, c.force.x(), c.force.y(),
        c.force.z(), c.branch.x(), c.branch.y(), c.branch.z(), c.overlap);
  out_.write(out, s.step);
}

// ---- reader -------------------------------------------------------------------------------------

namespace {

using lammps_text::Lines;
using lammps_text::number;
using lammps_text::split;

std::string quoted(const LammpsLocalColumns::Names& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "'" : " or '") + n + "'";
  return s.empty() ? "(no name given)" : s;
}

// Column indices of one ENTRIES header; -1 where absent.
struct Layout {
  long id1 = -1, id2 = -1, overlap = -1, distance = -1;
  long force[3] = {-1, -1, -1}, tangential[3] = {-1, -1, -1}, branch[3] = {-1, -1, -1};
  std::vector<std::string> names;
};

Layout resolve(const Lines& in, const std::vector<std::string>& cols, const LammpsLocalColumns& c,
               const std::string& label) {
  const std::string item = " in ITEM: " + label;
  std::map<std::string, long> at;
  for (std::size_t k = 0; k < cols.size(); ++k)
    if (!at.emplace(cols[k], static_cast<long>(k)).second) in.fail("duplicate column '" + cols[k] + "'" + item);
  auto find = [&](const LammpsLocalColumns::Names& names) -> long {
    for (const std::string& n : names)
      if (auto it = at.find(n); it != at.end()) return it->second;
    return -1;
  };
  auto triple = [&](const std::array<LammpsLocalColumns::Names, 3>& names, long(&out)[3], bool required) {
    for (int a = 0; a < 3; ++a) out[a] = find(names[a]);
    const int found = (out[0] >= 0) + (out[1] >= 0) + (out[2] >= 0);
    for (int a = 0; a < 3; ++a)
      if (out[a] < 0 && (required || found > 0))
        in.fail("missing column " + quoted(names[a]) + item +
                (required ? "" : " (the other two of its vector are present)"));
  };
  Layout l;
  l.names = cols;
  l.id1 = find(c.id1);
  l.id2 = find(c.id2);
  if (l.id1 < 0) in.fail("missing required column " + quoted(c.id1) + item);
  if (l.id2 < 0) in.fail("missing required column " + quoted(c.id2) + item);
  triple(c.force, l.force, true);
  triple(c.force_tangential, l.tangential, false);
  triple(c.branch, l.branch, false);
  l.overlap = find(c.overlap);
  l.distance = find(c.distance);
  return l;
}

// The Box whose separation() gives the minimum image of a snapshot's box.
Box box_of(const SnapshotBox& s) {
  Box b;
  b.lo = s.lo;
  b.length = s.length;
  for (int a = 0; a < 3; ++a) b.periodic[a] = s.periodic[a];
  b.lees_edwards = s.le_offset != 0.0;
  b.le_offset = s.le_offset;
  return b;
}

// Minimum-image a - b in the frame's box; kz: the Lees-Edwards image crossed. A LAMMPS 2D box's xy
// tilt has its gradient along y, where Box shifts along z: y and z are exchanged around it.
Vec3 min_image(const SnapshotBox& s, const Vec3& a, const Vec3& b, int& kz) {
  if (s.le_gradient != 1) return box_of(s).separation(a, b, kz);
  const auto sw = [](Vec3 v) {
    std::swap(v.y(), v.z());
    return v;
  };
  SnapshotBox t = s;
  t.lo = sw(s.lo);
  t.length = sw(s.length);
  std::swap(t.periodic[1], t.periodic[2]);
  return sw(box_of(t).separation(sw(a), sw(b), kz));
}

// A pair seen through a Lees-Edwards image: LAMMPS dumps the box of the end of the step (fix deform
// has already moved the tilt on), while the ghosts that gave the forces and pair/local's distance
// sat at the tilt of the step's start. The image's x shift is recovered from the distance column:
// the x component of the branch that has length `dist`, nearest the one of the dumped tilt, when
// it moves by less than a tenth of the contact (one step of tilt change is far less).
void fit_image_shift(Vec3& branch, double dist, double sum) {
  const double bx = branch.x(), need = dist * dist - (branch.squaredNorm() - bx * bx);
  if (!(need >= 0)) return;
  const double root = std::sqrt(need), nx = std::fabs(root - bx) <= std::fabs(-root - bx) ? root : -root;
  if (std::fabs(nx - bx) <= 0.1 * sum) branch.x() = nx;
}

// Parses `count` rows into contacts of `frame`.
void read_entries(Lines& in, const Layout& l, const LammpsLocalColumns& c, std::int64_t count, const Snapshot& frame,
                  std::vector<SnapshotContact>& out) {
  if (frame.position.size() != frame.size())
    in.fail("the per-atom frame at TIMESTEP " + std::to_string(frame.step) + " has " +
            std::to_string(frame.position.size()) + " positions for " + std::to_string(frame.size()) + " ids");
  std::unordered_map<std::int64_t, std::size_t> index;
  for (std::size_t q = 0; q < frame.size(); ++q)
    if (!index.emplace(frame.id[q], q).second)
      in.fail("the per-atom frame at TIMESTEP " + std::to_string(frame.step) + " repeats id " +
              std::to_string(frame.id[q]));
  const std::string at_step = " in the per-atom frame at TIMESTEP " + std::to_string(frame.step);
  auto radius = [&](std::size_t q) { return q < frame.radius.size() ? frame.radius[q] : 0.0; };
  out.clear();
  out.reserve(static_cast<std::size_t>(std::min<std::int64_t>(count, 1 << 20)));
  std::string line;
  for (std::int64_t k = 0; k < count; ++k) {
    in.need(line, std::to_string(count) + " entry lines, found " + std::to_string(k));
    const std::vector<std::string> t = split(line);
    if (t.size() != l.names.size())
      in.fail("expected " + std::to_string(l.names.size()) + " fields, found " + std::to_string(t.size()));
    auto field = [&](long col) -> const std::string& { return t[static_cast<std::size_t>(col)]; };
    auto what = [&](long col) { return "column '" + l.names[static_cast<std::size_t>(col)] + "'"; };
    auto get = [&](long col) { return number<double>(in, field(col), what(col)); };
    auto particle = [&](std::int64_t id, long col) {
      const auto it = index.find(id);
      if (it == index.end()) in.fail(what(col) + ": id " + std::to_string(id) + " is not a particle" + at_step);
      return it->second;
    };
    SnapshotContact ct;
    ct.i = number<std::int64_t>(in, field(l.id1), what(l.id1));
    ct.j = number<std::int64_t>(in, field(l.id2), what(l.id2));
    const std::size_t qi = particle(ct.i, l.id1);
    const bool wall = ct.j < 0;
    const std::size_t qj = wall ? 0 : particle(ct.j, l.id2);
    for (int a = 0; a < 3; ++a) {
      ct.force[a] = get(l.force[a]);
      if (l.tangential[a] >= 0) ct.force[a] += get(l.tangential[a]);  // not "+ 0.0": keeps -0.0
    }
    if (l.branch[0] >= 0) {
      for (int a = 0; a < 3; ++a) ct.branch[a] = get(l.branch[a]);
    } else if (wall) {
      in.fail("wall contact (id2 = " + std::to_string(ct.j) + ") needs branch columns");
    } else {
      int kz = 0;
      ct.branch = min_image(frame.box, frame.position[qi], frame.position[qj], kz);
      if (kz != 0 && l.distance >= 0) fit_image_shift(ct.branch, get(l.distance), radius(qi) + radius(qj));
    }
    const double len = ct.branch.norm();
    const double sum = radius(qi) + (wall ? 0.0 : radius(qj));
    double dist = len;
    if (l.distance >= 0 && !wall) {
      dist = get(l.distance);
      if (c.distance_tolerance >= 0.0 && !(std::abs(dist - len) <= c.distance_tolerance * std::max(sum, dist)))
        in.fail(
            fmt::format("distance column gives {:.17g} but the branch has length {:.17g} (ids {} {}{}; rows "
                        "misaligned, or positions printed with too few digits?)",
                        dist, len, ct.i, ct.j, at_step));
    }
    ct.overlap = l.overlap >= 0 ? get(l.overlap) : sum - dist;
    out.push_back(ct);
  }
}

}  // namespace

void attach_lammps_contacts(std::vector<Snapshot>& frames, const std::string& local_path,
                            const LammpsLocalColumns& columns) {
  std::map<std::int64_t, std::deque<std::size_t>> waiting;  // timestep -> unmatched frame indices
  for (std::size_t k = 0; k < frames.size(); ++k) waiting[frames[k].step].push_back(k);
  std::vector<std::vector<SnapshotContact>> contacts(frames.size());
  std::vector<bool> matched(frames.size(), false);

  Lines in(local_path);
  std::string line;
  while (in.next(line)) {
    if (split(line).empty()) continue;  // blank lines between frames
    // The box lines are only checked; the box itself is taken from the per-atom frame.
    const lammps_text::FrameHead head = lammps_text::read_frame_head(in, line, "ENTRIES", true);
    const Layout layout = resolve(in, head.columns, columns, head.label);
    auto it = waiting.find(head.step);
    if (it == waiting.end())
      in.fail_at(head.step_line, "no per-atom frame with TIMESTEP " + std::to_string(head.step));
    if (it->second.empty())
      in.fail_at(head.step_line,
                 "more dump local frames than per-atom frames with TIMESTEP " + std::to_string(head.step));
    const std::size_t k = it->second.front();
    it->second.pop_front();
    read_entries(in, layout, columns, head.count, frames[k], contacts[k]);
    matched[k] = true;
  }
  for (std::size_t k = 0; k < frames.size(); ++k)
    if (!matched[k])
      throw IoError(local_path + ": no dump local frame for the per-atom frame at TIMESTEP " +
                    std::to_string(frames[k].step) + " (frame " + std::to_string(k) + ")");
  for (std::size_t k = 0; k < frames.size(); ++k) frames[k].contacts = std::move(contacts[k]);
}

void export_lammps(const std::vector<Snapshot>& frames, const std::string& atoms_path, const std::string& local_path) {
  LammpsDumpWriter atoms(atoms_path);
  LammpsLocalWriter local(local_path);
  for (const Snapshot& s : frames) {
    atoms.append(s);
    local.append(s);
  }
  atoms.close();
  local.close();
}

std::vector<Snapshot> read_lammps(const std::string& atoms_path, const std::string& local_path,
                                  const LammpsLocalColumns& columns) {
  std::vector<Snapshot> frames = read_lammps_dump(atoms_path);
  if (!local_path.empty()) attach_lammps_contacts(frames, local_path, columns);
  return frames;
}

}  // namespace demcheck
