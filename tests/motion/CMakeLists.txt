# The motion module: BVH and glTF readers, keyframe reduction. Pure (no GL): label core. The
# motions with known rotations are the generator's (assets/make_motion.py), written at build time.
find_program(SLERPVIZ_MOTION_PYTHON3 python3 REQUIRED)
set(_motion_dir ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_custom_command(
  OUTPUT ${_motion_dir}/truth.json
  COMMAND ${SLERPVIZ_MOTION_PYTHON3} ${PROJECT_SOURCE_DIR}/assets/make_motion.py ${_motion_dir}
  DEPENDS ${PROJECT_SOURCE_DIR}/assets/make_motion.py
  COMMENT "Generating the test motions (assets/make_motion.py)")
add_custom_target(slerpviz_test_motions DEPENDS ${_motion_dir}/truth.json)

add_executable(slerpviz_motion_tests bvh_reader_test.cpp reduction_test.cpp motion_files_test.cpp
               export_test.cpp)
target_link_libraries(slerpviz_motion_tests PRIVATE slerpviz_motion nlohmann_json::nlohmann_json
                      GTest::gtest_main slerpviz_warnings)
target_compile_definitions(slerpviz_motion_tests PRIVATE SLERPVIZ_MOTION_DIR="${_motion_dir}")
target_include_directories(slerpviz_motion_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/core)
add_dependencies(slerpviz_motion_tests slerpviz_test_motions)
gtest_discover_tests(slerpviz_motion_tests
  PROPERTIES LABELS core TIMEOUT ${SLERPVIZ_TIMEOUT_60}
  DISCOVERY_TIMEOUT 30)
