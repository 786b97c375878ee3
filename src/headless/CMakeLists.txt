# The headless picture: the window's ImGui panels drawn over a headless frame (the overlay, with
# the window's ImGui renderer, render/imgui_draw_gl.hpp), and frame sequences that redraw only
# what changed.
add_library(slerpviz_headless STATIC
  frame_sequence.cpp
  imgui_overlay.cpp)
target_include_directories(slerpviz_headless PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(slerpviz_headless
  PUBLIC slerpviz_render slerpviz_ui slerpviz_context glad_gl
  PRIVATE PkgConfig::IMGUI slerpviz_warnings)
