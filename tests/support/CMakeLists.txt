# What the test suites share: the one process runner (posix_spawn, stdout and stderr apart).
add_library(slerpviz_test_support STATIC run_process.cpp)
target_include_directories(slerpviz_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(slerpviz_test_support PRIVATE slerpviz_warnings)
