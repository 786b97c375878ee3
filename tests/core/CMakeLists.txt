# Pure tests of the core (and the scene file, which needs nothing else): seeded sweeps and edge
# cases, float and double. Label "core"; `ctest -L core` runs them in seconds.
add_executable(slerpviz_core_tests
  interpolate_test.cpp
  edge_cases_test.cpp
  measures_test.cpp
  edges_test.cpp
  quat_functions_test.cpp
  rotation_test.cpp
  readme_rotations_test.cpp
  schema_agreement_test.cpp
  sequence_test.cpp
  scene_io_test.cpp
  deck_test.cpp
  number_band_test.cpp
  presets_test.cpp
  stereographic_test.cpp
  parse_number_test.cpp
  slerp_batch_test.cpp)
target_link_libraries(slerpviz_core_tests PRIVATE slerpviz_core slerpviz_scene GTest::gtest_main
                      slerpviz_warnings)
# The presets test loads every lesson in assets/lessons; the README test reads the rotation forms'
# table ("Rotations as text").
target_compile_definitions(slerpviz_core_tests PRIVATE SLERPVIZ_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           SLERPVIZ_README_PATH="${PROJECT_SOURCE_DIR}/README.md")
gtest_discover_tests(slerpviz_core_tests
  PROPERTIES LABELS core TIMEOUT ${SLERPVIZ_TIMEOUT_60}
  DISCOVERY_TIMEOUT 30)
