# Every test of this folder has the label hardening (a directory property: gtest_discover_tests
# flattens a PROPERTIES list, so LABELS "cli;hardening" there became LABELS cli, with "hardening"
# read as a property's name and the TIMEOUT after it lost).
set_property(DIRECTORY APPEND PROPERTY LABELS hardening)

# Hardening: the table of bad CLI inputs (issue "Hardening"), run against the real executable.
add_executable(cli_bad_input_test cli_bad_input_test.cpp)
target_compile_definitions(cli_bad_input_test PRIVATE SLERPVIZ_EXE="$<TARGET_FILE:slerpviz>"
  SLERPVIZ_HAVE_OSMESA=$<BOOL:${SLERPVIZ_HAVE_OSMESA}>)
target_link_libraries(cli_bad_input_test PRIVATE slerpviz_test_support GTest::gtest_main slerpviz_warnings)
add_dependencies(cli_bad_input_test slerpviz)
gtest_discover_tests(cli_bad_input_test PROPERTIES LABELS cli TIMEOUT ${SLERPVIZ_TIMEOUT_120} DISCOVERY_TIMEOUT 30)

# Soak: 2,000 headless frames in one process (500 under the sanitizers) (label gl: needs a context; a failure on CI if none).
add_executable(soak_test soak_test.cpp)
target_link_libraries(soak_test PRIVATE slerpviz_headless slerpviz_output slerpviz_render slerpviz_scene
                      slerpviz_test_support GTest::gtest_main slerpviz_warnings)
add_test(NAME soak COMMAND soak_test)
# Skipped (no context, off CI) shows as skipped, not passed (tests/support/skip_report.hpp).
set_tests_properties(soak PROPERTIES LABELS "gl;hardening" TIMEOUT ${SLERPVIZ_TIMEOUT_900}
                     SKIP_REGULAR_EXPRESSION "SLERPVIZ_TESTS_SKIPPED")

# Nothing lost: devices, FIFOs, full disks (private mount namespaces), odd names, signals, a stuck
# ffmpeg, and I/O failures injected by an LD_PRELOAD shim into the real executable.
add_library(fault_inject MODULE fault_inject.c)
target_link_libraries(fault_inject PRIVATE ${CMAKE_DL_LIBS})
# The shim must not itself be instrumented: it runs before any sanitizer runtime is ready.
target_compile_options(fault_inject PRIVATE -fno-sanitize=all)
target_link_options(fault_inject PRIVATE -fno-sanitize=all)
add_executable(fault_writer fault_writer.cpp ${PROJECT_SOURCE_DIR}/app/window_settings.cpp)
target_include_directories(fault_writer PRIVATE ${PROJECT_SOURCE_DIR}/app)
target_link_libraries(fault_writer PRIVATE slerpviz_scene slerpviz_warnings)
add_executable(nothing_lost_test nothing_lost_test.cpp)
target_compile_definitions(nothing_lost_test PRIVATE SLERPVIZ_EXE="$<TARGET_FILE:slerpviz>")
target_link_libraries(nothing_lost_test PRIVATE slerpviz_test_support GTest::gtest_main slerpviz_warnings)
add_dependencies(nothing_lost_test slerpviz)
gtest_discover_tests(nothing_lost_test PROPERTIES LABELS cli TIMEOUT ${SLERPVIZ_TIMEOUT_600}
                     DISCOVERY_TIMEOUT 30)
# Injected failures, one test a writer and not serial: CTest spreads them beside the others.
add_executable(fault_injection_test fault_injection_test.cpp)
target_compile_definitions(fault_injection_test PRIVATE SLERPVIZ_EXE="$<TARGET_FILE:slerpviz>"
  FAULT_INJECT_LIB="$<TARGET_FILE:fault_inject>" FAULT_WRITER="$<TARGET_FILE:fault_writer>")
target_link_libraries(fault_injection_test PRIVATE slerpviz_test_support GTest::gtest_main slerpviz_warnings)
add_dependencies(fault_injection_test slerpviz fault_inject fault_writer)
gtest_discover_tests(fault_injection_test PROPERTIES LABELS cli TIMEOUT ${SLERPVIZ_TIMEOUT_600}
                     DISCOVERY_TIMEOUT 30)

# Streams, links, signals and bounded reads (issue "Nothing lost, round 3"): the real executable.
add_executable(streams_links_test streams_links_test.cpp)
target_compile_definitions(streams_links_test PRIVATE SLERPVIZ_EXE="$<TARGET_FILE:slerpviz>"
  SLERPVIZ_SHADER_SRC="${PROJECT_SOURCE_DIR}/shaders")
target_link_libraries(streams_links_test PRIVATE slerpviz_test_support GTest::gtest_main slerpviz_warnings)
add_dependencies(streams_links_test slerpviz)
gtest_discover_tests(streams_links_test PROPERTIES LABELS cli TIMEOUT ${SLERPVIZ_TIMEOUT_300} DISCOVERY_TIMEOUT 30)

# Cost bounded by the input's size: the documented limits' maxima read, planned and drawn within
# a stated memory (ulimit -v) and CTest's generous TIMEOUT, on the real executable.
add_executable(cost_test cost_test.cpp)
target_compile_definitions(cost_test PRIVATE SLERPVIZ_EXE="$<TARGET_FILE:slerpviz>"
  SLERPVIZ_README_PATH="${PROJECT_SOURCE_DIR}/README.md")
target_link_libraries(cost_test PRIVATE slerpviz_scene slerpviz_frame slerpviz_test_support
                      GTest::gtest_main slerpviz_warnings)
add_dependencies(cost_test slerpviz)
gtest_discover_tests(cost_test PROPERTIES LABELS cli TIMEOUT ${SLERPVIZ_TIMEOUT_300} DISCOVERY_TIMEOUT 30)
