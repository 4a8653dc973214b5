# SPDX-License-Identifier: MIT
cmake_minimum_required(VERSION 3.25)
project(demcheck VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(DEMCHECK_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(DEMCHECK_BUILD_TESTS "Build the verification suites" ON)
option(DEMCHECK_BUILD_BENCHMARKS "Build the Google Benchmark suites" ON)
option(DEMCHECK_FUZZ "Build the libFuzzer targets (clang only; see verification/fuzz, ci/fuzz)" OFF)

# One fixed floating-point contraction policy, so that every build variant gives bit-identical
# trajectories (fused multiply-adds would change the last bits depending on the compiler's choice).
add_compile_options(-Wall -Wextra -ffp-contract=off)
if(DEMCHECK_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

# Dependencies: Debian packages found through CMake's own targets (see README "Dependencies").
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(yaml-cpp REQUIRED)
if(NOT TARGET yaml-cpp::yaml-cpp)
  add_library(yaml-cpp::yaml-cpp ALIAS yaml-cpp)   # yaml-cpp 0.6/0.7 (Debian bookworm) has no namespace
endif()
find_package(CLI11 CONFIG REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
# MPI is optional: with it (Debian libopenmpi-dev), `mpirun -np N demcheck sweep` spreads a sweep's
# members over the ranks; without it, sweeps run as local processes only.
option(DEMCHECK_MPI "build the MPI sweep scheduler when MPI is found" ON)
if(DEMCHECK_MPI)
  find_package(MPI COMPONENTS C QUIET)
endif()

# OpenMP is optional: with it the force and integration loops take `--threads N`, with results
# bit-identical to one thread (core/util/threads.hpp); without it (e.g. clang without libomp) the
# core runs on one thread.
option(DEMCHECK_OPENMP "split the force and integration loops over OpenMP threads when found" ON)
if(DEMCHECK_OPENMP)
  find_package(OpenMP COMPONENTS CXX QUIET)
endif()

# Provenance baked into every output: compiler and flags (configure time), and the git revision,
# refreshed at every build (a header rewritten only when the revision changes).
add_custom_target(demcheck_git_revision
                  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR}
                          -DOUT=${CMAKE_BINARY_DIR}/generated/core/git_revision.hpp
                          -P ${CMAKE_SOURCE_DIR}/cmake/git_revision.cmake
                  BYPRODUCTS ${CMAKE_BINARY_DIR}/generated/core/git_revision.hpp
                  COMMENT "git revision for the provenance")
string(TOUPPER "${CMAKE_BUILD_TYPE}" _bt)
set(DEMCHECK_CXX_FLAGS "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_bt}} -Wall -Wextra -ffp-contract=off")
if(DEMCHECK_SANITIZE)
  string(APPEND DEMCHECK_CXX_FLAGS " -fsanitize=address,undefined")
endif()
configure_file(core/provenance_build.hpp.in ${CMAKE_BINARY_DIR}/generated/core/provenance_build.hpp @ONLY)

add_subdirectory(core)
if(DEMCHECK_BUILD_TESTS)
  enable_testing()
  add_subdirectory(verification)
endif()
if(DEMCHECK_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
if(DEMCHECK_FUZZ)
  add_subdirectory(verification/fuzz)
endif()
