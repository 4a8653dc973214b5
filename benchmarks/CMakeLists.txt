# SPDX-License-Identifier: MIT
find_package(benchmark REQUIRED)
file(GLOB _bench CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(_bench)
  add_executable(demcheck_bench ${_bench})
  target_link_libraries(demcheck_bench PRIVATE demcheck_core benchmark::benchmark_main)
endif()
