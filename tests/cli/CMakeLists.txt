# Tests of `slerpviz sample` and `slerpviz report` as a user runs them: the built executable, its CSV, exit codes, stderr.
add_executable(slerpviz_cli_tests sample_command_test.cpp report_command_test.cpp
               cli_front_test.cpp motion_command_test.cpp)
target_link_libraries(slerpviz_cli_tests PRIVATE slerpviz_test_support slerpviz_scene slerpviz_motion GTest::gtest_main slerpviz_warnings)
# The motions of assets/make_motion.py, written by tests/motion at build time.
target_compile_definitions(slerpviz_cli_tests PRIVATE SLERPVIZ_EXE="$<TARGET_FILE:slerpviz>"
  SLERPVIZ_TEST_WITH_GL=$<BOOL:${SLERPVIZ_WITH_GL}> SLERPVIZ_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SLERPVIZ_MOTION_DIR="${PROJECT_BINARY_DIR}/tests/motion/generated")
add_dependencies(slerpviz_cli_tests slerpviz slerpviz_test_motions)
gtest_discover_tests(slerpviz_cli_tests PROPERTIES LABELS cli TIMEOUT ${SLERPVIZ_TIMEOUT_60})

# The frame-pattern parser alone (app/frame_pattern.cpp, no GL): against the regex it replaced.
add_executable(frame_pattern_tests frame_pattern_test.cpp ${PROJECT_SOURCE_DIR}/app/frame_pattern.cpp)
target_include_directories(frame_pattern_tests PRIVATE ${PROJECT_SOURCE_DIR}/app)
target_link_libraries(frame_pattern_tests PRIVATE GTest::gtest_main slerpviz_warnings)
gtest_discover_tests(frame_pattern_tests PROPERTIES LABELS cli TIMEOUT ${SLERPVIZ_TIMEOUT_60})
