// The window's drawing of one frame, the scene and then the panels over it. On a CPU rasteriser
// the frame is kept in an offscreen canvas, and each frame redraws only what changed since the
// one before (the scene's items and the panels' triangles, as `render --frames` does), then is
// copied to the window: playing h at 1080p costs a part of a frame instead of all of it.
#pragma once

#include "output/image_file.hpp"
#include "render/imgui_diff.hpp"
#include "render/offscreen.hpp"
#include "render/frame.hpp"

#include <memory>
#include <optional>
#include <string>

namespace slerpviz {

class Renderer;
struct ImGuiDrawGl;

struct RedrawCanvas {
    bool changesOnly = false; // draw through the canvas, only what changed (else straight, whole)
    bool wholeFrames = false; // SLERPVIZ_WHOLE_FRAMES=1: through the canvas but whole (to compare)
    std::unique_ptr<OffscreenTarget> target;
    std::optional<FrameData> drawn; // what the target holds
    ImGuiDrawDiff panelsDrawn;      // the panels the target holds
    // Frames drawn through the canvas, those redrawn only in part, and the share of their pixels
    // redrawn (summed): printed as the window closes with SLERPVIZ_TIMING=1, a test's proof that
    // the partial path was taken.
    int frames = 0, partialFrames = 0;
    double partialShare = 0;
};

// Sets changesOnly as given and wholeFrames from the environment.
void setUpRedrawCanvas(RedrawCanvas& canvas, bool changesOnly);

// Draws f and then ImGui's draw data (ImGui::Render() done, drawn by panels) into the window's
// framebuffer: straight, or through the canvas where either changed. width x height: the
// framebuffer.
void drawWindowFrame(RedrawCanvas& canvas, Renderer& renderer, ImGuiDrawGl& panels, FrameData&& f,
                     int width, int height);

// The black-out (B): the window's framebuffer cleared to black and nothing drawn. The canvas
// keeps the frame it holds, so the picture comes back as a redraw of what changed since.
void drawBlackFrame(int width, int height);

// With SLERPVIZ_TIMING set: "slerpviz: N of M frames redrawn in part, X % of their pixels".
void reportRedraws(const RedrawCanvas& canvas);

// The window's last frame (the back buffer, panels included) written to path in format.
// Returns an error message, empty on success.
std::string saveBackBuffer(const std::string& path, ImageFormat format, int width, int height);

} // namespace slerpviz
