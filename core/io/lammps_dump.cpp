// SPDX-License-Identifier: MIT
#include "core/io/lammps_dump.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <fstream>
#include <map>
#include <utility>


namespace demcheck {

// ---- writer -------------------------------------------------------------------------------------

LammpsDumpWriter::LammpsDumpWriter(const std::string& path) : path_(path) {
  file_ = std::fopen(path.c_str(), "w");
  if (file_ == nullptr) throw IoError(path + ": cannot open for writing");
}

LammpsDumpWriter::~LammpsDumpWriter() {
  if (file_ != nullptr) std::fclose(file_);
}

LammpsDumpWriter::LammpsDumpWriter(LammpsDumpWriter&& other) noexcept
    : path_(std::move(other.path_)), file_(std::exchange(other.file_, nullptr)) {}

LammpsDumpWriter& LammpsDumpWriter::operator=(LammpsDumpWriter&& other) noexcept {
  if (this != &other) {
    if (file_ != nullptr) std::fclose(file_);
    path_ = std::move(other.path_);
    file_ = std::exchange(other.file_, nullptr);
  }
  return *this;
}

void LammpsDumpWriter::close() {
  if (file_ == nullptr) return;
  const bool ok = std::fclose(std::exchange(file_, nullptr)) == 0;
  if (!ok) throw IoError(path_ + ": cannot close the dump file");
}

void LammpsDumpWriter::append(const Snapshot& s) {
  if (file_ == nullptr) throw IoError(path_ + ": append after close()");
  const std::size_t n = s.size();
  if (s.position.size() != n || s.velocity.size() != n || s.omega.size() != n || s.radius.size() != n ||
      s.fixed.size() != n)
    throw IoError(path_ + ": snapshot at step " + std::to_string(s.step) +
                  ": position/velocity/omega/radius/fixed arrays differ in length from id");
  fmt::memory_buffer out;
  auto put = [&out](auto&&... args) { fmt::format_to(std::back_inserter(out), args...); };
  put("ITEM: TIME\n{:.17g}\nITEM: TIMESTEP\n{}\nITEM: NUMBER OF ATOMS\n{}\n", s.time, s.step, n);
  const char* flag[3];
  for (int a = 0; a < 3; ++a) flag[a] = s.box.periodic[a] ? "pp" : "ff";
  const Vec3 lo = s.box.lo, hi = s.box.lo + s.box.length;
  if (s.box.le_offset != 0.0) {
    const double xy = 0.0, xz = s.box.le_offset, yz = 0.0;
    const double xlo_b = lo.x() + std::min({0.0, xy, xz, xy + xz});
    const double xhi_b = hi.x() + std::max({0.0, xy, xz, xy + xz});
    const double ylo_b = lo.y() + std::min(0.0, yz), yhi_b = hi.y() + std::max(0.0, yz);
    put("ITEM: BOX BOUNDS xy xz yz {} {} {}\n", flag[0], flag[1], flag[2]);
    put("{:1.16e} {:1.16e} {:1.16e}\n{:1.16e} {:1.16e} {:1.16e}\n{:1.16e} {:1.16e} {:1.16e}\n", xlo_b, xhi_b, xy,
        ylo_b, yhi_b, xz, lo.z(), hi.z(), yz);
  } else {
    put("ITEM: BOX BOUNDS {} {} {}\n", flag[0], flag[1], flag[2]);
    for (int a = 0; a < 3; ++a) put("{:1.16e} {:1.16e}\n", lo[a], hi[a]);
  }
  put("ITEM: ATOMS id type radius x y z vx vy vz omegax omegay omegaz\n");
  for (std::size_t q = 0; q < n; ++q) {
    const Vec3 &x = s.position[q], &v = s.velocity[q], &w = s.omega[q];
    put("{} {} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g}\n", s.id[q],
        s.fixed[q] != 0 ? 2 : 1, s.radius[q], x.x(), x.y(), x.z(), v.x(), v.y(), v.z(), w.x(), w.y(), w.z());
  }
  if (std::fwrite(out.data(), 1, out.size(), file_) != out.size() || std::fflush(file_) != 0)
    throw IoError(path_ + ": cannot write frame at step " + std::to_string(s.step));
}

// ---- reader -------------------------------------------------------------------------------------

namespace {

class Lines {
 public:
  explicit Lines(const std::string& path) : path_(path), in_(path) {
    if (!in_) throw IoError(path + ": cannot open for reading");
  }
  bool next(std::string& line) {
    if (!std::getline(in_, line)) return false;
    ++number_;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    return true;
  }
  void need(std::string& line, const std::string& what) {
    if (!next(line)) fail("unexpected end of file, expected " + what);
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw IoError(path_ + ":" + std::to_string(number_) + ": " + what);
  }

 private:
  std::string path_;
  std::ifstream in_;
  std::size_t number_ = 0;
};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> t;
  std::size_t p = 0;
  while ((p = line.find_first_not_of(" \t", p)) != std::string::npos) {
    const std::size_t e = line.find_first_of(" \t", p);
    t.push_back(line.substr(p, e - p));
    p = e;
  }
  return t;
}

template <class T>
T number(const Lines& in, const std::string& token, const std::string& what) {
  T value{};
  const char* end = token.data() + token.size();
  const auto r = std::from_chars(token.data(), end, value);
  if (r.ec != std::errc() || r.ptr != end) in.fail(what + " is not a valid number: '" + token + "'");
  return value;
}

// Reads the single-number line that follows an ITEM line.
template <class T>
T single(Lines& in, const std::string& item) {
  std::string line;
  in.need(line, "the value of ITEM: " + item);
  const std::vector<std::string> t = split(line);
  if (t.size() != 1) in.fail("expected one value after ITEM: " + item + ", found " + std::to_string(t.size()));
  return number<T>(in, t[0], item);
}

void read_box(Lines& in, const std::vector<std::string>& words, SnapshotBox& box) {
  // words: the tokens after "ITEM: BOX BOUNDS"
  const bool tilted = words.size() >= 3 && words[0] == "xy" && words[1] == "xz" && words[2] == "yz";
  const std::size_t nflags = words.size() - (tilted ? 3 : 0);
  if (nflags != 0 && nflags != 3) in.fail("expected 3 boundary flags after ITEM: BOX BOUNDS");
  double b[3][3] = {};
  for (int a = 0; a < 3; ++a) {
    box.periodic[a] = nflags == 3 && words[(tilted ? 3 : 0) + a] == "pp";
    std::string line;
    in.need(line, "box bounds");
    const std::vector<std::string> t = split(line);
    if (t.size() != (tilted ? 3u : 2u))
      in.fail("expected " + std::to_string(tilted ? 3 : 2) + " numbers on a box bounds line, found " +
              std::to_string(t.size()));
    for (std::size_t c = 0; c < t.size(); ++c) b[a][c] = number<double>(in, t[c], "box bound");
  }
  const double xy = b[0][2], xz = b[1][2], yz = b[2][2];
  if (xy != 0.0 || yz != 0.0) in.fail("tilt factors xy and yz must be 0 (only xz, the Lees-Edwards shift, maps to a Snapshot)");
  const double xlo = b[0][0] - std::min({0.0, xy, xz, xy + xz}), xhi = b[0][1] - std::max({0.0, xy, xz, xy + xz});
  box.lo = Vec3(xlo, b[1][0], b[2][0]);
  box.length = Vec3(xhi - xlo, b[1][1] - b[1][0], b[2][1] - b[2][0]);
  box.le_offset = xz;
  box.le_velocity = 0.0;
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
  s.id.resize(count);
  s.position.assign(count, Vec3::Zero());
  s.velocity.assign(count, Vec3::Zero());
  s.omega.assign(count, Vec3::Zero());
  s.radius.assign(count, 0.0);
  s.mass.assign(count, 0.0);
  s.fixed.assign(count, 0);
  std::string line;
  for (std::size_t q = 0; q < count; ++q) {
    in.need(line, std::to_string(count) + " atom lines, found " + std::to_string(q));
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
    bool have_step = false, have_box = false;
    std::int64_t n = -1;
    for (;;) {
      if (line.rfind("ITEM:", 0) != 0) in.fail("expected an 'ITEM:' line, found '" + line + "'");
      const std::vector<std::string> words = split(line.substr(5));
      const std::string head = words.empty() ? "" : words[0];
      if (head == "TIME") {
        s.time = single<double>(in, "TIME");
      } else if (head == "UNITS") {
        in.need(line, "the value of ITEM: UNITS");
      } else if (head == "TIMESTEP") {
        s.step = single<std::int64_t>(in, "TIMESTEP");
        have_step = true;
      } else if (words.size() == 3 && head == "NUMBER" && words[1] == "OF" && words[2] == "ATOMS") {
        n = single<std::int64_t>(in, "NUMBER OF ATOMS");
        if (n < 0) in.fail("NUMBER OF ATOMS must not be negative");
      } else if (words.size() >= 2 && head == "BOX" && words[1] == "BOUNDS") {
        read_box(in, std::vector<std::string>(words.begin() + 2, words.end()), s.box);
        have_box = true;
      } else if (head == "ATOMS") {
        if (!have_step || n < 0 || !have_box)
          in.fail("ITEM: ATOMS before ITEM: TIMESTEP, NUMBER OF ATOMS and BOX BOUNDS");
        read_atoms(in, std::vector<std::string>(words.begin() + 1, words.end()), n, s);
        break;
      } else {
        in.fail("unknown item '" + line + "'");
      }
      in.need(line, "the next ITEM: line of the frame");
    }
    frames.push_back(std::move(s));
  }
  return frames;
}

}  // namespace demcheck
