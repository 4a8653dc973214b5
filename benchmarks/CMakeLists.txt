# SPDX-License-Identifier: MIT
find_package(benchmark REQUIRED)
# Google Benchmark suites: every benchmarks/bench_*.cpp goes into one executable.
file(GLOB _bench CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
if(_bench)
  add_executable(demcheck_bench ${_bench})
  target_link_libraries(demcheck_bench PRIVATE demcheck_core benchmark::benchmark_main)
endif()
# The fixed workloads of the instruction-count gate (ci/perf-gate); no Google Benchmark in it, so
# that every run executes exactly the same instructions.
add_executable(demcheck_perf ${CMAKE_CURRENT_SOURCE_DIR}/perf_workload.cpp)
target_link_libraries(demcheck_perf PRIVATE demcheck_core)
