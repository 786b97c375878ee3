// The one ImGui renderer, for every context (the window, EGL, OSMesa): ImDrawData drawn through
// glad, which each context has loaded. ImGui's own OpenGL3 backend is not used: Debian's build
// (1.86) loads GL through its embedded gl3w, which dlopens libGL.so.1 and asks
// glXGetProcAddressARB on every ImGui_ImplOpenGL3_Init (there is no way in: imgl3wInit2 is
// overwritten by that call), and GLVND's stubs never reach an OSMesa context; nor does a system
// without libGL.so.1 (EGL only) have one. Same blending, scissoring, projection and font texture as
// imgui_impl_opengl3, so images are those of that backend, byte for byte; like it, render() puts
// back the GL state it changes, so that the caller's drawing is not disturbed.
#pragma once

#include "render/gl_util.hpp"

#include <string>

struct ImDrawData;

namespace slerpviz {

struct ImGuiDrawGl {
    GlObject program, vao, vbo, ibo, fontTexture;
    GLint uProj = -1, uTexture = -1;

    // Builds shaders/imgui.{vert,frag} for the current ImGui context; call uploadFonts() once its
    // fonts are built (and again after each rebuild) before the first render().
    explicit ImGuiDrawGl(const std::string& dir = ""); // empty: shaderDir(); throws RenderError
    void uploadFonts();                                 // from ImGui::GetIO().Fonts
    void render(const ImDrawData* data);                // into the bound framebuffer
};

} // namespace slerpviz
