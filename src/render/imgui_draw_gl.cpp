// ImDrawData -> GL 3.3 core through glad (what imgui_impl_opengl3 1.86 does, on glad's functions).
#include "imgui_draw_gl.hpp"

#include "io/data_dir.hpp"
#include "render/shader.hpp"

#include <imgui.h>

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <cstdint>

namespace slerpviz {

ImGuiDrawGl::ImGuiDrawGl(const std::string& dir) {
    program = buildProgram(dir.empty() ? shaderDir() : dir, "imgui");
    uProj = glGetUniformLocation(program.id(), "uProj");
    uTexture = glGetUniformLocation(program.id(), "uTexture");
    GLint lastArrayBuffer = 0, lastVertexArray = 0;
    glGetIntegerv(GL_ARRAY_BUFFER_BINDING, &lastArrayBuffer);
    glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &lastVertexArray);
    vao = GlObject::create(GlKind::VertexArray);
    vbo = GlObject::create(GlKind::Buffer);
    ibo = GlObject::create(GlKind::Buffer);
    glBindVertexArray(vao.id());
    glBindBuffer(GL_ARRAY_BUFFER, vbo.id());
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ibo.id());
    glEnableVertexAttribArray(0);
    glEnableVertexAttribArray(1);
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, sizeof(ImDrawVert), reinterpret_cast<void*>(offsetof(ImDrawVert, pos)));
    glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, sizeof(ImDrawVert), reinterpret_cast<void*>(offsetof(ImDrawVert, uv)));
    glVertexAttribPointer(2, 4, GL_UNSIGNED_BYTE, GL_TRUE, sizeof(ImDrawVert), reinterpret_cast<void*>(offsetof(ImDrawVert, col)));
    glBindVertexArray(GLuint(lastVertexArray));
    glBindBuffer(GL_ARRAY_BUFFER, GLuint(lastArrayBuffer));
    ImGuiIO& io = ImGui::GetIO();
    io.BackendRendererName = "slerpviz_imgui_draw_gl";
#ifndef __EMSCRIPTEN__ // GL ES 3.0 (WebGL 2) has no glDrawElementsBaseVertex
    io.BackendFlags |= ImGuiBackendFlags_RendererHasVtxOffset; // glDrawElementsBaseVertex: 16-bit indices, big lists
#endif
    SLERPVIZ_GL_CHECK();
}

void ImGuiDrawGl::uploadFonts() {
    ImGuiIO& io = ImGui::GetIO();
    unsigned char* pixels = nullptr;
    int w = 0, h = 0;
    io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);
    GLint lastTexture = 0, lastRowLength = 0;
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &lastTexture);
    glGetIntegerv(GL_UNPACK_ROW_LENGTH, &lastRowLength);
    fontTexture = GlObject::create(GlKind::Texture);
    glBindTexture(GL_TEXTURE_2D, fontTexture.id());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0); // RGBA rows: 4-byte aligned whatever the alignment
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, lastRowLength);
    glBindTexture(GL_TEXTURE_2D, GLuint(lastTexture));
    io.Fonts->SetTexID(reinterpret_cast<ImTextureID>(static_cast<std::uintptr_t>(fontTexture.id())));
    SLERPVIZ_GL_CHECK();
}

namespace {

// The GL state render() changes, as the caller had it (what imgui_impl_opengl3 saves and puts
// back, less the polygon mode and primitive restart: nothing here sets them, and GL ES has neither).
struct SavedGlState {
    GLint program = 0, texture = 0, activeTexture = 0, sampler = 0, arrayBuffer = 0, vertexArray = 0;
    GLint viewport[4] = {}, scissorBox[4] = {};
    GLint blendSrcRgb = 0, blendDstRgb = 0, blendSrcAlpha = 0, blendDstAlpha = 0, blendEqRgb = 0, blendEqAlpha = 0;
    GLboolean blend = 0, cullFace = 0, depthTest = 0, stencilTest = 0, scissorTest = 0;

    SavedGlState() {
        glGetIntegerv(GL_ACTIVE_TEXTURE, &activeTexture);
        glActiveTexture(GL_TEXTURE0);
        glGetIntegerv(GL_CURRENT_PROGRAM, &program);
        glGetIntegerv(GL_TEXTURE_BINDING_2D, &texture);
        glGetIntegerv(GL_SAMPLER_BINDING, &sampler);
        glGetIntegerv(GL_ARRAY_BUFFER_BINDING, &arrayBuffer);
        glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &vertexArray);
        glGetIntegerv(GL_VIEWPORT, viewport);
        glGetIntegerv(GL_SCISSOR_BOX, scissorBox);
        glGetIntegerv(GL_BLEND_SRC_RGB, &blendSrcRgb);
        glGetIntegerv(GL_BLEND_DST_RGB, &blendDstRgb);
        glGetIntegerv(GL_BLEND_SRC_ALPHA, &blendSrcAlpha);
        glGetIntegerv(GL_BLEND_DST_ALPHA, &blendDstAlpha);
        glGetIntegerv(GL_BLEND_EQUATION_RGB, &blendEqRgb);
        glGetIntegerv(GL_BLEND_EQUATION_ALPHA, &blendEqAlpha);
        blend = glIsEnabled(GL_BLEND);
        cullFace = glIsEnabled(GL_CULL_FACE);
        depthTest = glIsEnabled(GL_DEPTH_TEST);
        stencilTest = glIsEnabled(GL_STENCIL_TEST);
        scissorTest = glIsEnabled(GL_SCISSOR_TEST);
    }
    SavedGlState(const SavedGlState&) = delete;
    SavedGlState& operator=(const SavedGlState&) = delete;
    ~SavedGlState() {
        glUseProgram(GLuint(program));
        glBindTexture(GL_TEXTURE_2D, GLuint(texture));
        glBindSampler(0, GLuint(sampler));
        glActiveTexture(GLenum(activeTexture));
        glBindVertexArray(GLuint(vertexArray));
        glBindBuffer(GL_ARRAY_BUFFER, GLuint(arrayBuffer));
        glBlendEquationSeparate(GLenum(blendEqRgb), GLenum(blendEqAlpha));
        glBlendFuncSeparate(GLenum(blendSrcRgb), GLenum(blendDstRgb), GLenum(blendSrcAlpha), GLenum(blendDstAlpha));
        setEnabled(GL_BLEND, blend);
        setEnabled(GL_CULL_FACE, cullFace);
        setEnabled(GL_DEPTH_TEST, depthTest);
        setEnabled(GL_STENCIL_TEST, stencilTest);
        setEnabled(GL_SCISSOR_TEST, scissorTest);
        glViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
        glScissor(scissorBox[0], scissorBox[1], scissorBox[2], scissorBox[3]);
    }
    static void setEnabled(GLenum cap, GLboolean on) {
        if (on) glEnable(cap);
        else glDisable(cap);
    }
};

} // namespace

void ImGuiDrawGl::render(const ImDrawData* d) {
    const int fbW = int(d->DisplaySize.x * d->FramebufferScale.x);
    const int fbH = int(d->DisplaySize.y * d->FramebufferScale.y);
    if (fbW <= 0 || fbH <= 0) return;
    const SavedGlState saved;
    glEnable(GL_BLEND);
    glBlendEquation(GL_FUNC_ADD);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    glDisable(GL_CULL_FACE);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_STENCIL_TEST);
    glEnable(GL_SCISSOR_TEST);
    glViewport(0, 0, fbW, fbH);
    const float l = d->DisplayPos.x, r = d->DisplayPos.x + d->DisplaySize.x;
    const float t = d->DisplayPos.y, b = d->DisplayPos.y + d->DisplaySize.y;
    const glm::mat4 proj = glm::ortho(l, r, b, t, -1.0f, 1.0f);
    glUseProgram(program.id());
    glUniformMatrix4fv(uProj, 1, GL_FALSE, glm::value_ptr(proj));
    glUniform1i(uTexture, 0);
    glBindSampler(0, 0); // a sampler object the caller bound would override the texture's filters
    glBindVertexArray(vao.id());
    glBindBuffer(GL_ARRAY_BUFFER, vbo.id());
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ibo.id());
    const ImVec2 off = d->DisplayPos, scale = d->FramebufferScale;
    for (int n = 0; n < d->CmdListsCount; ++n) {
        const ImDrawList* list = d->CmdLists[n];
        glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(list->VtxBuffer.Size) * GLsizeiptr(sizeof(ImDrawVert)), list->VtxBuffer.Data, GL_STREAM_DRAW);
        glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(list->IdxBuffer.Size) * GLsizeiptr(sizeof(ImDrawIdx)), list->IdxBuffer.Data, GL_STREAM_DRAW);
        for (int c = 0; c < list->CmdBuffer.Size; ++c) {
            const ImDrawCmd& cmd = list->CmdBuffer[c];
            if (cmd.UserCallback) {
                if (cmd.UserCallback != ImDrawCallback_ResetRenderState) cmd.UserCallback(list, &cmd);
                continue;
            }
            const float x0 = (cmd.ClipRect.x - off.x) * scale.x, y0 = (cmd.ClipRect.y - off.y) * scale.y;
            const float x1 = (cmd.ClipRect.z - off.x) * scale.x, y1 = (cmd.ClipRect.w - off.y) * scale.y;
            if (x1 <= x0 || y1 <= y0) continue;
            glScissor(int(x0), int(float(fbH) - y1), int(x1 - x0), int(y1 - y0));
            glBindTexture(GL_TEXTURE_2D, GLuint(reinterpret_cast<std::uintptr_t>(cmd.GetTexID())));
            const GLenum indexType = sizeof(ImDrawIdx) == 2 ? GL_UNSIGNED_SHORT : GL_UNSIGNED_INT;
            void* firstIndex = reinterpret_cast<void*>(size_t(cmd.IdxOffset) * sizeof(ImDrawIdx));
#ifdef __EMSCRIPTEN__ // VtxOffset is always 0 without ImGuiBackendFlags_RendererHasVtxOffset
            glDrawElements(GL_TRIANGLES, GLsizei(cmd.ElemCount), indexType, firstIndex);
#else
            glDrawElementsBaseVertex(GL_TRIANGLES, GLsizei(cmd.ElemCount), indexType, firstIndex,
                                     GLint(cmd.VtxOffset));
#endif
        }
    }
    SLERPVIZ_GL_CHECK();
}

} // namespace slerpviz
