// The one ImGui renderer (render/imgui_draw_gl.hpp), on the test's context (EGL and OSMesa both:
// render_gl_egl, render_gl_osmesa): it draws ImGui's triangles with their colour, blended and
// clipped as ImGui asks, and leaves the GL state as it found it (the window draws its scene
// after it, next frame, and relies on its own state).
#include "gl_env.hpp"

#include "render/imgui_draw_gl.hpp"

#include <imgui.h>

namespace slerpviz::test {
namespace {

struct ImGuiFrame {
    ImGuiContext* context = ImGui::CreateContext();
    ImGuiFrame(int width, int height) {
        ImGuiIO& io = ImGui::GetIO();
        io.IniFilename = nullptr;
        io.DisplaySize = ImVec2(float(width), float(height));
        io.DeltaTime = 1.0f / 60.0f;
    }
    ~ImGuiFrame() { ImGui::DestroyContext(context); }
    ImGuiFrame(const ImGuiFrame&) = delete;
    ImGuiFrame& operator=(const ImGuiFrame&) = delete;
};

// One frame: an opaque red square at (10,10)-(30,30), a half-transparent white one at
// (40,10)-(60,30), and a green square (70,10)-(90,30) clipped to its left half.
ImDrawData* squares() {
    ImGui::NewFrame();
    ImDrawList* l = ImGui::GetForegroundDrawList();
    l->AddRectFilled(ImVec2(10, 10), ImVec2(30, 30), IM_COL32(255, 0, 0, 255));
    l->AddRectFilled(ImVec2(40, 10), ImVec2(60, 30), IM_COL32(255, 255, 255, 128));
    l->PushClipRect(ImVec2(70, 10), ImVec2(80, 30));
    l->AddRectFilled(ImVec2(70, 10), ImVec2(90, 30), IM_COL32(0, 255, 0, 255));
    l->PopClipRect();
    ImGui::Render();
    return ImGui::GetDrawData();
}

TEST(ImGuiDrawGl, DrawsBlendsAndClipsWhatImGuiAsks) {
    SLERPVIZ_REQUIRE_GL();
    ImGuiFrame frame(100, 40);
    ImGuiDrawGl gl;
    gl.uploadFonts(); // the white texel that untextured triangles sample
    OffscreenTarget target(100, 40, 0);
    target.bind();
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    gl.render(squares());
    const Image img = target.readback();
    const RGB red = pixel(img, 20, 20), grey = pixel(img, 50, 20), green = pixel(img, 75, 20),
              clipped = pixel(img, 85, 20), outside = pixel(img, 35, 20);
    EXPECT_EQ(red.r, 255);
    EXPECT_EQ(red.g + red.b, 0);
    // SRC_ALPHA blending of white at 128/255 over black: 128 (+-1 for the rasteriser's rounding).
    EXPECT_NEAR(grey.r, 128, 1);
    EXPECT_NEAR(grey.g, 128, 1);
    EXPECT_EQ(green.g, 255);
    EXPECT_EQ(clipped.r + clipped.g + clipped.b, 0) << "outside the clip rectangle";
    EXPECT_EQ(outside.r + outside.g + outside.b, 0);
}

TEST(ImGuiDrawGl, LeavesTheGlStateAsItFoundIt) {
    SLERPVIZ_REQUIRE_GL();
    ImGuiFrame frame(100, 40);
    ImGuiDrawGl gl;
    gl.uploadFonts();
    OffscreenTarget target(100, 40, 0);
    target.bind();
    // A state unlike the one the renderer sets: depth test and culling on, blending off, other
    // blend functions, a viewport and scissor box of their own, a vertex array and a texture bound.
    const bool depth0 = glIsEnabled(GL_DEPTH_TEST), cull0 = glIsEnabled(GL_CULL_FACE), blend0 = glIsEnabled(GL_BLEND);
    GlObject vao = GlObject::create(GlKind::VertexArray), tex = GlObject::create(GlKind::Texture);
    glBindVertexArray(vao.id());
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, tex.id());
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    glDisable(GL_BLEND);
    glDisable(GL_SCISSOR_TEST);
    glBlendFuncSeparate(GL_ONE, GL_ZERO, GL_ONE, GL_ZERO);
    glViewport(3, 4, 50, 20);
    glScissor(1, 2, 30, 10);
    auto get = [](GLenum what) {
        GLint v = 0;
        glGetIntegerv(what, &v);
        return v;
    };
    gl.render(squares());
    EXPECT_TRUE(glIsEnabled(GL_DEPTH_TEST));
    EXPECT_TRUE(glIsEnabled(GL_CULL_FACE));
    EXPECT_FALSE(glIsEnabled(GL_BLEND));
    EXPECT_FALSE(glIsEnabled(GL_SCISSOR_TEST));
    EXPECT_EQ(get(GL_BLEND_SRC_RGB), GL_ONE);
    EXPECT_EQ(get(GL_BLEND_DST_ALPHA), GL_ZERO);
    EXPECT_EQ(get(GL_VERTEX_ARRAY_BINDING), GLint(vao.id()));
    EXPECT_EQ(get(GL_TEXTURE_BINDING_2D), GLint(tex.id()));
    EXPECT_EQ(get(GL_CURRENT_PROGRAM), 0);
    GLint viewport[4] = {}, scissor[4] = {};
    glGetIntegerv(GL_VIEWPORT, viewport);
    glGetIntegerv(GL_SCISSOR_BOX, scissor);
    EXPECT_EQ(viewport[0], 3);
    EXPECT_EQ(viewport[3], 20);
    EXPECT_EQ(scissor[1], 2);
    EXPECT_EQ(scissor[2], 30);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    // The shared context as the other tests had it.
    for (auto [cap, on] : {std::pair{GLenum(GL_DEPTH_TEST), depth0}, {GLenum(GL_CULL_FACE), cull0}, {GLenum(GL_BLEND), blend0}})
        on ? glEnable(cap) : glDisable(cap);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    glBindVertexArray(0);
    glBindTexture(GL_TEXTURE_2D, 0);
}

} // namespace
} // namespace slerpviz::test
