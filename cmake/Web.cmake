# The web build (preset "web", emscripten's toolchain): the same core, scene, renderer and ImGui
# panels compiled to WebAssembly with WebGL 2, in a static site (index.html, slerpviz.js,
# slerpviz.wasm, slerpviz.data). Only Debian's packages: emscripten, the header-only libraries
# from /usr/include (glm, nlohmann-json, stb, tinyobjloader, CLI11), and the sources of Dear ImGui
# and libdeflate from Debian's source packages of the installed versions
# (cmake/fetch_debian_source.sh, a build step).

# Host headers: one folder of links to exactly the header-only libraries we use, never all of
# /usr/include (whose libc headers are the host's, not emscripten's).
set(_host ${CMAKE_BINARY_DIR}/host-headers)
file(MAKE_DIRECTORY ${_host})
foreach(_h glm nlohmann stb tiny_obj_loader.h CLI)
  if(NOT EXISTS /usr/include/${_h})
    message(FATAL_ERROR "web build: /usr/include/${_h} is missing (run ./.ci/deps.sh)")
  endif()
  file(CREATE_LINK /usr/include/${_h} ${_host}/${_h} SYMBOLIC)
endforeach()

add_library(glm::glm INTERFACE IMPORTED)
target_include_directories(glm::glm SYSTEM INTERFACE ${_host})
add_library(nlohmann_json::nlohmann_json INTERFACE IMPORTED)
target_include_directories(nlohmann_json::nlohmann_json SYSTEM INTERFACE ${_host})
add_library(CLI11::CLI11 INTERFACE IMPORTED)
target_include_directories(CLI11::CLI11 SYSTEM INTERFACE ${_host})
# stb's code comes from Debian's libstb on the desktop; here the headers' implementations.
file(WRITE ${CMAKE_BINARY_DIR}/stb_impl.c
     "#define STB_IMAGE_WRITE_IMPLEMENTATION\n#include <stb_image_write.h>\n"
     "#define STB_TRUETYPE_IMPLEMENTATION\n#include <stb_truetype.h>\n")
add_library(web_stb STATIC ${CMAKE_BINARY_DIR}/stb_impl.c)
target_include_directories(web_stb SYSTEM PUBLIC ${_host}/stb)
add_library(PkgConfig::STB ALIAS web_stb)
# tinyobjloader's Debian library is x86 code: its single header is compiled here instead.
file(WRITE ${CMAKE_BINARY_DIR}/tinyobjloader_impl.cpp
     "#define TINYOBJLOADER_IMPLEMENTATION\n#include <tiny_obj_loader.h>\n")
add_library(web_tinyobjloader STATIC ${CMAKE_BINARY_DIR}/tinyobjloader_impl.cpp)
target_include_directories(web_tinyobjloader SYSTEM PUBLIC ${_host})
add_library(tinyobjloader::tinyobjloader ALIAS web_tinyobjloader)

# Dear ImGui from source: core, the C++ string helpers and the GLFW backend (emscripten's own GLFW
# library). Its draw lists are drawn by the project's own renderer (src/render/imgui_draw_gl).
set(_imgui ${CMAKE_BINARY_DIR}/imgui-source/src)
set(_imgui_sources
  ${_imgui}/imgui.cpp ${_imgui}/imgui_draw.cpp ${_imgui}/imgui_tables.cpp ${_imgui}/imgui_widgets.cpp
  ${_imgui}/misc/cpp/imgui_stdlib.cpp
  ${_imgui}/backends/imgui_impl_glfw.cpp)
add_custom_command(
  OUTPUT ${_imgui_sources}
  COMMAND ${PROJECT_SOURCE_DIR}/cmake/fetch_debian_source.sh libimgui-dev
          backends/imgui_impl_glfw.cpp ${CMAKE_BINARY_DIR}/imgui-source
  DEPENDS ${PROJECT_SOURCE_DIR}/cmake/fetch_debian_source.sh
  COMMENT "Dear ImGui: apt-get source imgui (Debian's source package, the installed version)"
  VERBATIM)
add_library(web_imgui STATIC ${_imgui_sources})
# The headers are where libimgui-dev puts them (<imgui.h>, <backends/...>, <imgui_stdlib.h>).
target_include_directories(web_imgui SYSTEM PUBLIC ${_imgui} ${_imgui}/misc/cpp)
add_library(PkgConfig::IMGUI ALIAS web_imgui)

# libdeflate's checksums (the PNG encoder's CRC-32 and Adler-32; src/output/png.cpp).
set(_deflate ${CMAKE_BINARY_DIR}/libdeflate-source/src)
set(_deflate_sources ${_deflate}/lib/adler32.c ${_deflate}/lib/crc32.c ${_deflate}/lib/utils.c)
add_custom_command(
  OUTPUT ${_deflate_sources}
  COMMAND ${PROJECT_SOURCE_DIR}/cmake/fetch_debian_source.sh libdeflate-dev lib/crc32.c
          ${CMAKE_BINARY_DIR}/libdeflate-source
  DEPENDS ${PROJECT_SOURCE_DIR}/cmake/fetch_debian_source.sh
  COMMENT "libdeflate: apt-get source libdeflate (Debian's source package, the installed version)"
  VERBATIM)
add_library(web_libdeflate STATIC ${_deflate_sources})
target_include_directories(web_libdeflate SYSTEM PUBLIC ${_deflate})
add_library(PkgConfig::DEFLATE ALIAS web_libdeflate)

# The GL API the renderer calls: WebGL 2 through emscripten's <GLES3/gl3.h>, no loader.
add_library(slerpviz_gl_api INTERFACE)

# C++ exceptions are how the renderer and the file readers report failures: keep them on.
add_compile_options(-fexceptions)
add_link_options(-fexceptions)

add_subdirectory(src/io)
add_subdirectory(src/core)
add_subdirectory(src/scene)
add_subdirectory(src/font)
add_subdirectory(src/render)
add_subdirectory(src/ui)
add_subdirectory(app/web)
