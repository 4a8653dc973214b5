// SPDX-License-Identifier: MIT
#include "core/report/render.hpp"

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <fmt/format.h>

#include "core/io/io_error.hpp"
#include "core/scene/embedded.hpp"
#include "core/util/atomic_file.hpp"

namespace demcheck {
namespace {

// Single quotes for the shell, with embedded quotes closed and escaped.
std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string tail_of(const std::string& path, std::size_t lines) {
  std::ifstream in(path);
  std::vector<std::string> all;
  for (std::string l; std::getline(in, l);) all.push_back(l);
  std::string out;
  for (std::size_t k = all.size() > lines ? all.size() - lines : 0; k < all.size(); ++k) out += "\n  " + all[k];
  return out;
}

}  // namespace

RenderResult render_report(const nlohmann::json& data, const std::string& dir) {
  const auto t0 = std::chrono::steady_clock::now();
  namespace fs = std::filesystem;
  fs::create_directories(dir + "/.render");
  const std::string data_path = dir + "/report_data.json";
  write_file_atomically(data_path, data.dump(1) + "\n");
  if (embedded_report_scripts().empty()) throw IoError("this demcheck was built without reports/*.py: cannot render");
  for (const EmbeddedScene& s : embedded_report_scripts()) write_file_atomically(dir + "/.render/" + s.name, s.text);
  const char* env = std::getenv("DEMCHECK_PYTHON");
  const std::string python = env && *env ? env : "/usr/bin/python3";
  if (!fs::exists(python))
    throw IoError(python + " not found: the report plots need Debian's python3 with python3-matplotlib "
                           "(apt-get install python3-matplotlib), or set DEMCHECK_PYTHON");
  const std::string log = dir + "/render.log";
  const std::string cmd = fmt::format("{} {} {} {} > {} 2>&1", shell_quote(python),
                                      shell_quote(dir + "/.render/render_report.py"), shell_quote(data_path),
                                      shell_quote(dir), shell_quote(log));
  const int rc = std::system(cmd.c_str());
  if (rc != 0)
    throw IoError(fmt::format("the report renderer failed (exit {}); {} ends with:{}", rc, log, tail_of(log, 8)));
  RenderResult r;
  r.dir = dir;
  r.html = dir + "/report.html";
  r.markdown = dir + "/report.md";
  if (!fs::exists(r.html) || !fs::exists(r.markdown))
    throw IoError("the report renderer ran but wrote no report.html / report.md in " + dir);
  const std::string check_log = dir + "/check.log";
  const int check_rc = std::system(fmt::format("{} {} {} > {} 2>&1", shell_quote(python),
                                               shell_quote(dir + "/.render/check_report.py"), shell_quote(dir),
                                               shell_quote(check_log))
                                       .c_str());
  r.check_passed = check_rc == 0;
  r.check_summary = tail_of(check_log, 1);
  if (!r.check_summary.empty()) r.check_summary = r.check_summary.substr(3);  // tail_of indents
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace demcheck
