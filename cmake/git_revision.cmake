# SPDX-License-Identifier: MIT
# Run at every build (target demcheck_git_revision): writes OUT with the source tree's
# `git describe --always --dirty`, touching it only when the revision changed, so that the
# provenance of every output names the commit that was built, not the one CMake last configured.
execute_process(COMMAND git describe --always --dirty --abbrev=12
                WORKING_DIRECTORY ${SRC}
                OUTPUT_VARIABLE REV OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT REV)
  set(REV "unknown")
endif()
file(WRITE ${OUT}.tmp "// Generated at build time by cmake/git_revision.cmake: do not edit.\n#pragma once\n#define DEMCHECK_GIT_REVISION \"${REV}\"\n")
execute_process(COMMAND ${CMAKE_COMMAND} -E copy_if_different ${OUT}.tmp ${OUT})
file(REMOVE ${OUT}.tmp)
