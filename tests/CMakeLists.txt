# Tests: GoogleTest under CTest. Labels: core (pure math, always runs), schema (the JSON Schemas,
# python3), cli, output (the PNG deflater and the frame writer: no GL, built with the renderer),
# gl (needs a headless context), golden, ui, app (needs Xvfb), hardening, install, web, fuzz,
# tools (real glTF tools in node: tests/gltf_tools).
# Every test has at least one label, so that `-L` slices see them all; `ctest -L core` runs the
# core alone.
find_package(GTest REQUIRED)
include(GoogleTest)

# Timeouts. Each TIMEOUT below is at least 5x what its test takes on an idle 2-core machine, so
# that a busy laptop (load 5-15) stays green; a sanitizer build is 3-10x slower again, so there
# every timeout is SLERPVIZ_TEST_TIME_SCALE times longer (6 by default; 1 otherwise). The tests
# write TIMEOUT ${SLERPVIZ_TIMEOUT_<seconds>}, the idle-machine figure's bound, never a literal.
if(SLERPVIZ_SANITIZE)
  set(_time_scale 6)
else()
  set(_time_scale 1)
endif()
set(SLERPVIZ_TEST_TIME_SCALE ${_time_scale} CACHE STRING "factor on every test's TIMEOUT")
foreach(_seconds 30 60 120 300 600 900 1800)
  math(EXPR SLERPVIZ_TIMEOUT_${_seconds} "${_seconds} * ${SLERPVIZ_TEST_TIME_SCALE}")
endforeach()

set(test_dirs support io core motion cli schema gltf_tools)
if(SLERPVIZ_WITH_GL)
  list(APPEND test_dirs hardening)
endif()
if(SLERPVIZ_WITH_GL)
  list(APPEND test_dirs render app install)
endif()
if(NOT SLERPVIZ_BUILD_BENCHMARKS STREQUAL "OFF")
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    list(APPEND test_dirs bench)
  elseif(SLERPVIZ_BUILD_BENCHMARKS STREQUAL "AUTO")
    message(STATUS "slerpviz: benchmarks not built (no Google Benchmark; Debian: libbenchmark-dev)")
  else()
    message(FATAL_ERROR "SLERPVIZ_BUILD_BENCHMARKS=${SLERPVIZ_BUILD_BENCHMARKS} but Google Benchmark was not found (Debian: libbenchmark-dev)")
  endif()
endif()
# The web build's browser test: once, in the plain build (its native part is `slerpviz render`).
if(SLERPVIZ_WITH_GL AND NOT SLERPVIZ_SANITIZE)
  list(APPEND test_dirs web)
endif()
if(SLERPVIZ_SANITIZE MATCHES "address")
  list(APPEND test_dirs sanitizer)
endif()
if(SLERPVIZ_FUZZ)
  list(APPEND test_dirs fuzz)
endif()
foreach(dir IN LISTS test_dirs)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

# The mutation list (tests/mutation/mutants.txt) still applies to the sources: each edit's `from`
# text occurs exactly once, so that `tests/mutation/run.py` runs as README says (it was 27
# mutants, 2 stale, after the code they edit moved). The run itself rebuilds per mutant: by hand.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME mutation_list_applies
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/mutation/run.py --check)
  set_tests_properties(mutation_list_applies PROPERTIES LABELS core TIMEOUT ${SLERPVIZ_TIMEOUT_30})
endif()
