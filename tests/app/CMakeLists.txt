# App and UI tests. Label "ui": the panels driven through a backend-less ImGui context (no display,
# no GL). Label "app": the real window under Xvfb (xvfb-run); on CI (CI=true) a missing xvfb-run is
# a failure, elsewhere a skip.

add_executable(slerpviz_ui_tests ui_panels_test.cpp ui_keyframes_test.cpp ui_layout_test.cpp ui_presenter_test.cpp
  ui_text_test.cpp ui_clicker_test.cpp)
target_link_libraries(slerpviz_ui_tests PRIVATE slerpviz_ui GTest::gtest_main slerpviz_warnings)
# The keyframe tests compare the window's CSV export with `slerpviz sample` and load the lessons.
target_compile_definitions(slerpviz_ui_tests PRIVATE
  SLERPVIZ_EXE="$<TARGET_FILE:slerpviz>"
  SLERPVIZ_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(slerpviz_ui_tests slerpviz)
gtest_discover_tests(slerpviz_ui_tests PROPERTIES LABELS ui TIMEOUT ${SLERPVIZ_TIMEOUT_60} DISCOVERY_TIMEOUT 30)

# ImGuiDrawDiff alone: what changed between two ImGui frames, and drawing within a rectangle.
add_executable(imgui_diff_tests imgui_diff_test.cpp)
target_link_libraries(imgui_diff_tests PRIVATE slerpviz_imgui_diff PkgConfig::IMGUI GTest::gtest_main slerpviz_warnings)
gtest_discover_tests(imgui_diff_tests PROPERTIES LABELS ui TIMEOUT ${SLERPVIZ_TIMEOUT_30} DISCOVERY_TIMEOUT 30)

# The window tests tap keys through XTest on the window's Xvfb (libxtst-dev in .ci/deps.sh).
pkg_check_modules(APPTEST_X11 REQUIRED IMPORTED_TARGET x11 xtst)

add_executable(slerpviz_app_tests app_window_test.cpp)
target_link_libraries(slerpviz_app_tests PRIVATE slerpviz_test_support slerpviz_frame slerpviz_scene slerpviz_output PkgConfig::STB
                      PkgConfig::APPTEST_X11 GTest::gtest_main slerpviz_warnings)
target_compile_definitions(slerpviz_app_tests PRIVATE
  SLERPVIZ_EXE="$<TARGET_FILE:slerpviz>"
  SLERPVIZ_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(slerpviz_app_tests slerpviz)
# One Xvfb per test process; RUN_SERIAL keeps two servers from racing for a display number on
# the shared 2-core machines and keeps the timings of the other tests honest.
gtest_discover_tests(slerpviz_app_tests PROPERTIES LABELS app TIMEOUT ${SLERPVIZ_TIMEOUT_120} RUN_SERIAL TRUE
                     DISCOVERY_TIMEOUT 30)

# Where the window's S key saves (app/window_settings.cpp, GLFW-free): XDG's pictures folder.
add_executable(window_settings_tests window_settings_test.cpp
               ${PROJECT_SOURCE_DIR}/app/window_settings.cpp)
target_include_directories(window_settings_tests PRIVATE ${PROJECT_SOURCE_DIR}/app)
target_link_libraries(window_settings_tests PRIVATE slerpviz_scene GTest::gtest_main slerpviz_warnings)
gtest_discover_tests(window_settings_tests PROPERTIES LABELS ui TIMEOUT ${SLERPVIZ_TIMEOUT_30} DISCOVERY_TIMEOUT 30)
