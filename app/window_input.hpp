// The window's input: keys (every press queued in UiState::pendingKeys, for the panels' shortcuts)
// and the mouse over the 3D view (orbit, the arcball on the selected key, zoom, the S^3 view's
// turn in 4D). GLFW's callbacks and ImGui's IO in, SceneState and UiState edited; no drawing.
#pragma once

#include "ui/panels.hpp"

#include <imgui.h>

struct GLFWwindow;

namespace slerpviz {

// Mouse state of the 3D view: what the current left/right drag does, and where the mouse was.
enum class Drag { None, Orbit, Arcball, S3Turn, S3Orbit };
struct ViewInput {
    Drag drag = Drag::None;
    ImVec2 last{0, 0};
};

// Makes every key press and auto-repeat of `window` reach ui.pendingKeys (and ImGui). Call after
// ImGui_ImplGlfw_InitForOpenGL(window, true); ui must outlive the window's callbacks.
void installKeyCallback(GLFWwindow* window, UiState& ui);

// Orbit (left drag off the object, or right drag anywhere), arcball on the selected key (left
// drag on the object), zoom (wheel), the S^3 view's drags; only when ImGui does not want the
// mouse. fbW x fbH: the framebuffer, in pixels.
void handleViewMouse(ViewInput& v, SceneState& s, UiState& ui, int fbW, int fbH);

} // namespace slerpviz
