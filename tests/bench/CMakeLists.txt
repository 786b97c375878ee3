# Benchmarks (not tests): ns per interpolation of the core's SLERP and NLERP against glm::slerp.
# Run: build/tests/bench/bench_core --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
find_package(benchmark REQUIRED)
add_executable(bench_core bench_core.cpp)
target_link_libraries(bench_core PRIVATE slerpviz_core benchmark::benchmark slerpviz_warnings)

if(SLERPVIZ_WITH_GL AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/render/CMakeLists.txt)
  add_subdirectory(render)
endif()
