# Headless GL contexts: EGL (a GPU, or Mesa's llvmpipe through the surfaceless platform) and
# OSMesa, both dlopened, never GLFW; and the pin that keeps the GL libraries loaded.
add_library(slerpviz_context STATIC context.cpp backends.cpp)
target_include_directories(slerpviz_context PUBLIC ${PROJECT_SOURCE_DIR}/src)
# OSMesa built in or not (SLERPVIZ_WITH_OSMESA, top-level CMakeLists.txt). Private:
# headlessBackendBuilt() tells the others, so that their objects do not change with it.
target_compile_definitions(slerpviz_context PRIVATE SLERPVIZ_HAVE_OSMESA=$<BOOL:${SLERPVIZ_HAVE_OSMESA}>)
target_link_libraries(slerpviz_context
  PRIVATE glad_egl glad_gl slerpviz_warnings ${CMAKE_DL_LIBS})
