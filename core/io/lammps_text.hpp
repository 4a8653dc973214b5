// SPDX-License-Identifier: MIT
// Internal to core/io: what the two LAMMPS text formats (lammps_dump, per-atom `dump custom`, and
// lammps_local, per-contact `dump local`) share. The writer side: the output file and the frame
// head (TIME, TIMESTEP, NUMBER OF ..., BOX BOUNDS with the Lees-Edwards box as tilt xz). The reader
// side: numbered lines, token splitting, exact number parsing and the BOX BOUNDS lines, all failing
// with IoError "<path>:<line>: <what>".
#pragma once
#include <fmt/format.h>

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "core/io/io_error.hpp"
#include "core/io/snapshot.hpp"

namespace demcheck::lammps_text {

// ---- writer -------------------------------------------------------------------------------------

// A text file open for writing, closed by the destructor (errors ignored there) or by close().
class OutputFile {
 public:
  // Creates (truncates) the file; `kind` names it in the close() error ("dump file").
  OutputFile(const std::string& path, const char* kind);
  ~OutputFile();
  OutputFile(OutputFile&& other) noexcept;
  OutputFile& operator=(OutputFile&& other) noexcept;
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  const std::string& path() const { return path_; }
  void require_open() const;  // throws "<path>: append after close()"
  // Writes `frame` and flushes; throws "<path>: cannot write frame at step <step>".
  void write(const fmt::memory_buffer& frame, std::int64_t step);
  void close();  // idempotent; throws "<path>: cannot close the <kind>"

 private:
  std::string path_;
  const char* kind_;
  std::FILE* file_ = nullptr;
};

// Appends the head of a frame: ITEM: TIME, TIMESTEP, NUMBER OF <count_item> and the BOX BOUNDS
// lines (a Lees-Edwards box as the triclinic box of lammps_dump.hpp).
void put_frame_head(fmt::memory_buffer& out, const Snapshot& s, const char* count_item, std::size_t count);

// ---- reader -------------------------------------------------------------------------------------

// The lines of a text file, numbered from 1, without a trailing '\r'.
class Lines {
 public:
  explicit Lines(const std::string& path);  // throws "<path>: cannot open for reading"
  bool next(std::string& line);             // false at the end of the file
  void need(std::string& line, const std::string& what);  // next() or "unexpected end of file"
  [[noreturn]] void fail(const std::string& what) const { fail_at(number_, what); }
  [[noreturn]] void fail_at(std::size_t line, const std::string& what) const;
  std::size_t number() const { return number_; }  // of the last line read

 private:
  std::string path_;
  std::ifstream in_;
  std::size_t number_ = 0;
};

// The tokens of a line, separated by blanks and tabs.
std::vector<std::string> split(const std::string& line);

// The whole of `token` as a number (double, std::int64_t or int); else fails with
// "<what> is not a valid number: '<token>'".
template <class T>
T number(const Lines& in, const std::string& token, const std::string& what);

// The three lines after "ITEM: BOX BOUNDS <words>", checked for shape and numbers.
struct BoxBounds {
  bool periodic[3] = {false, false, false};  // flag "pp"
  double b[3][3] = {};                       // per line: lo_bound, hi_bound, tilt (0 if orthogonal)
};
BoxBounds read_box_bounds(Lines& in, const std::vector<std::string>& words);

// The items of one frame before its body: TIME and UNITS (optional), TIMESTEP, NUMBER OF <label>
// and BOX BOUNDS, in any order.
struct FrameHead {
  double time = 0.0;                 // 0 without ITEM: TIME
  std::int64_t step = 0;
  std::size_t step_line = 0;         // the line of the TIMESTEP value
  std::string label;                 // the body item's name ("ATOMS", "ENTRIES", ...)
  std::int64_t count = -1;           // NUMBER OF <label>
  std::vector<std::string> columns;  // the names after "ITEM: <label>"
};
// Reads from `line`, the frame's first ITEM line, up to and including the body item line. The
// body item is `label`; with `relabel` it is whatever NUMBER OF names (`dump_modify label`), and
// `label` only the default. `on_box`, if set, gets each BOX BOUNDS as soon as it is read.
FrameHead read_frame_head(Lines& in, std::string& line, const std::string& label, bool relabel,
                          const std::function<void(const BoxBounds&)>& on_box = {});

}  // namespace demcheck::lammps_text
