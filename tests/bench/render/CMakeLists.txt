# Render benchmarks (programs, not tests). Add with: if(SLERPVIZ_WITH_GL) add_subdirectory(render)
add_executable(bench_minimal_egl bench_minimal_egl.cpp)
target_link_libraries(bench_minimal_egl PRIVATE slerpviz_headless slerpviz_warnings)
