// The window on a desktop (window_platform.hpp): GLFW over X11 or Wayland, a GL 3.3 core context
// through glad, the pictures folder for screenshots, a plain loop.
#include "window_platform.hpp"

#include "window_loop.hpp"

#include "cli_common.hpp"
#include "exit_codes.hpp"

#include "context/library_pin.hpp"
#include "io/files.hpp"

#include <glad/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

namespace slerpviz {

namespace {

constexpr const char* kCmd = "window";

void glfwErrorCallback(int code, const char* description) {
    std::fprintf(stderr, "slerpviz: GLFW error %d: %s\n", code, description);
}

// A hidden window with a GL 3.3 core context made current, glad loaded; returns glad's version
// (0: none), app.window null when no window was made.
int openWindow(WindowApp& app, int samples) {
    glfwDefaultWindowHints();
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_SAMPLES, samples);
    glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
    // No larger than the monitor (a saved size from a bigger screen, or a typo in --size).
    WindowSettings& g = app.geometry;
    if (GLFWmonitor* mon = glfwGetPrimaryMonitor())
        if (const GLFWvidmode* mode = glfwGetVideoMode(mon)) {
            g.width = std::min(g.width, std::max(mode->width, kMinWindowWidth));
            g.height = std::min(g.height, std::max(mode->height, kMinWindowHeight));
        }
    app.window = glfwCreateWindow(g.width, g.height, "slerpviz: SLERP vs LERP", nullptr, nullptr);
    if (!app.window) return 0;
    // No smaller than --size allows (the window manager is asked; it may ignore the request, and
    // any size it gives is drawn: frameLayout leaves out the panels that would not fit).
    glfwSetWindowSizeLimits(app.window, kMinWindowWidth, kMinWindowHeight, GLFW_DONT_CARE,
                            GLFW_DONT_CARE);
    glfwMakeContextCurrent(app.window);
    pinGlLibraries(); // the driver GLX loaded for this context
    return gladLoadGL(glfwGetProcAddress);
}

} // namespace

int checkPlatformDisplay() {
    const char* display = std::getenv("DISPLAY");
    const char* wayland = std::getenv("WAYLAND_DISPLAY");
    if ((!display || !*display) && (!wayland || !*wayland))
        return fail(kCmd, kExitUnavailable,
                    "no display (DISPLAY and WAYLAND_DISPLAY are not set). To draw without a "
                    "display use `slerpviz render --out FILE.png` (it takes the same scene flags: "
                    "--scene, --p, --q, --h, --method, --size, --theme, --deck ...), or run under "
                    "xvfb-run.");
    return -1;
}

// GLFW and the window, shown. Returns an exit code, -1 when the window is open.
int openPlatformWindow(WindowApp& app) {
    glfwSetErrorCallback(glfwErrorCallback);
    pinGlLibraries(); // before GLFW can dlclose libGL (see library_pin.hpp)
    if (!glfwInit())
        return fail(kCmd, kExitUnavailable,
                    "cannot open the display (glfwInit failed). To draw without a display use "
                    "`slerpviz render --out FILE.png`.");
    // The window is made hidden with 4 samples, and made again without them when the driver is
    // a CPU rasteriser (a projector PC with no GPU driver gets llvmpipe): there multisampling
    // multiplies every frame's cost (2.5-3x at 1080p), while lines, dots and text are smooth
    // without it.
    int glVersion = openWindow(app, 4);
    bool changesOnly = false;
    if (app.window && glVersion && isSoftwareRasterizer()) {
        glfwDestroyWindow(app.window);
        glVersion = openWindow(app, 0);
        changesOnly = glVersion != 0;
    }
    setUpRedrawCanvas(app.canvas, changesOnly);
    if (!app.window) {
        pinGlLibraries(); // the driver GLX loaded while it tried: glfwTerminate would unload it
        glfwTerminate();
        return fail(kCmd, kExitUnavailable,
                    "cannot create an OpenGL 3.3 core context: the graphics driver offers less "
                    "(see the GLFW error above). `slerpviz render` may still work (Mesa's "
                    "software renderer).");
    }
    if (!glVersion || GLAD_VERSION_MAJOR(glVersion) * 10 + GLAD_VERSION_MINOR(glVersion) < 33) {
        glfwDestroyWindow(app.window);
        glfwTerminate();
        return fail(kCmd, kExitUnavailable, "OpenGL 3.3 core is needed; the context offers less.");
    }
    if (app.geometry.x >= 0 && app.geometry.y >= 0)
        glfwSetWindowPos(app.window, app.geometry.x, app.geometry.y);
    glfwShowWindow(app.window);
    glfwSwapInterval(1); // vsync
    return -1;
}

void togglePlatformFullscreen(WindowApp& app) {
    if (!app.fullscreen) {
        glfwGetWindowPos(app.window, &app.geometry.x, &app.geometry.y);
        glfwGetWindowSize(app.window, &app.geometry.width, &app.geometry.height);
        GLFWmonitor* mon = glfwGetPrimaryMonitor();
        const GLFWvidmode* mode = mon ? glfwGetVideoMode(mon) : nullptr;
        if (!mode) return;
        glfwSetWindowMonitor(app.window, mon, 0, 0, mode->width, mode->height, mode->refreshRate);
        app.fullscreen = true;
    } else {
        glfwSetWindowMonitor(app.window, nullptr, std::max(app.geometry.x, 0),
                             std::max(app.geometry.y, 0), app.geometry.width, app.geometry.height,
                             GLFW_DONT_CARE);
        app.fullscreen = false;
    }
}

std::string saveUserScreenshot(int fbW, int fbH, std::string& where) {
    const std::string folder = screenshotFolder();
    std::error_code ec;
    std::filesystem::create_directories(folder, ec);
    if (ec) return "cannot create the folder " + folder + ": " + ec.message();
    const std::string path = timestampedScreenshotName(folder);
    where = std::filesystem::absolute(path).string();
    return saveBackBuffer(path, ImageFormat::Png, fbW, fbH);
}

int runWindowFrames(std::unique_ptr<WindowApp> app) {
    while (stepWindowFrame(*app)) {
    }
    return shutdownWindowApp(*app);
}

} // namespace slerpviz
