// A small ImDrawData renderer through glad: the OSMesa path of HeadlessUi (see imgui_overlay.hpp
// for why ImGui's own OpenGL3 backend cannot serve there). Same blending, scissoring and
// projection as imgui_impl_opengl3, so images match the window's.
#pragma once

#include "render/gl_util.hpp"

#include <string>

struct ImDrawData;

namespace slerpviz {

struct ImGuiDrawGl {
    GlObject program, vao, vbo, ibo, fontTexture;
    GLint uProj = -1, uTexture = -1;

    explicit ImGuiDrawGl(const std::string& shaderDir); // throws RenderError
    void uploadFonts();                                 // from ImGui::GetIO().Fonts
    void render(const ImDrawData* data);
};

} // namespace slerpviz
