// What the window does differently on a desktop and in a browser, one definition each:
// window_platform_desktop.cpp (GLFW over X11 or Wayland, GL 3.3 core through glad) and
// web/window_platform_web.cpp (emscripten's GLFW over the page's canvas, WebGL 2). Everything
// else of the window (window_loop, window_input, window_canvas, the panels, the renderer) is
// the same code in both.
#pragma once

#include <memory>
#include <string>

namespace slerpviz {

struct WindowApp;

// Whether a window can be opened here at all (a display). An exit code, -1 when it can.
int checkPlatformDisplay();

// GLFW initialised, the window made with its GL context current and shown, app.canvas set up.
// An exit code, -1 when the window is open (the message printed otherwise).
int openPlatformWindow(WindowApp& app);

// Fullscreen on (the primary monitor, or the page's stage) or back; app.fullscreen follows.
void togglePlatformFullscreen(WindowApp& app);

// The S key's screenshot of the frame just drawn (panels included): a new file in the pictures
// folder, or a download. `where` says where it went; returns an error message, empty when done.
std::string saveUserScreenshot(int fbW, int fbH, std::string& where);

// Runs the frames of an initialised app until it ends, shuts it down and returns its exit code
// (desktop); or hands it to the browser's animation frames and returns at once (web).
int runWindowFrames(std::unique_ptr<WindowApp> app);

} // namespace slerpviz
