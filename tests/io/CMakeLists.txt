# The io library alone: output files that never lose what the user had, bounded input reading,
# same-file detection, quoting, finding the data folder. POSIX only: label core.
add_executable(slerpviz_io_tests output_file_test.cpp input_file_test.cpp quote_test.cpp data_dir_test.cpp)
target_link_libraries(slerpviz_io_tests PRIVATE slerpviz_io GTest::gtest_main slerpviz_warnings)
gtest_discover_tests(slerpviz_io_tests PROPERTIES LABELS core TIMEOUT ${SLERPVIZ_TIMEOUT_60} DISCOVERY_TIMEOUT 30)
