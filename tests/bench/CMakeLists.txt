# Benchmarks (not tests): ns per interpolation of the core's SLERP and NLERP against glm::slerp.
# Run: build/tests/bench/bench_core --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
find_package(benchmark REQUIRED)
add_executable(bench_core bench_core.cpp)
target_link_libraries(bench_core PRIVATE slerpviz_core benchmark::benchmark slerpviz_warnings)
# A 10,000-frame, 60-joint BVH read, and reduced by --every 4 and --tolerance over every joint and method.
add_executable(bench_motion bench_motion.cpp)
target_link_libraries(bench_motion PRIVATE slerpviz_motion benchmark::benchmark slerpviz_warnings)

if(SLERPVIZ_WITH_GL AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/render/CMakeLists.txt)
  add_subdirectory(render)
endif()
