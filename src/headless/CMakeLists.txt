# The headless picture: the window's ImGui panels drawn over a headless frame (the overlay; the
# ImGui renderer, imgui_draw_gl, is the window's too), and frame sequences that redraw only what
# changed.
add_library(slerpviz_headless STATIC
  frame_sequence.cpp
  imgui_overlay.cpp
  imgui_draw_gl.cpp)
target_include_directories(slerpviz_headless PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(slerpviz_headless
  PUBLIC slerpviz_render slerpviz_ui slerpviz_context glad_gl
  PRIVATE PkgConfig::IMGUI slerpviz_warnings)
