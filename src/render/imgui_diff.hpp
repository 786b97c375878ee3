// Where an ImGui frame's drawing differs from the one drawn before it, and drawing a frame only
// inside a rectangle: what lets a sequence of frames (headless, or the window on a CPU
// rasteriser) redraw the panels only where they changed. Needs ImGui, not GL.
#pragma once

#include "render/damage.hpp"

#include <functional>
#include <memory>
#include <optional>
#include <vector>

struct ImDrawData;

namespace slerpviz {

class ImGuiDrawDiff {
public:
    ImGuiDrawDiff();
    ~ImGuiDrawDiff();
    // Rectangles (pixels, top-left origin) outside which `d` draws what the remembered frame
    // drew: the draw lists compared in order, triangle by triangle where their structure is the
    // same, else whole. nullopt: anywhere (nothing remembered, another list count or display).
    std::optional<std::vector<PixelRect>> changedSince(const ImDrawData* d) const;
    void remember(const ImDrawData* d); // a copy of its lists
    void forget();

private:
    struct Lists;
    std::unique_ptr<Lists> drawn_;
};

// Calls render(d) with every command's clip rectangle narrowed to `within` (an empty one is
// skipped by imgui_draw_gl.hpp, as by ImGui's OpenGL3 backend), then puts them back.
void renderImGuiWithin(ImDrawData* d, const PixelRect& within, const std::function<void(ImDrawData*)>& render);

} // namespace slerpviz
