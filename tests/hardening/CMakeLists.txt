# Hardening: the table of bad CLI inputs (issue "Hardening"), run against the real executable.
add_executable(cli_bad_input_test cli_bad_input_test.cpp)
target_compile_definitions(cli_bad_input_test PRIVATE SLERPVIZ_EXE="$<TARGET_FILE:slerpviz>")
target_link_libraries(cli_bad_input_test PRIVATE slerpviz_test_support GTest::gtest_main slerpviz_warnings)
add_dependencies(cli_bad_input_test slerpviz)
gtest_discover_tests(cli_bad_input_test PROPERTIES LABELS "cli;hardening" DISCOVERY_TIMEOUT 30)

# Soak: 2,000 headless frames in one process (label gl: needs a context; a failure on CI if none).
add_executable(soak_test soak_test.cpp)
target_link_libraries(soak_test PRIVATE slerpviz_headless slerpviz_render slerpviz_scene
                      GTest::gtest_main slerpviz_warnings)
add_test(NAME soak_2000_frames COMMAND soak_test)
set_tests_properties(soak_2000_frames PROPERTIES LABELS "gl;hardening" TIMEOUT 900)
