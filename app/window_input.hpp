// The window's input: keys (every press queued in UiState::pendingKeys, for the panels' shortcuts)
// and the mouse over the 3D view (orbit, the arcball on the selected key, zoom, the S^3 view's
// turn in 4D). GLFW's callbacks and ImGui's IO in, SceneState and UiState edited; no drawing.
#pragma once

#include "ui/panels.hpp"

#include <imgui.h>

#include <deque>

struct GLFWwindow;

namespace slerpviz {

// Mouse state of the 3D view: what the current left/right drag does, and where the mouse was.
enum class Drag { None, Orbit, Arcball, S3Turn, S3Orbit };
struct ViewInput {
    Drag drag = Drag::None;
    ImVec2 last{0, 0};
};

// The keyboard's events on their way to the shortcuts (ui->pendingKeys, each press once) and to
// ImGui, in one queue so that both see them in the order typed. ImGui 1.86 reads Enter, Escape, Backspace, the arrows ... from
// io.KeysDown at the start of a frame, so a tap pressed and released between two frames (a 12 ms
// Enter at 80-160 ms a frame) would never be seen down: its events wait here instead, and while
// a field is typed in each frame hands ImGui as many as it can see, at most one change of a key
// a frame, text after the key changes before it (feedImGuiKeys). ImGui 1.87's io.AddKeyEvent trickles its queue so.
struct ImGuiKeyEvent {
    bool isChar = false;
    int key = 0, scancode = 0, action = 0, mods = 0; // a key's (GLFW's codes)
    unsigned codepoint = 0;                          // a character's
};
struct KeyInput {
    GLFWwindow* window = nullptr; // set by installKeyCallback
    UiState* ui = nullptr;
    std::deque<ImGuiKeyEvent> forImGui; // oldest first
};

// Makes every key event and character of `window` wait in in.forImGui (feedImGuiKeys passes
// them on). Call after ImGui_ImplGlfw_InitForOpenGL(window, true)
// (it replaces ImGui's key and character callbacks); `in` must outlive the window's callbacks.
void installKeyCallback(GLFWwindow* window, KeyInput& in);

// Before ImGui_ImplGlfw_NewFrame: while a text field has the keyboard (io.WantTextInput), the
// waiting events ImGui can tell apart this frame, in order, stopping before a second change of
// one key, before a key change after text, and before text after a change of a key that ImGui
// uses (io.KeyMap, the modifiers); else all of them. Each press and auto-repeat given also goes
// into in.ui->pendingKeys. Returns how many events it gave.
size_t feedImGuiKeys(KeyInput& in);

// Orbit (left drag off the object, or right drag anywhere), arcball on the selected key (left
// drag on the object), zoom (wheel), the S^3 view's drags; only when ImGui does not want the
// mouse. fbW x fbH: the framebuffer, in pixels.
void handleViewMouse(ViewInput& v, SceneState& s, UiState& ui, int fbW, int fbH);

} // namespace slerpviz
