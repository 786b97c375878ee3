cmake_minimum_required(VERSION 3.25)
project(slerpviz VERSION 0.1.0 LANGUAGES C CXX)

# Layers, arrows pointing one way: io (files, messages) and core (math) <- scene (state + files)
# <- render (frame: what is drawn, no GL; render: GL) <- ui (ImGui panels) <- context (headless GL
# contexts), output (image files, videos) and headless (the panels over a headless frame) <- app
# (window, CLI).
option(SLERPVIZ_WITH_GL "Build renderer, headless renderer and app (off: core and its tests only)" ON)
option(SLERPVIZ_BUILD_TESTS "Build the tests" ON)
# The benchmarks (Google Benchmark, Debian: libbenchmark-dev): AUTO builds them when it is found,
# so that a plain configure needs nothing extra; ON insists; OFF leaves them out.
set(SLERPVIZ_BUILD_BENCHMARKS AUTO CACHE STRING "Benchmarks: AUTO (built when Google Benchmark is found), ON or OFF")
set_property(CACHE SLERPVIZ_BUILD_BENCHMARKS PROPERTY STRINGS AUTO ON OFF)
option(SLERPVIZ_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(SLERPVIZ_WERROR "Warnings are errors (presets ci and web)" OFF)
# The OSMesa headless backend (dlopened at run time, the fallback after EGL): AUTO builds it in
# when libOSMesa is on the build machine (Mesa 25.1 dropped it: EGL only there), ON insists, OFF
# leaves it out.
set(SLERPVIZ_WITH_OSMESA AUTO CACHE STRING "OSMesa headless backend: AUTO (built when libOSMesa is found), ON or OFF")
set_property(CACHE SLERPVIZ_WITH_OSMESA PROPERTY STRINGS AUTO ON OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

# Warnings for our own targets only (third-party headers come in as SYSTEM).
add_library(slerpviz_warnings INTERFACE)
target_compile_options(slerpviz_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow)
if(SLERPVIZ_WERROR)
  target_compile_options(slerpviz_warnings INTERFACE -Werror)
endif()

# Sanitizers for the whole build (preset "asan").
set(SLERPVIZ_SANITIZE "" CACHE STRING "e.g. address,undefined")
if(SLERPVIZ_SANITIZE)
  add_compile_options(-fsanitize=${SLERPVIZ_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=${SLERPVIZ_SANITIZE})
endif()

include(GNUInstallDirs) # before src/io: the data folder is found relative to the installed executable

# The web build (preset "web") has its own short list of parts: cmake/Web.cmake.
if(EMSCRIPTEN)
  include(cmake/Web.cmake)
  return()
endif()

find_package(glm REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

# The pkg-config packages, each looked up once here for every target that uses it (GLOBAL).
if(SLERPVIZ_WITH_GL OR SLERPVIZ_FUZZ)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(STB REQUIRED IMPORTED_TARGET GLOBAL stb)     # libstb-dev: JPEG out, PNG in, TrueType
  pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET GLOBAL imgui) # libimgui-dev 1.86
endif()
if(SLERPVIZ_WITH_GL)
  pkg_check_modules(DEFLATE REQUIRED IMPORTED_TARGET GLOBAL libdeflate) # the PNG encoder's checksums
endif()

add_subdirectory(src/io)
add_subdirectory(src/core)
add_subdirectory(src/motion)
add_subdirectory(src/scene)
add_subdirectory(src/font)

if(SLERPVIZ_WITH_GL)
  find_package(glfw3 3.3 REQUIRED)
  include(cmake/Glad.cmake)
  set(SLERPVIZ_HAVE_OSMESA OFF) # what src/context and the tests read
  if(NOT SLERPVIZ_WITH_OSMESA STREQUAL "OFF")
    # The run-time library is enough (it is dlopened): no header, no link.
    find_library(SLERPVIZ_OSMESA_LIBRARY NAMES libOSMesa.so.8 OSMesa)
    if(SLERPVIZ_OSMESA_LIBRARY)
      set(SLERPVIZ_HAVE_OSMESA ON)
    elseif(SLERPVIZ_WITH_OSMESA STREQUAL "ON")
      message(FATAL_ERROR "SLERPVIZ_WITH_OSMESA=ON but no libOSMesa was found (Debian: libosmesa6; Mesa 25.1 and later have none: use AUTO or OFF)")
    endif()
  endif()
  message(STATUS "slerpviz: OSMesa backend ${SLERPVIZ_HAVE_OSMESA} (SLERPVIZ_WITH_OSMESA=${SLERPVIZ_WITH_OSMESA})")
  add_subdirectory(src/render)
  add_subdirectory(src/ui)
  add_subdirectory(src/context)
  add_subdirectory(src/output)
  add_subdirectory(src/headless)
endif()

add_subdirectory(app)

if(SLERPVIZ_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

include(cmake/Install.cmake)
