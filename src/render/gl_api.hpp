// The GL API the renderer calls: desktop OpenGL 3.3 core through glad (loaded by whoever made
// the context current), or WebGL 2 (OpenGL ES 3.0) in the web build. The renderer keeps to the
// calls both have; the few that differ are named here once.
#pragma once

#ifdef __EMSCRIPTEN__
#include <GLES3/gl3.h>
#else
#include <glad/gl.h>
#endif

namespace slerpviz {

// The GLSL header every shader file gets in front of its text (the files hold no #version):
// GLSL 3.30 core on the desktop, GLSL ES 3.00 with its precision qualifiers on the web.
// kGlslVersion alone is what ImGui's OpenGL3 backend takes.
#ifdef __EMSCRIPTEN__
inline constexpr const char* kGlslVersion = "#version 300 es";
inline constexpr const char* kGlslHeader = "#version 300 es\nprecision highp float;\nprecision highp int;\n";
inline constexpr const char* kGlslName = "GLSL ES 3.00";
#else
inline constexpr const char* kGlslVersion = "#version 330 core";
inline constexpr const char* kGlslHeader = "#version 330 core\n";
inline constexpr const char* kGlslName = "GLSL 330 core";
#endif

// glClearDepth takes a double on desktop GL, glClearDepthf a float in GL ES (and only GL 4.1+).
inline void clearDepth(float d) {
#ifdef __EMSCRIPTEN__
    glClearDepthf(d);
#else
    glClearDepth(d);
#endif
}

} // namespace slerpviz
