# Headless GL contexts (EGL, OSMesa; both dlopened, never GLFW), the offscreen target, PNG
# writing and the ImGui overlay of headless images.
pkg_check_modules(HSTB REQUIRED IMPORTED_TARGET stb)
add_library(slerpviz_headless STATIC
  context.cpp
  backends.cpp
  offscreen.cpp
  png.cpp
  imgui_overlay.cpp
  imgui_draw_gl.cpp)
target_include_directories(slerpviz_headless PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(slerpviz_headless
  PUBLIC slerpviz_render slerpviz_ui glad_gl
  PRIVATE glad_egl PkgConfig::HSTB PkgConfig::IMGUI slerpviz_warnings ${CMAKE_DL_LIBS})
