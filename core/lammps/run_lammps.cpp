// SPDX-License-Identifier: MIT
#include "core/lammps/run_lammps.hpp"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <utility>

#include <fmt/format.h>

#include "core/io/io_error.hpp"
#include "core/io/lammps_dump.hpp"
#include "core/io/lammps_local.hpp"

namespace demcheck {

namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void write_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  if (!out) throw LammpsRunError("cannot write " + path);
}

std::string last_lines(const std::string& text, std::size_t n) {
  std::size_t pos = text.size();
  if (pos > 0 && text[pos - 1] == '\n') --pos;
  for (std::size_t k = 0; k < n && pos > 0; ++k) {
    const std::size_t nl = text.rfind('\n', pos - 1);
    if (nl == std::string::npos) return text;
    pos = nl;
  }
  return text.substr(pos == 0 ? 0 : pos + 1);
}

// Runs argv in dir with stdout and stderr to out_path; returns the wait status.
int spawn(const std::vector<std::string>& args, const std::string& dir, const std::string& out_path) {
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid < 0) throw LammpsRunError("cannot start LAMMPS: fork failed");
  if (pid == 0) {
    if (chdir(dir.c_str()) != 0) _exit(126);
    const int fd = open(out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      dup2(fd, STDOUT_FILENO);
      dup2(fd, STDERR_FILENO);
      close(fd);
    }
    setenv("OMP_NUM_THREADS", "1", 1);
    execvp(argv[0], argv.data());
    _exit(127);
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) throw LammpsRunError("waiting for LAMMPS failed");
  return status;
}

void swap_yz(Vec3& v) { std::swap(v.y(), v.z()); }

}  // namespace

void lammps_xy_to_xz(Snapshot& s) {
  s.dimension = 2;
  for (Vec3& x : s.position) swap_yz(x);
  for (Vec3& v : s.velocity) swap_yz(v);
  for (Vec3& w : s.omega) {
    swap_yz(w);
    w = -w;  // a reflection: pseudovectors change sign
  }
  for (Vec3& f : s.fluid_force) swap_yz(f);
  for (SnapshotContact& c : s.contacts) {
    swap_yz(c.force);
    swap_yz(c.branch);
  }
  swap_yz(s.box.lo);
  swap_yz(s.box.length);
  s.box.periodic[2] = s.box.periodic[1];
  s.box.periodic[1] = false;  // LAMMPS's z, periodic only because 2D needs it
  s.box.le_gradient = 2;      // an xy tilt (gradient LAMMPS y) is the core's offset with gradient z
}

std::string lammps_version_from_log(const std::string& text) {
  const std::size_t a = text.find("LAMMPS (");
  if (a == std::string::npos) return "";
  const std::size_t b = text.find(')', a);
  return b == std::string::npos ? "" : text.substr(a + 8, b - a - 8);
}

LammpsRun run_lammps(const LammpsDeck& deck, const std::string& dir, const std::string& executable) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw LammpsRunError("cannot create " + dir + ": " + ec.message());
  const fs::path d(dir);
  write_file((d / LammpsDeck::kInput).string(), deck.input);
  write_file((d / LammpsDeck::kData).string(), deck.data);
  write_file((d / LammpsDeck::kMasses).string(), deck.masses);
  for (const char* f : {LammpsDeck::kLog, LammpsDeck::kAtoms, LammpsDeck::kContacts, LammpsDeck::kCheck})
    fs::remove(d / f, ec);
  LammpsRun r;
  r.dir = dir;
  r.log = (d / LammpsDeck::kLog).string();
  const std::string out = (d / "lmp.out").string();
  const auto t0 = std::chrono::steady_clock::now();
  const int status = spawn({executable, "-in", LammpsDeck::kInput, "-log", LammpsDeck::kLog, "-screen", "none"},
                           fs::absolute(d).string(), fs::absolute(out).string());
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::string log = slurp(r.log);
  r.version = lammps_version_from_log(log);
  if (r.version.empty()) r.version = "unknown";
  const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
  if (!ok) {
    const std::string why = WIFEXITED(status) ? (WEXITSTATUS(status) == 127 ? fmt::format("'{}' could not be executed (not installed?)", executable)
                                                                           : fmt::format("exit status {}", WEXITSTATUS(status)))
                                              : fmt::format("killed by signal {}", WTERMSIG(status));
    const std::string tail = !log.empty() ? "last lines of " + r.log + ":\n" + last_lines(log, 12)
                                          : "its output (" + out + "):\n" + last_lines(slurp(out), 12);
    throw LammpsRunError(fmt::format("LAMMPS failed in {}: {}; {}", dir, why, tail));
  }
  r.atoms = (d / LammpsDeck::kAtoms).string();
  if (deck.contacts) r.contacts = (d / LammpsDeck::kContacts).string();
  if (deck.check_every > 0) r.check = (d / LammpsDeck::kCheck).string();
  return r;
}

std::vector<Snapshot> read_lammps_output(const LammpsDeck& deck, const std::string& atoms_path,
                                         const std::string& contacts_path) {
  const bool le = deck.le_velocity != 0;
  const std::string& contacts = contacts_path;
  // A 2D box's xy tilt is read as the offset with its gradient along y; lammps_xy_to_xz makes it z.
  std::vector<Snapshot> frames = read_lammps_dump(atoms_path);
  for (Snapshot& f : frames) {
    if (deck.dimension == 2) lammps_xy_to_xz(f);
    f.dimension = deck.dimension;
    if (le) {
      // Dumped tilt at step n >= 1: gdot L (n + 1) dt; the state and forces of step n belong to n dt.
      double off = f.step == 0 ? f.box.le_offset : f.box.le_offset - deck.le_velocity * deck.dt;
      off = std::fmod(off, f.box.length.x());
      if (off < 0) off += f.box.length.x();
      f.box.le_offset = off;
      f.box.le_velocity = deck.le_velocity;
    }
  }
  if (!contacts.empty()) {
    attach_lammps_contacts(frames, contacts);
    if (deck.dimension == 2)  // branches came from the mapped positions; forces are still LAMMPS x-y
      for (Snapshot& f : frames)
        for (SnapshotContact& c : f.contacts) swap_yz(c.force);
  }
  for (Snapshot& f : frames) {
    for (std::int64_t& id : f.id) id -= 1;
    for (SnapshotContact& c : f.contacts) {
      c.i -= 1;
      if (c.j >= 0) c.j -= 1;
    }
  }
  return frames;
}

}  // namespace demcheck
