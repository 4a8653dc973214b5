# SPDX-License-Identifier: MIT
# One GoogleTest binary per verified thing (one folder each); its CTest label is the folder's label.
find_package(GTest REQUIRED)
include(GoogleTest)

function(demcheck_suite folder label)
  file(GLOB _src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  if(NOT _src)
    return()
  endif()
  set(_t verify_${folder})
  add_executable(${_t} ${_src})
  target_link_libraries(${_t} PRIVATE demcheck_core GTest::gtest_main)
  target_compile_definitions(${_t} PRIVATE DEMCHECK_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                           DEMCHECK_BINARY="$<TARGET_FILE:demcheck>")
  add_dependencies(${_t} demcheck)
  gtest_discover_tests(${_t} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
endfunction()

demcheck_suite(model analytic)
demcheck_suite(geometry unit)
demcheck_suite(neighbor unit)
demcheck_suite(integrate unit)
demcheck_suite(forces unit)
demcheck_suite(scenes unit)
demcheck_suite(io unit)
demcheck_suite(stability stability)
demcheck_suite(analysis analysis)
demcheck_suite(lammps lammps)
demcheck_suite(golden golden)
demcheck_suite(tolerances unit)  # the golden tolerance rule alone: fast, so the sanitizer pass runs it
demcheck_suite(sweep sweep)
demcheck_suite(report report)
