# The ImGui panels: they edit SceneState and UiState and call ImGui widgets only (no GLFW, no GL),
# so the window and the headless renderer draw the same panels.
add_library(slerpviz_ui STATIC panels.cpp readouts.cpp style.cpp arcball.cpp ui_common.cpp
            key_editor.cpp keyframes.cpp presenter.cpp shortcuts.cpp
            presenter_screen.cpp)
target_include_directories(slerpviz_ui PUBLIC ${PROJECT_SOURCE_DIR}/src)
# ImGui's headers are third-party: SYSTEM keeps our warning flags off them.
get_target_property(_imgui_inc PkgConfig::IMGUI INTERFACE_INCLUDE_DIRECTORIES)
target_include_directories(slerpviz_ui SYSTEM PUBLIC ${_imgui_inc})
target_link_libraries(slerpviz_ui PUBLIC PkgConfig::IMGUI slerpviz_scene slerpviz_core slerpviz_frame
                      PRIVATE slerpviz_font_check slerpviz_warnings)
