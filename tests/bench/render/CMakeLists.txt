# Render benchmarks (programs, not tests). Add with: if(SLERPVIZ_WITH_GL) add_subdirectory(render)
add_executable(bench_minimal_egl bench_minimal_egl.cpp)
target_link_libraries(bench_minimal_egl PRIVATE slerpviz_context slerpviz_output slerpviz_render slerpviz_warnings)

# Per-frame cost of a --frames sequence (1920x1080, 60 frames, 5 runs; see frames_bench.sh for
# SIZE, FRAMES, RUNS). Not part of `all`, never run by ctest.
add_custom_target(bench_frames
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/frames_bench.sh $<TARGET_FILE:slerpviz>
  DEPENDS slerpviz
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  USES_TERMINAL
  COMMENT "slerpviz render --frames: ms per frame")

# One frame of the renderer and the cost of each layer, no PNG encoding (see bench_render.cpp).
find_package(benchmark REQUIRED)
add_executable(bench_render bench_render.cpp)
target_link_libraries(bench_render PRIVATE slerpviz_headless slerpviz_output slerpviz_render benchmark::benchmark PkgConfig::DEFLATE
                      slerpviz_warnings)

# The cold screenshot against bench_minimal_egl, CPU and wall time and peak memory, 9 pairs (see
# cold_bench.py for --pairs, --more). Not part of `all`, never run by ctest.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_custom_target(bench_cold
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cold_bench.py --more $<TARGET_FILE:slerpviz> $<TARGET_FILE:bench_minimal_egl>
    DEPENDS slerpviz bench_minimal_egl
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    USES_TERMINAL
    COMMENT "cold slerpviz render against bench_minimal_egl")
endif()
