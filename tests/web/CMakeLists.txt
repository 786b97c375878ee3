# The web build in a real browser (label "web"): the site built by emscripten (./test.sh builds it
# and the browser driver first: tests/web/build_site.sh), served on 127.0.0.1 and driven in
# headless Chromium by web_test.mjs, compared with this tree's `slerpviz render`. Skipped (77)
# when the site or chromium is missing, failed in CI.
find_program(NODE_EXECUTABLE node)
if(NODE_EXECUTABLE)
  add_test(NAME web_page
           COMMAND ${NODE_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/web_test.mjs
                   ${PROJECT_SOURCE_DIR}/build/web/site $<TARGET_FILE:slerpviz> ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/pictures ${PROJECT_SOURCE_DIR}/build/web/node/node_modules)
  set_tests_properties(web_page PROPERTIES LABELS web TIMEOUT ${SLERPVIZ_TIMEOUT_600}
                       SKIP_RETURN_CODE 77)
endif()
