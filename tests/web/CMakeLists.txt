# The web build in a real browser (label "web"): the site built by emscripten (fixture web_site,
# build_site.sh), served on 127.0.0.1 and driven in headless Chromium by web_test.mjs, compared
# with this tree's `slerpviz render`. Skipped (77) without emscripten or chromium, failed in CI.
add_test(NAME web_site COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/build_site.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(web_site PROPERTIES FIXTURES_SETUP web LABELS web TIMEOUT ${SLERPVIZ_TIMEOUT_1800}
                     SKIP_RETURN_CODE 77)
find_program(NODE_EXECUTABLE node)
if(NODE_EXECUTABLE)
  add_test(NAME web_page
           COMMAND ${NODE_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/web_test.mjs
                   ${PROJECT_SOURCE_DIR}/build/web/site $<TARGET_FILE:slerpviz> ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/pictures ${PROJECT_SOURCE_DIR}/build/web/node/node_modules)
  set_tests_properties(web_page PROPERTIES FIXTURES_REQUIRED web LABELS web TIMEOUT ${SLERPVIZ_TIMEOUT_600}
                       SKIP_RETURN_CODE 77)
endif()
