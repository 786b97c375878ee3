# The installed copy and the Debian package (label install): `cmake --install` of this build folder
# into a temporary prefix that is then moved, and `cpack -G DEB` written outside the build folder.
# Nothing is configured or built again. The window case needs Xvfb: run alone, like the app tests.

add_executable(install_tests install_test.cpp)
target_link_libraries(install_tests PRIVATE slerpviz_test_support PkgConfig::STB GTest::gtest_main
                      slerpviz_warnings)
target_compile_definitions(install_tests PRIVATE
  SLERPVIZ_CMAKE="${CMAKE_COMMAND}"
  SLERPVIZ_CPACK="${CMAKE_CPACK_COMMAND}"
  SLERPVIZ_BUILD_DIR="${PROJECT_BINARY_DIR}"
  SLERPVIZ_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SLERPVIZ_VERSION="${PROJECT_VERSION}")
add_dependencies(install_tests slerpviz slerpviz_manpage)
gtest_discover_tests(install_tests TEST_FILTER "-*Xvfb*" PROPERTIES LABELS install TIMEOUT ${SLERPVIZ_TIMEOUT_300}
                     DISCOVERY_TIMEOUT 30)
gtest_discover_tests(install_tests TEST_FILTER "*Xvfb*" PROPERTIES LABELS install TIMEOUT ${SLERPVIZ_TIMEOUT_120} RUN_SERIAL TRUE
                     DISCOVERY_TIMEOUT 30)
