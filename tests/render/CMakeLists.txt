# GL tests of the renderer and the headless renderer. One context per test process (gl_env.cpp);
# the GL tests run twice, under EGL and under OSMesa (where it is built in: SLERPVIZ_WITH_OSMESA),
# so that both paths stay working. On CI (CI=true) a missing context is a failure, not a skip.

add_executable(render_gl_tests gl_env.cpp damage_test.cpp geometry_test.cpp golden_test.cpp imgui_draw_gl_test.cpp line_mesh_test.cpp raw_readback_test.cpp renderer_test.cpp s3_view_test.cpp small_sizes_test.cpp
               sequence_render_test.cpp)
target_link_libraries(render_gl_tests PRIVATE slerpviz_headless slerpviz_output slerpviz_render slerpviz_scene GTest::gtest_main
                      PkgConfig::STB PkgConfig::DEFLATE slerpviz_test_support slerpviz_warnings)
target_compile_definitions(render_gl_tests PRIVATE
  SLERPVIZ_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/golden"
  SLERPVIZ_TEST_OUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/golden-out"
  SLERPVIZ_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set(_backends egl)
if(SLERPVIZ_HAVE_OSMESA)
  list(APPEND _backends osmesa)
endif()
foreach(backend ${_backends})
  add_test(NAME render_gl_${backend} COMMAND render_gl_tests)
  set_tests_properties(render_gl_${backend} PROPERTIES
    ENVIRONMENT "SLERPVIZ_TEST_BACKEND=${backend}" LABELS "gl;golden" TIMEOUT ${SLERPVIZ_TIMEOUT_300}
    # Skipped tests (no context, off CI) show as skipped, not passed (tests/support/skip_report.hpp).
    SKIP_REGULAR_EXPRESSION "SLERPVIZ_TESTS_SKIPPED")
endforeach()

add_executable(render_cli_tests render_cli_test.cpp render_output_test.cpp)
target_link_libraries(render_cli_tests PRIVATE slerpviz_test_support slerpviz_core GTest::gtest_main PkgConfig::STB
                      slerpviz_warnings)
target_compile_definitions(render_cli_tests PRIVATE SLERPVIZ_EXE="$<TARGET_FILE:slerpviz>"
  SLERPVIZ_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SLERPVIZ_HAVE_OSMESA=$<BOOL:${SLERPVIZ_HAVE_OSMESA}>)
add_dependencies(render_cli_tests slerpviz)
gtest_discover_tests(render_cli_tests PROPERTIES LABELS gl TIMEOUT ${SLERPVIZ_TIMEOUT_120})

# The PNG encoder's deflater (no GL): decoded by stb_image's and libdeflate's inflate.
add_executable(row_deflate_tests row_deflate_test.cpp)
target_link_libraries(row_deflate_tests PRIVATE slerpviz_output GTest::gtest_main PkgConfig::STB PkgConfig::DEFLATE
                      slerpviz_warnings)
gtest_discover_tests(row_deflate_tests PROPERTIES LABELS output TIMEOUT ${SLERPVIZ_TIMEOUT_120})

# FrameWriter alone (no GL): names, failures, recycled images, partial re-encoding.
add_executable(frame_writer_tests frame_writer_test.cpp)
target_link_libraries(frame_writer_tests PRIVATE slerpviz_output GTest::gtest_main PkgConfig::STB slerpviz_warnings)
gtest_discover_tests(frame_writer_tests PROPERTIES LABELS output TIMEOUT ${SLERPVIZ_TIMEOUT_60} DISCOVERY_TIMEOUT 30)

# ProgramPipe alone (what render hands ffmpeg its frames through): POSIX programs stand in for
# ffmpeg.
add_executable(program_pipe_tests program_pipe_test.cpp)
target_link_libraries(program_pipe_tests PRIVATE slerpviz_output GTest::gtest_main slerpviz_warnings)
gtest_discover_tests(program_pipe_tests PROPERTIES LABELS cli TIMEOUT ${SLERPVIZ_TIMEOUT_60} DISCOVERY_TIMEOUT 30)

# The band of numbers as laid out (no GL): the shipped decks' caption numbers on screen, whole.
add_executable(band_layout_tests band_layout_test.cpp)
target_link_libraries(band_layout_tests PRIVATE slerpviz_frame slerpviz_scene GTest::gtest_main slerpviz_warnings)
target_compile_definitions(band_layout_tests PRIVATE SLERPVIZ_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(band_layout_tests PROPERTIES LABELS ui TIMEOUT ${SLERPVIZ_TIMEOUT_60} DISCOVERY_TIMEOUT 30)

# The band's capitals and the graph's labels measured in `render`'s image (the built executable).
add_executable(band_render_tests band_render_test.cpp)
target_link_libraries(band_render_tests PRIVATE slerpviz_frame slerpviz_scene slerpviz_test_support GTest::gtest_main
                      PkgConfig::STB slerpviz_warnings)
target_compile_definitions(band_render_tests PRIVATE SLERPVIZ_EXE="$<TARGET_FILE:slerpviz>"
  SLERPVIZ_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(band_render_tests slerpviz)
gtest_discover_tests(band_render_tests PROPERTIES LABELS gl TIMEOUT ${SLERPVIZ_TIMEOUT_120})

# `render --theme`: light background and dark text (the built executable, a PNG decoded here).
add_executable(theme_render_tests theme_render_test.cpp)
target_link_libraries(theme_render_tests PRIVATE slerpviz_test_support GTest::gtest_main PkgConfig::STB slerpviz_warnings)
target_compile_definitions(theme_render_tests PRIVATE SLERPVIZ_EXE="$<TARGET_FILE:slerpviz>"
  SLERPVIZ_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(theme_render_tests slerpviz)
gtest_discover_tests(theme_render_tests PROPERTIES LABELS gl TIMEOUT ${SLERPVIZ_TIMEOUT_120})

# The font: DejaVu Sans through fontconfig, its fallbacks and refusals (no GL). Label install: what
# a copy on another machine needs to find.
add_executable(font_lookup_tests font_lookup_test.cpp)
target_link_libraries(font_lookup_tests PRIVATE slerpviz_frame GTest::gtest_main slerpviz_warnings)
gtest_discover_tests(font_lookup_tests PROPERTIES LABELS install TIMEOUT ${SLERPVIZ_TIMEOUT_60} DISCOVERY_TIMEOUT 30)

# The font check against 24 seeded corruptions of DejaVu Sans: refused, or baked by both stb
# copies (the renderer's and ImGui's) without a crash (no GL).
add_executable(font_check_tests font_check_test.cpp)
target_link_libraries(font_check_tests PRIVATE slerpviz_font_check slerpviz_frame PkgConfig::IMGUI
                      GTest::gtest_main slerpviz_warnings)
target_include_directories(font_check_tests SYSTEM PRIVATE ${_render_imgui_inc})
gtest_discover_tests(font_check_tests PROPERTIES LABELS hardening TIMEOUT ${SLERPVIZ_TIMEOUT_60} DISCOVERY_TIMEOUT 30)

# README's command-line examples run as written (label gl: render needs a context).
add_executable(readme_examples_tests readme_examples_test.cpp)
target_link_libraries(readme_examples_tests PRIVATE slerpviz_test_support GTest::gtest_main slerpviz_warnings)
target_compile_definitions(readme_examples_tests PRIVATE SLERPVIZ_EXE="$<TARGET_FILE:slerpviz>"
  SLERPVIZ_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(readme_examples_tests slerpviz)
gtest_discover_tests(readme_examples_tests PROPERTIES LABELS gl TIMEOUT ${SLERPVIZ_TIMEOUT_120})
