// SPDX-License-Identifier: MIT
#include "core/util/provenance.hpp"

#include <unistd.h>

#include <ctime>
#include <string>

#include "core/git_revision.hpp"
#include "core/provenance_build.hpp"
#include "core/util/threads.hpp"

namespace demcheck {

std::map<std::string, std::string> provenance() {
  char host[256] = {0};
  if (gethostname(host, sizeof(host) - 1) != 0) host[0] = 0;
  return {{"version", DEMCHECK_VERSION},
          {"git_revision", DEMCHECK_GIT_REVISION},
          {"compiler", DEMCHECK_COMPILER},
          {"cxx_flags", DEMCHECK_CXX_FLAGS},
          {"build_type", DEMCHECK_BUILD_TYPE},
          {"host", host},
          {"threads", std::to_string(threads())}};
}

std::string utc_now_iso() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

}  // namespace demcheck
