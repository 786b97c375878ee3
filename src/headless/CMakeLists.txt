# Headless GL contexts (EGL, OSMesa; both dlopened, never GLFW), the offscreen target, PNG and
# JPEG writing (and its worker threads for sequences) and the ImGui overlay of headless images.
# libdeflate: the PNG encoder's CRC-32 and Adler-32 (Debian: libdeflate-dev).
pkg_check_modules(HDEFLATE REQUIRED IMPORTED_TARGET libdeflate)
# libstb (Debian: libstb-dev): stb_image_write's JPEG encoder.
pkg_check_modules(HSTB REQUIRED IMPORTED_TARGET stb)
find_package(Threads REQUIRED)
add_library(slerpviz_headless STATIC
  context.cpp
  backends.cpp
  offscreen.cpp
  png.cpp
  image_file.cpp
  row_deflate.cpp
  frame_writer.cpp
  frame_sequence.cpp
  imgui_overlay.cpp
  imgui_diff.cpp
  imgui_draw_gl.cpp)
target_include_directories(slerpviz_headless PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(slerpviz_headless
  PUBLIC slerpviz_render slerpviz_ui glad_gl Threads::Threads
  PRIVATE glad_egl PkgConfig::HDEFLATE PkgConfig::HSTB PkgConfig::IMGUI slerpviz_warnings
          ${CMAKE_DL_LIBS})
