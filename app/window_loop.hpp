// The window's life in three parts, as in Dear ImGui's example_glfw_opengl3: init (GLFW, the
// window and its GL 3.3 core context, glad, ImGui, the renderer), one frame (poll, new frame, UI,
// render, swap), shutdown in reverse. Everything that lives from one frame to the next is in
// WindowApp, so that a frame is one call: a plain loop calls it here, a browser's main loop
// could call it as well.
#pragma once

#include "output_format.hpp"
#include "scene_flags.hpp"
#include "window_canvas.hpp"
#include "window_input.hpp"
#include "window_settings.hpp"

#include "render/imgui_draw_gl.hpp"
#include "render/renderer.hpp"
#include "ui/panels.hpp"
#include "ui/presenter.hpp"

#include <map>
#include <memory>
#include <optional>
#include <string>

struct GLFWwindow;

namespace slerpviz {

struct PresenterScreen; // window_presenter_screen.hpp

// The window command's flags (window_command.cpp).
struct WindowOptions {
    SceneFlags scene; // --scene, --p, --q, ..., --size, --theme (scene_flags.hpp)
    std::string screenshotPath;
    OutputFormat screenshotFormat = OutputFormat::Png;
    std::string deckPath;     // a lesson deck: the clicker walks its steps
    double autoSeconds = 0.0; // > 0: the unattended mode, a step every so many seconds
    int step = 1;             // the deck's step to open at
    int frames = 0;           // 0: run until closed
    bool fullscreen = false, windowed = false;
    bool presenterScreen = false; // --presenter: the teacher's second window (a deck's)
};

struct WindowApp {
    WindowApp();
    ~WindowApp(); // PresenterScreen is complete there

    // Set before initWindowApp (window_command.cpp): the flags, the scene and the panels' state,
    // the deck, and the room's saved settings.
    WindowOptions options;
    SceneState scene;
    UiState ui;
    std::optional<DeckPresenter> presenter;
    std::string configDir;   // where the settings are saved; empty: nowhere, and
    std::string configProblem; // why (said when the window closes)
    WindowSettings geometry; // windowed position and size (kept while fullscreen), the room's
    bool scripted = false;   // --frames N: the saved settings are read, never written

    // Set by initWindowApp, used by every frame.
    GLFWwindow* window = nullptr;
    std::string iniPath; // the panels' layout (imgui.ini), read and written by us
    std::unique_ptr<Renderer> renderer;
    std::string modelShown; // the renderer's model: the scene's modelPath it was loaded for
    std::unique_ptr<ImGuiDrawGl> panelsGl; // the panels' renderer (the headless images' too)
    RedrawCanvas canvas;
    std::unique_ptr<PresenterScreen> presenterScreen; // --presenter (desktop only)
    bool fullscreen = false;
    ViewInput view;
    KeyInput keys; // the keyboard's events for the shortcuts and for ImGui
    double lastTime = 0.0; // glfwGetTime() at the frame before
    // SLERPVIZ_TEST_FRAME_MS=N (a hidden hook for the app tests): every frame lasts at least N ms,
    // as on a slow projector PC, so that the tests' key taps fall several into one frame.
    double minFrameSeconds = 0.0;
    // SLERPVIZ_TEST_WIDGETS=1 (the same tests'): where each named widget is drawn (ui.widgetRects),
    // printed when it first appears or moves, so that a test's X client can click it.
    bool printWidgets = false;
    std::map<std::string, PanelsRect> widgetsPrinted;
    int frame = 0;         // frames begun
    int exitCode = 0;      // kExitOk until something fails
};

// Opens the window. False when there is nothing to shut down (no display, no font, no GL 3.3
// context: the message printed, app.exitCode says why). True otherwise, also when the renderer
// could not be set up: app.exitCode then says so, no frame runs, and shutdownWindowApp still
// saves the settings.
bool initWindowApp(WindowApp& app);

// One frame: poll, new frame, UI, render, screenshot, swap. False when the loop is to end
// (closed, --frames done, or a failure: app.exitCode).
bool stepWindowFrame(WindowApp& app);

// Saves the settings (unless scripted), closes the window, returns app.exitCode.
int shutdownWindowApp(WindowApp& app);

} // namespace slerpviz
