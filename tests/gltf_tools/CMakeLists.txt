# Real glTF tools on slerpviz export's files (label tools): the Khronos glTF-Validator and
# three.js's AnimationMixer in node (check_export.mjs), installed by tests/gltf_tools/install.sh
# from the committed lock file (./test.sh runs it). Skipped (77) when they are not installed,
# failed in CI.
find_program(SLERPVIZ_NODE node)
if(SLERPVIZ_NODE)
  add_test(NAME gltf_tools_export
           COMMAND ${SLERPVIZ_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/check_export.mjs $<TARGET_FILE:slerpviz>
                   ${PROJECT_BINARY_DIR}/tests/motion/generated/zxy.bvh ${CMAKE_CURRENT_BINARY_DIR}/scratch
                   ${PROJECT_SOURCE_DIR}/build/gltf_tools/node_modules)
  set_tests_properties(gltf_tools_export PROPERTIES LABELS tools TIMEOUT ${SLERPVIZ_TIMEOUT_60}
                       SKIP_RETURN_CODE 77)
endif()
