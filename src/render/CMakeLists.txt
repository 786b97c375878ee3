# The scene renderer, in two targets.
# slerpviz_frame: what a frame shows, computed without GL: the layout, the camera, the palette, the
# frame's items (frame.cpp; its S^3 view in s3_view.cpp), damage, line meshes, the model, text
# layout and the font, the image read back. The panels (src/ui) and the GL-free tests use it
# alone: they do not link glad.
# The web build (cmake/Web.cmake) makes these targets itself and has no fontconfig.
if(NOT EMSCRIPTEN)
  find_package(tinyobjloader REQUIRED)
  find_package(Fontconfig REQUIRED)
endif()

add_library(slerpviz_frame STATIC
  frame.cpp
  s3_view.cpp
  layout.cpp
  damage.cpp
  line_mesh.cpp
  model.cpp
  text.cpp
  font_lookup.cpp
  image.cpp)
target_include_directories(slerpviz_frame PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(slerpviz_frame
  PUBLIC slerpviz_scene slerpviz_core
  PRIVATE slerpviz_font_check tinyobjloader::tinyobjloader PkgConfig::STB slerpviz_warnings)
if(TARGET Fontconfig::Fontconfig)
  target_link_libraries(slerpviz_frame PRIVATE Fontconfig::Fontconfig)
  target_compile_definitions(slerpviz_frame PRIVATE SLERPVIZ_HAVE_FONTCONFIG)
endif()

# slerpviz_imgui_diff: where two frames' ImGui draw data differ, and drawing one only inside a
# rectangle (imgui_diff), which lets the window and headless sequences redraw the panels only
# where they changed. ImGui's types, no GL.
add_library(slerpviz_imgui_diff STATIC imgui_diff.cpp)
target_include_directories(slerpviz_imgui_diff PUBLIC ${PROJECT_SOURCE_DIR}/src)
# ImGui's headers are third-party: SYSTEM keeps our warning flags off them.
get_target_property(_render_imgui_inc PkgConfig::IMGUI INTERFACE_INCLUDE_DIRECTORIES)
target_include_directories(slerpviz_imgui_diff SYSTEM PRIVATE ${_render_imgui_inc})
target_link_libraries(slerpviz_imgui_diff
  PUBLIC slerpviz_frame
  PRIVATE PkgConfig::IMGUI slerpviz_warnings)

# slerpviz_render: GL 3.3 core through glad (WebGL 2 in the web build: gl_api.hpp). Draws a frame
# into the bound framebuffer, or into an offscreen target; no context or window here; and ImGui's
# draw data drawn through it (imgui_draw_gl, for the window and the headless overlay alike).
add_library(slerpviz_render STATIC
  gl_util.cpp
  shader.cpp
  renderer.cpp
  offscreen.cpp
  imgui_draw_gl.cpp)
target_include_directories(slerpviz_render PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_include_directories(slerpviz_render SYSTEM PRIVATE ${_render_imgui_inc})
target_link_libraries(slerpviz_render
  PUBLIC slerpviz_frame slerpviz_imgui_diff slerpviz_gl_api
  PRIVATE PkgConfig::IMGUI slerpviz_warnings)
