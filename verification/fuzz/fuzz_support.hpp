// SPDX-License-Identifier: MIT
// Shared by the libFuzzer targets: a scratch file whose contents are replaced by every input (the
// LAMMPS readers take a path), and the way a target reports a broken contract.
//
// Expected errors are caught by each target; everything else propagates on purpose: an uncaught
// exception calls std::terminate before the stack is unwound, so the sanitizer's report of the
// abort still shows the frame that threw.
#pragma once
#include <fcntl.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

namespace demcheck_fuzz {

// An anonymous memory file (memfd) read back through /proc/self/fd/N, so that no input touches the
// disk; a temporary file under $TMPDIR where memfd_create is not available.
class ScratchFile {
 public:
  explicit ScratchFile(const char* name) {
    fd_ = memfd_create(name, MFD_CLOEXEC);
    if (fd_ >= 0 && ::access(("/proc/self/fd/" + std::to_string(fd_)).c_str(), R_OK) == 0) {
      path_ = "/proc/self/fd/" + std::to_string(fd_);
      return;
    }
    if (fd_ >= 0) ::close(fd_);
    const char* dir = std::getenv("TMPDIR");
    std::string tmpl = std::string(dir && *dir ? dir : "/tmp") + "/" + name + "_XXXXXX";
    fd_ = ::mkstemp(tmpl.data());
    if (fd_ < 0) die("mkstemp");
    path_ = tmpl;
    unlink_ = true;
  }
  ~ScratchFile() {
    ::close(fd_);
    if (unlink_) ::unlink(path_.c_str());
  }
  ScratchFile(const ScratchFile&) = delete;
  ScratchFile& operator=(const ScratchFile&) = delete;

  // Replaces the contents with `data` and returns the path to read them from.
  const std::string& write(const std::uint8_t* data, std::size_t size) {
    if (::ftruncate(fd_, 0) != 0) die("ftruncate");
    std::size_t done = 0;
    while (done < size) {
      const ssize_t w = ::pwrite(fd_, data + done, size - done, static_cast<off_t>(done));
      if (w < 0 && errno == EINTR) continue;
      if (w <= 0) die("pwrite");
      done += static_cast<std::size_t>(w);
    }
    return path_;
  }
  const std::string& path() const { return path_; }

 private:
  [[noreturn]] static void die(const char* what) {
    std::fprintf(stderr, "fuzz harness: %s failed: %s\n", what, std::strerror(errno));
    std::abort();
  }
  int fd_ = -1;
  std::string path_;
  bool unlink_ = false;
};

// A contract of the code under test does not hold: a finding, reported like a crash.
[[noreturn]] inline void contract_broken(const char* target, const std::string& what) {
  std::fprintf(stderr, "\n==%s== CONTRACT BROKEN: %s\n", target, what.c_str());
  std::abort();
}

}  // namespace demcheck_fuzz
