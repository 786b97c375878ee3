# The slerpviz executable: subcommands sample (core only), render (headless) and the window.
find_package(CLI11 REQUIRED)

add_library(slerpviz_cli STATIC cli_common.cpp scene_flags.cpp sample_command.cpp
            report_command.cpp motion_command.cpp)
target_include_directories(slerpviz_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(slerpviz_cli PUBLIC SLERPVIZ_VERSION="${PROJECT_VERSION}")
target_link_libraries(slerpviz_cli PUBLIC slerpviz_core slerpviz_scene slerpviz_motion CLI11::CLI11
                      PRIVATE slerpviz_warnings)

add_executable(slerpviz main.cpp)
target_link_libraries(slerpviz PRIVATE slerpviz_cli slerpviz_warnings)

if(SLERPVIZ_WITH_GL)
  target_sources(slerpviz PRIVATE frame_pattern.cpp output_format.cpp progress.cpp
                 render_command.cpp window_command.cpp window_platform_desktop.cpp
                 window_loop.cpp window_input.cpp window_presenter_screen.cpp
                 window_canvas.cpp window_settings.cpp)
  target_link_libraries(slerpviz PRIVATE slerpviz_render slerpviz_headless slerpviz_ui
                        slerpviz_context slerpviz_output glfw)
else()
  target_sources(slerpviz PRIVATE no_gl_commands.cpp)
endif()
