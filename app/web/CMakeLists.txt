# The web page: the desktop window's code (its flags, loop, input and canvas, the panels, the
# renderer) with the browser's platform part (window_platform_web.cpp) in place of the desktop's,
# linked by emscripten into slerpviz.js + slerpviz.wasm, the data packed into slerpviz.data, and
# the page (index.html, page.js) beside them: build/web/site is a static site.
set(_app ${PROJECT_SOURCE_DIR}/app)
set(_site ${CMAKE_BINARY_DIR}/site)
add_executable(slerpviz_web
  web_main.cpp
  window_platform_web.cpp
  ${_app}/window_command.cpp
  ${_app}/window_loop.cpp
  ${_app}/window_input.cpp
  ${_app}/window_canvas.cpp
  ${_app}/window_settings.cpp
  ${_app}/cli_common.cpp
  ${_app}/scene_flags.cpp
  ${_app}/output_format.cpp
  # The screenshot's image file: the desktop's own PNG encoder (not the rest of src/output:
  # frame sequences, their threads and the ffmpeg pipe are the headless renderer's).
  ${PROJECT_SOURCE_DIR}/src/output/png.cpp
  ${PROJECT_SOURCE_DIR}/src/output/row_deflate.cpp
  ${PROJECT_SOURCE_DIR}/src/output/image_file.cpp)
target_include_directories(slerpviz_web PRIVATE ${_app} ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(slerpviz_web PRIVATE SLERPVIZ_VERSION="${PROJECT_VERSION}")
# EM_ASM's JavaScript names the arguments $0, $1, ...
# (per file: after the warning flags, which -Wpedantic would turn back on).
set_source_files_properties(web_main.cpp window_platform_web.cpp PROPERTIES
                            COMPILE_OPTIONS -Wno-dollar-in-identifier-extension)
target_link_libraries(slerpviz_web PRIVATE slerpviz_ui slerpviz_render slerpviz_scene slerpviz_core
                      slerpviz_io CLI11::CLI11 PkgConfig::STB PkgConfig::DEFLATE slerpviz_warnings)

# The data, where an installed copy has it (src/io/data_dir.hpp: ../share/slerpviz beside bin/):
# the shaders, the model, the lessons and decks, and the font (no fontconfig in a page).
set(_data /share/slerpviz)
set(_font /usr/share/fonts/truetype/dejavu/DejaVuSans.ttf)
if(NOT EXISTS ${_font})
  message(FATAL_ERROR "web build: ${_font} is missing (fonts-dejavu-core; run ./.ci/deps.sh)")
endif()
set(_exported _main _slerpviz_web_open _slerpviz_web_save _slerpviz_web_screenshot
              _slerpviz_web_scene _slerpviz_web_widget)
string(REPLACE ";" "," _exported "${_exported}")
target_link_options(slerpviz_web PRIVATE
  -sUSE_GLFW=3 -sMIN_WEBGL_VERSION=2 -sMAX_WEBGL_VERSION=2
  -sALLOW_MEMORY_GROWTH=1 -sINITIAL_MEMORY=64MB
  -sEXPORTED_FUNCTIONS=[${_exported}] -sEXPORTED_RUNTIME_METHODS=[ccall,FS,UTF8ToString]
  "SHELL:--preload-file ${PROJECT_SOURCE_DIR}/shaders@${_data}/shaders"
  "SHELL:--preload-file ${PROJECT_SOURCE_DIR}/assets/lessons@${_data}/lessons"
  "SHELL:--preload-file ${PROJECT_SOURCE_DIR}/assets/airplane.obj@${_data}/airplane.obj"
  "SHELL:--preload-file ${PROJECT_SOURCE_DIR}/assets/airplane.mtl@${_data}/airplane.mtl"
  "SHELL:--preload-file ${_font}@${_data}/fonts/DejaVuSans.ttf")
set_target_properties(slerpviz_web PROPERTIES
  OUTPUT_NAME slerpviz SUFFIX ".js" RUNTIME_OUTPUT_DIRECTORY ${_site})
# The packed data changes with any shader, lesson or model file.
file(GLOB _packed CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/shaders/* ${PROJECT_SOURCE_DIR}/assets/lessons/*)
set_property(TARGET slerpviz_web APPEND PROPERTY LINK_DEPENDS
             ${_packed} ${PROJECT_SOURCE_DIR}/assets/airplane.obj ${PROJECT_SOURCE_DIR}/assets/airplane.mtl)

# The page around it, copied at every build.
add_custom_command(TARGET slerpviz_web POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/index.html
          ${CMAKE_CURRENT_SOURCE_DIR}/page.js ${PROJECT_SOURCE_DIR}/assets/slerpviz.svg ${_site}
  VERBATIM)
