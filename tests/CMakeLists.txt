# Tests: GoogleTest under CTest. Labels: core (pure math, always runs), cli, gl (needs a headless
# context), golden, app (needs Xvfb). `ctest -L core` runs the core alone.
find_package(GTest REQUIRED)
include(GoogleTest)

add_subdirectory(core)
add_subdirectory(cli)
if(SLERPVIZ_WITH_GL)
  foreach(dir render app)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
      add_subdirectory(${dir})
    endif()
  endforeach()
endif()
if(SLERPVIZ_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
