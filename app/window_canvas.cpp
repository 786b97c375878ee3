// The window's frame drawn straight or through the redraw canvas, and read back
// (window_canvas.hpp).
#include "window_canvas.hpp"

#include "render/imgui_draw_gl.hpp"
#include "render/renderer.hpp"

#include "render/gl_api.hpp"
#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>

namespace slerpviz {

namespace {

// Draws f and the panels into the canvas, only where they changed, and copies it to the window.
void drawChanges(RedrawCanvas& c, Renderer& renderer, ImGuiDrawGl& gl, FrameData&& f, int width,
                 int height) {
    if (!c.target || c.target->width() != width || c.target->height() != height) {
        c.target = std::make_unique<OffscreenTarget>(width, height, 0);
        c.drawn.reset();
    }
    c.target->bind();
    ImDrawData* panels = ImGui::GetDrawData();
    const SceneOverlay imgui{[&] { return c.panelsDrawn.changedSince(panels); },
                             [&](const PixelRect* r) {
                                 auto render = [&](ImDrawData* d) { gl.render(d); };
                                 if (r) renderImGuiWithin(panels, *r, render);
                                 else render(panels);
                             }};
    const std::optional<std::vector<PixelRect>> redrawn =
        renderer.drawOver(c.drawn && !c.wholeFrames ? &*c.drawn : nullptr, f, &imgui);
    ++c.frames;
    if (redrawn) {
        long long area = 0;
        for (const PixelRect& r : *redrawn) area += r.area();
        ++c.partialFrames;
        c.partialShare += std::min(1.0, double(area) / (double(width) * double(height)));
    }
    c.panelsDrawn.remember(panels);
    c.drawn = std::move(f);
    c.target->blitTo(0);
}

// Reads the back buffer (the finished frame, ImGui included) as GL has it: bottom-up rows,
// which the PNG encoder flips (and writes as opaque RGB).
Image readBackBuffer(int width, int height) {
    Image img;
    img.width = width;
    img.height = height;
    img.bottomUp = true;
    img.rgba.resize(size_t(width) * size_t(height) * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    // The window's framebuffer, whatever the canvas's copy left bound for reading (WebGL 2 then
    // reads nothing from GL_BACK and answers zeros).
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    glReadBuffer(GL_BACK);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, img.rgba.data());
    return img;
}

} // namespace

void setUpRedrawCanvas(RedrawCanvas& canvas, bool changesOnly) {
    canvas.changesOnly = changesOnly;
    canvas.wholeFrames = std::getenv("SLERPVIZ_WHOLE_FRAMES") != nullptr;
}

void drawWindowFrame(RedrawCanvas& canvas, Renderer& renderer, ImGuiDrawGl& panels, FrameData&& f,
                     int width, int height) {
    if (canvas.changesOnly) {
        drawChanges(canvas, renderer, panels, std::move(f), width, height);
    } else {
        renderer.draw(f);
        panels.render(ImGui::GetDrawData());
    }
}

void drawBlackFrame(int width, int height) {
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, width, height);
    glDisable(GL_SCISSOR_TEST);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
}

void reportRedraws(const RedrawCanvas& c) {
    if (!std::getenv("SLERPVIZ_TIMING") || c.frames == 0) return;
    std::fprintf(stderr, "slerpviz: %d of %d frames redrawn in part, %.1f %% of their pixels\n", c.partialFrames,
                 c.frames, c.partialFrames ? 100.0 * c.partialShare / c.partialFrames : 0.0);
}

std::string saveBackBuffer(const std::string& path, ImageFormat format, int width, int height) {
    return writeImageAtomic(path, readBackBuffer(width, height), format);
}

} // namespace slerpviz
