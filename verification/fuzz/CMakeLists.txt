# SPDX-License-Identifier: MIT
# libFuzzer targets for the input parsers (top-level option DEMCHECK_FUZZ; driver: ci/fuzz).
# Needs clang. The whole tree is then compiled by clang, and the core library is instrumented here
# (-fsanitize=fuzzer-no-link,address,undefined), so the normal build is not touched:
#
#   CC=clang CXX=clang++ cmake -S . -B build-fuzz -DDEMCHECK_FUZZ=ON \
#       -DDEMCHECK_BUILD_TESTS=OFF -DDEMCHECK_BUILD_BENCHMARKS=OFF
#   cmake --build build-fuzz --target demcheck_fuzz
#
# Assertions (assert, eigen_assert) are on in the instrumented code whatever the build type: a
# failing assertion is a finding. Every UBSan report aborts (-fno-sanitize-recover=all), so the
# fuzzer records it as a crash.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "DEMCHECK_FUZZ needs clang (libFuzzer): configure a separate build directory "
                      "with CC=clang CXX=clang++ (compiler here: ${CMAKE_CXX_COMPILER_ID})")
endif()
if(DEMCHECK_SANITIZE)
  message(FATAL_ERROR "DEMCHECK_FUZZ brings its own sanitizers; leave DEMCHECK_SANITIZE off")
endif()

set(DEMCHECK_FUZZ_SANITIZERS address,undefined)
set(DEMCHECK_FUZZ_COMPILE_FLAGS -fsanitize=${DEMCHECK_FUZZ_SANITIZERS} -fno-sanitize-recover=all
    -fno-omit-frame-pointer -UNDEBUG)

# The core library: coverage instrumentation without libFuzzer's main, plus the sanitizers. Every
# target that links it links the sanitizer runtimes too.
target_compile_options(demcheck_core PRIVATE -fsanitize=fuzzer-no-link ${DEMCHECK_FUZZ_COMPILE_FLAGS})
target_link_options(demcheck_core INTERFACE -fsanitize=${DEMCHECK_FUZZ_SANITIZERS})

add_custom_target(demcheck_fuzz)
foreach(_name scene lammps_dump lammps_local)
  set(_t fuzz_${_name})
  add_executable(${_t} ${_t}.cpp fuzz_support.hpp)
  target_compile_options(${_t} PRIVATE -fsanitize=fuzzer ${DEMCHECK_FUZZ_COMPILE_FLAGS})
  target_link_options(${_t} PRIVATE -fsanitize=fuzzer,${DEMCHECK_FUZZ_SANITIZERS})
  target_link_libraries(${_t} PRIVATE demcheck_core)
  set_target_properties(${_t} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
  add_dependencies(demcheck_fuzz ${_t})
endforeach()
