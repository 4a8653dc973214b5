// SPDX-License-Identifier: MIT
#include "core/io/lammps_text.hpp"

#include <algorithm>
#include <charconv>
#include <iterator>
#include <utility>

namespace demcheck::lammps_text {

// ---- writer -------------------------------------------------------------------------------------

OutputFile::OutputFile(const std::string& path, const char* kind) : path_(path), kind_(kind) {
  file_ = std::fopen(path.c_str(), "w");
  if (file_ == nullptr) throw IoError(path + ": cannot open for writing");
}

OutputFile::~OutputFile() {
  if (file_ != nullptr) std::fclose(file_);
}

OutputFile::OutputFile(OutputFile&& other) noexcept
    : path_(std::move(other.path_)), kind_(other.kind_), file_(std::exchange(other.file_, nullptr)) {}

OutputFile& OutputFile::operator=(OutputFile&& other) noexcept {
  if (this != &other) {
    if (file_ != nullptr) std::fclose(file_);
    path_ = std::move(other.path_);
    kind_ = other.kind_;
    file_ = std::exchange(other.file_, nullptr);
  }
  return *this;
}

void OutputFile::require_open() const {
  if (file_ == nullptr) throw IoError(path_ + ": append after close()");
}

void OutputFile::write(const fmt::memory_buffer& frame, std::int64_t step) {
  if (std::fwrite(frame.data(), 1, frame.size(), file_) != frame.size() || std::fflush(file_) != 0)
    throw IoError(path_ + ": cannot write frame at step " + std::to_string(step));
}

void OutputFile::close() {
  if (file_ == nullptr) return;
  const bool ok = std::fclose(std::exchange(file_, nullptr)) == 0;
  if (!ok) throw IoError(path_ + ": cannot close the " + kind_);
}

void put_frame_head(fmt::memory_buffer& out, const Snapshot& s, const char* count_item, std::size_t count) {
  auto put = [&out](auto&&... args) { fmt::format_to(std::back_inserter(out), args...); };
  put("ITEM: TIME\n{:.17g}\nITEM: TIMESTEP\n{}\nITEM: NUMBER OF {}\n{}\n", s.time, s.step, count_item, count);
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
}

// ---- reader -------------------------------------------------------------------------------------

Lines::Lines(const std::string& path) : path_(path), in_(path) {
  if (!in_) throw IoError(path + ": cannot open for reading");
}

bool Lines::next(std::string& line) {
  if (!std::getline(in_, line)) return false;
  ++number_;
  if (!line.empty() && line.back() == '\r') line.pop_back();
  return true;
}

void Lines::need(std::string& line, const std::string& what) {
  if (!next(line)) fail("unexpected end of file, expected " + what);
}

void Lines::fail_at(std::size_t line, const std::string& what) const {
  throw IoError(path_ + ":" + std::to_string(line) + ": " + what);
}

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

template double number<double>(const Lines&, const std::string&, const std::string&);
template std::int64_t number<std::int64_t>(const Lines&, const std::string&, const std::string&);
template int number<int>(const Lines&, const std::string&, const std::string&);

namespace {

// Reads the single-number line that follows an ITEM line.
template <class T>
T single(Lines& in, const std::string& item) {
  std::string line;
  in.need(line, "the value of ITEM: " + item);
  const std::vector<std::string> t = split(line);
  if (t.size() != 1) in.fail("expected one value after ITEM: " + item + ", found " + std::to_string(t.size()));
  return number<T>(in, t[0], item);
}

}  // namespace

BoxBounds read_box_bounds(Lines& in, const std::vector<std::string>& words) {
  const bool tilted = words.size() >= 3 && words[0] == "xy" && words[1] == "xz" && words[2] == "yz";
  const std::size_t nflags = words.size() - (tilted ? 3 : 0);
  if (nflags != 0 && nflags != 3) in.fail("expected 3 boundary flags after ITEM: BOX BOUNDS");
  const std::size_t want = tilted ? 3 : 2;
  BoxBounds box;
  for (int a = 0; a < 3; ++a) {
    box.periodic[a] = nflags == 3 && words[(tilted ? 3 : 0) + a] == "pp";
    std::string line;
    in.need(line, "box bounds");
    const std::vector<std::string> t = split(line);
    if (t.size() != want)
      in.fail("expected " + std::to_string(want) + " numbers on a box bounds line, found " + std::to_string(t.size()));
    for (std::size_t c = 0; c < t.size(); ++c) box.b[a][c] = number<double>(in, t[c], "box bound");
  }
  return box;
}

FrameHead read_frame_head(Lines& in, std::string& line, const std::string& label, bool relabel,
                          const std::function<void(const BoxBounds&)>& on_box) {
  FrameHead h;
  bool have_step = false, have_box = false;
  for (;;) {
    if (line.rfind("ITEM:", 0) != 0) in.fail("expected an 'ITEM:' line, found '" + line + "'");
    const std::vector<std::string> words = split(line.substr(5));
    const std::string head = words.empty() ? "" : words[0];
    const std::string& body = relabel ? h.label : label;
    if (head == "TIME") {
      h.time = single<double>(in, "TIME");
    } else if (head == "UNITS") {
      in.need(line, "the value of ITEM: UNITS");
    } else if (head == "TIMESTEP") {
      h.step = single<std::int64_t>(in, "TIMESTEP");
      h.step_line = in.number();
      have_step = true;
    } else if (words.size() == 3 && head == "NUMBER" && words[1] == "OF" && (relabel || words[2] == label)) {
      h.label = words[2];
      h.count = single<std::int64_t>(in, "NUMBER OF " + h.label);
      if (h.count < 0) in.fail("NUMBER OF " + h.label + " must not be negative");
    } else if (words.size() >= 2 && head == "BOX" && words[1] == "BOUNDS") {
      const BoxBounds box = read_box_bounds(in, std::vector<std::string>(words.begin() + 2, words.end()));
      if (on_box) on_box(box);
      have_box = true;
    } else if (!body.empty() && head == body) {
      if (!have_step || h.count < 0 || !have_box)
        in.fail("ITEM: " + body + " before ITEM: TIMESTEP, NUMBER OF " + body + " and BOX BOUNDS");
      h.label = body;
      h.columns.assign(words.begin() + 1, words.end());
      return h;
    } else if (relabel && h.label.empty() && head == label) {
      in.fail("ITEM: " + label + " before ITEM: NUMBER OF " + label);
    } else {
      in.fail("unknown item '" + line + "'");
    }
    in.need(line, "the next ITEM: line of the frame");
  }
}

}  // namespace demcheck::lammps_text
