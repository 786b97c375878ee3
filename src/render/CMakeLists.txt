# The scene renderer: GL 3.3 core through glad. Draws into the bound framebuffer; no context,
# window or ImGui here. frame/camera/palette/model/text/line_mesh/damage are GL-free (tests use them directly).
find_package(tinyobjloader REQUIRED)
find_package(Fontconfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)

add_library(slerpviz_render STATIC
  frame.cpp
  layout.cpp
  damage.cpp
  line_mesh.cpp
  model.cpp
  text.cpp
  font_lookup.cpp
  gl_util.cpp
  shader.cpp
  renderer.cpp)
target_include_directories(slerpviz_render PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(slerpviz_render
  PUBLIC slerpviz_scene slerpviz_core glad_gl
  PRIVATE tinyobjloader::tinyobjloader PkgConfig::STB Fontconfig::Fontconfig slerpviz_warnings)
