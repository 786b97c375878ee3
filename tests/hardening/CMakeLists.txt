# Hardening: the table of bad CLI inputs (issue "Hardening"), run against the real executable.
add_executable(cli_bad_input_test cli_bad_input_test.cpp run_process.cpp)
target_compile_definitions(cli_bad_input_test PRIVATE SLERPVIZ_EXE="$<TARGET_FILE:slerpviz>")
target_link_libraries(cli_bad_input_test PRIVATE GTest::gtest_main slerpviz_warnings)
add_dependencies(cli_bad_input_test slerpviz)
gtest_discover_tests(cli_bad_input_test PROPERTIES LABELS "cli;hardening" DISCOVERY_TIMEOUT 30)
