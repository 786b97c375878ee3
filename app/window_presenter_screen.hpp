// The presenter screen's window (--presenter): a second GLFW window with its own GL context and
// ImGui context, drawn after the projector's frame with what src/ui/presenter_screen.hpp lays
// out. Its keys are the projector window's (the same queue: the teacher may press them in
// either window). It has no mouse input and no panels.
#pragma once

#include "render/imgui_draw_gl.hpp"
#include "ui/panels.hpp"

#include <memory>
#include <string>

struct GLFWwindow;
struct ImGuiContext;

namespace slerpviz {

struct WindowApp;

struct PresenterScreen {
    GLFWwindow* window = nullptr;
    ImGuiContext* imgui = nullptr;
    std::unique_ptr<ImGuiDrawGl> gl;
    SceneState fonts; // its UI scale, for the fonts' size
    UiState ui;       // its fonts' state and where its parts were drawn
    double startTime = 0.0;
};

// Opens it beside app's window (which must be open, its ImGui context current). Returns an
// error message, empty when open; app.presenterScreen is set only then.
std::string openPresenterScreen(WindowApp& app);
// One frame of it; the projector's GL and ImGui contexts are current again afterwards. A closed
// presenter window is gone, the lecture goes on.
void drawPresenterScreenFrame(WindowApp& app, double dt);
void closePresenterScreen(WindowApp& app);

} // namespace slerpviz
