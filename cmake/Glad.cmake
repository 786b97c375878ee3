# glad 2 loaders generated at build time by Debian's `glad` CLI (python3-glad). --reproducible
# makes it use the bundled Khronos XML instead of downloading the latest: no network at build time.
find_program(GLAD_EXECUTABLE glad REQUIRED)

function(slerpviz_glad target api header source)
  set(out ${CMAKE_BINARY_DIR}/glad/${target})
  add_custom_command(
    OUTPUT ${out}/src/${source} ${out}/include/glad/${header}
    COMMAND ${GLAD_EXECUTABLE} --api ${api} --out-path ${out} --reproducible --quiet c
    COMMENT "glad: generating ${api} loader"
    VERBATIM)
  add_library(${target} STATIC ${out}/src/${source})
  target_include_directories(${target} SYSTEM PUBLIC ${out}/include)
  target_link_libraries(${target} PUBLIC ${CMAKE_DL_LIBS})
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()

slerpviz_glad(glad_gl "gl:core=3.3" gl.h gl.c)
slerpviz_glad(glad_egl "egl=1.5" egl.h egl.c)

# The GL API the renderer calls (the web build's is WebGL 2, with no loader: cmake/Web.cmake).
add_library(slerpviz_gl_api INTERFACE)
target_link_libraries(slerpviz_gl_api INTERFACE glad_gl)
