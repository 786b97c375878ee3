# The JSON Schemas of assets/schema/ against every JSON file shipped in assets/ and the cases in
# good/, bad/ and loader_only/ here (validate.py; the loader's side of the same cases is
# SchemaAgreement.* in tests/core). Needs python3 and python3-jsonschema (.ci/deps.sh); without
# them the test fails with a message saying so, never skips. Debian's python3 first: that is
# where deps.sh installs the module.
find_program(SLERPVIZ_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT SLERPVIZ_PYTHON3)
  find_program(SLERPVIZ_PYTHON3 python3)
endif()
if(NOT SLERPVIZ_PYTHON3)
  set(SLERPVIZ_PYTHON3 python3)
endif()
add_test(NAME schema_validate
         COMMAND ${SLERPVIZ_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/validate.py
                 ${PROJECT_SOURCE_DIR}/assets/schema ${PROJECT_SOURCE_DIR}/assets
                 ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(schema_validate PROPERTIES LABELS schema TIMEOUT ${SLERPVIZ_TIMEOUT_60})
