// The window's init, frame and shutdown (window_loop.hpp).
#include "window_loop.hpp"

#include "cli_common.hpp"
#include "exit_codes.hpp"

#include "context/library_pin.hpp"
#include "render/imgui_draw_gl.hpp"
#include "io/files.hpp"
#include "render/font_lookup.hpp"
#include "scene/scene_io.hpp"

#include <glad/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <imgui.h>

#include <unistd.h>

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

// Rebuilds the font atlas at the panels' scale for this framebuffer and re-uploads it, and
// restyles.
void rebuildFonts(WindowApp& app, int fbW, int fbH) {
    buildUiFonts(app.scene, app.ui, fbW, fbH);
    app.panelsGl->uploadFonts();
}

void toggleFullscreen(WindowApp& app) {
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

// ---- init ---------------------------------------------------------------------------------------

// A display and a font, before anything is opened. Returns an exit code, -1 when both are there.
int checkDisplayAndFont() {
    const char* display = std::getenv("DISPLAY");
    const char* wayland = std::getenv("WAYLAND_DISPLAY");
    if ((!display || !*display) && (!wayland || !*wayland))
        return fail(kCmd, kExitUnavailable,
                    "no display (DISPLAY and WAYLAND_DISPLAY are not set). To draw without a "
                    "display use `slerpviz render --out FILE.png` (it takes the same scene flags: "
                    "--scene, --p, --q, --h, --method, --size, --theme, --deck ...), or run under "
                    "xvfb-run.");
    if (const FontChoice& font = defaultFont(); font.path.empty())
        return fail(kCmd, kExitUnavailable, font.problem);
    return -1;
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
    glfwMakeContextCurrent(app.window);
    pinGlLibraries(); // the driver GLX loaded for this context
    return gladLoadGL(glfwGetProcAddress);
}

// GLFW and the window, shown. Returns an exit code, -1 when the window is open.
int openGlWindow(WindowApp& app) {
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

// ImGui's context, its saved layout and its GLFW backend (its renderer: startRenderer).
void startImGui(WindowApp& app) {
    IMGUI_CHECKVERSION();
    useThrowingImGuiAllocator();
    ImGui::CreateContext();
    // imgui.ini read and written by us, not by ImGui's fopen: a FIFO or device there must not
    // hang the start, and the file is replaced atomically like every other.
    app.iniPath = app.configDir.empty() ? std::string() : app.configDir + "/imgui.ini";
    ImGui::GetIO().IniFilename = nullptr;
    if (!app.iniPath.empty()) {
        const InputFile ini = readInputFile(app.iniPath, kMaxSettingsBytes);
        if (ini.ok)
            ImGui::LoadIniSettingsFromMemory(ini.bytes.data(), ini.bytes.size());
        else if (ini.exitCode != 66 || ::access(app.iniPath.c_str(), F_OK) == 0)
            note(kCmd, ini.error + " (ignored)");
    }
    ImGui_ImplGlfw_InitForOpenGL(app.window, true);
    installKeyCallback(app.window, app.ui);
}

// The renderers (the panels' with their fonts, the scene's with its model). Returns an exit
// code, kExitOk when they are set up.
int startRenderer(WindowApp& app) {
    try {
        app.panelsGl = std::make_unique<ImGuiDrawGl>();
        int fbW = 1, fbH = 1;
        glfwGetFramebufferSize(app.window, &fbW, &fbH);
        rebuildFonts(app, fbW, fbH);
        const std::string& path = app.scene.modelPath;
        const ModelLoad model = loadObjModel(path.empty() ? defaultModelPath() : path);
        if (!model.ok) throw RenderError(model.error);
        app.renderer = std::make_unique<Renderer>(RendererConfig{}, model.mesh);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "slerpviz window: cannot set up the renderer: %s\n", e.what());
        return kExitSoftware;
    }
    return kExitOk;
}

// ---- one frame ----------------------------------------------------------------------------------

// The time step: --frames goes 1/60 s a frame, whatever the machine's speed, so that a run (and
// its screenshot) is the same every time; else the time since the frame before.
double advanceClock(WindowApp& app) {
    const double now = glfwGetTime();
    const double dt = app.options.frames > 0 ? 1.0 / 60.0 : now - app.lastTime;
    app.lastTime = now;
    return dt;
}

// ImGui's frame: the panels, the mouse over the view, the deck's presenter; ends in
// ImGui::Render().
void runUi(WindowApp& app, double dt, int fbW, int fbH) {
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    app.ui.fullscreen = app.fullscreen;
    drawPanels(app.scene, app.ui);
    handleViewMouse(app.view, app.scene, app.ui, fbW, fbH);
    if (app.presenter) {
        app.presenter->update(app.scene, app.ui, dt);
        for (const std::string& move : app.presenter->takeMoves()) // where it went, for scripts
            std::printf("slerpviz: %s\n", move.c_str());
        std::fflush(stdout);
    }
    ImGui::Render();
}

// The scene and the panels into the back buffer. False (app.exitCode set) when drawing failed.
bool drawFrame(WindowApp& app, int fbW, int fbH) {
    try {
        const int w = std::max(fbW, 1), h = std::max(fbH, 1);
        drawWindowFrame(app.canvas, *app.renderer, *app.panelsGl, buildFrame(app.scene, w, h), w, h);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "slerpviz window: drawing failed: %s\n", e.what());
        app.exitCode = kExitSoftware;
        return false;
    }
    return true;
}

// --screenshot on the last frame: that file; the S key: a new name in the pictures folder
// (created). Said in the status line, over the scene, and on stdout (stderr when it failed).
void takeScreenshot(WindowApp& app, bool lastFrame, int fbW, int fbH) {
    const WindowOptions& o = app.options;
    UiState& ui = app.ui;
    const bool scriptedShot = lastFrame && !o.screenshotPath.empty();
    if (!ui.requestScreenshot && !scriptedShot) return;
    std::string path = o.screenshotPath, err;
    if (!scriptedShot) {
        const std::string folder = screenshotFolder();
        std::error_code ec;
        std::filesystem::create_directories(folder, ec);
        if (ec) err = "cannot create the folder " + folder + ": " + ec.message();
        path = timestampedScreenshotName(folder);
    }
    if (err.empty())
        err = saveBackBuffer(
            path, scriptedShot ? imageFormat(o.screenshotFormat) : ImageFormat::Png, fbW, fbH);
    const std::string where = std::filesystem::absolute(path).string();
    ui.status = err.empty() ? "screenshot saved: " + where : "screenshot failed: " + err;
    ui.statusIsError = !err.empty();
    // Shown over the scene for a few seconds, where the eyes are when S is pressed.
    showToast(ui, ui.status, ui.statusIsError);
    // A screenshot to standard output ("-") keeps stdout for the PNG alone.
    std::fprintf(err.empty() && path != "-" ? stdout : stderr, "slerpviz: %s\n", ui.status.c_str());
    if (!err.empty() && lastFrame) app.exitCode = kExitCantCreate;
    ui.requestScreenshot = false;
}

// What the panels asked of the window: the view reset, fullscreen toggled.
void applyUiRequests(WindowApp& app) {
    if (app.ui.requestResetView) {
        app.scene.camera = CameraState{};
        app.scene.s3View = S3ViewState{}; // its camera and its turn in 4D
        app.ui.requestResetView = false;
    }
    if (app.ui.requestFullscreenToggle) {
        toggleFullscreen(app);
        app.ui.requestFullscreenToggle = false;
    }
}

// ---- shutdown -----------------------------------------------------------------------------------

// The window's geometry and the room's settings, and the panels' layout, written (atomically).
void saveSettings(WindowApp& app) {
    if (!app.fullscreen) {
        glfwGetWindowPos(app.window, &app.geometry.x, &app.geometry.y);
        glfwGetWindowSize(app.window, &app.geometry.width, &app.geometry.height);
    }
    // The room keeps its own settings: a lesson's UI scale or theme (set by its file, unchanged
    // since) is not saved as the room's; one chosen in the panels or by a flag is.
    if (app.scene.uiScale != app.ui.sceneRoom.uiScale) app.geometry.uiScale = app.scene.uiScale;
    if (app.scene.theme != app.ui.sceneRoom.theme) app.geometry.theme = app.scene.theme;
    app.geometry.fullscreen = app.fullscreen;
    app.geometry.editMode = int(app.ui.editMode);
    if (app.configDir.empty() || app.scripted) return;
    if (std::string err = saveWindowSettings(app.configDir, app.geometry); !err.empty())
        note(kCmd, "window settings not saved: " + err);
    size_t iniSize = 0;
    const char* ini = ImGui::SaveIniSettingsToMemory(&iniSize);
    if (std::string err = writeFileAtomic(app.iniPath, std::string_view(ini, iniSize));
        !err.empty())
        note(kCmd, "panel layout not saved: " + err);
}

} // namespace

bool initWindowApp(WindowApp& app) {
    app.exitCode = kExitOk;
    if (int rc = checkDisplayAndFont(); rc >= 0) {
        app.exitCode = rc;
        return false;
    }
    if (int rc = openGlWindow(app); rc >= 0) {
        app.exitCode = rc;
        return false;
    }
    startImGui(app);
    app.exitCode = startRenderer(app);
    const WindowOptions& o = app.options;
    if ((o.fullscreen || (app.geometry.fullscreen && !o.windowed)) && app.exitCode == kExitOk)
        toggleFullscreen(app);
    app.lastTime = glfwGetTime();
    return true;
}

bool stepWindowFrame(WindowApp& app) {
    if (app.exitCode != kExitOk || glfwWindowShouldClose(app.window)) return false;
    ++app.frame;
    glfwPollEvents();
    if (glfwGetWindowAttrib(app.window, GLFW_ICONIFIED)) {
        glfwWaitEvents(); // minimised: sleep until something happens
        app.lastTime = glfwGetTime();
        return true;
    }
    int fbW = 1, fbH = 1;
    glfwGetFramebufferSize(app.window, &fbW, &fbH);
    if (uiFontsOutOfDate(app.scene, app.ui, fbW, fbH)) {
        rebuildFonts(app, fbW, fbH);
        app.canvas.drawn.reset(); // new glyphs may sit at the old ones' places: draw it whole
    }
    const double dt = advanceClock(app);
    advancePlayback(app.scene, app.ui, dt);
    runUi(app, dt, fbW, fbH);
    if (!drawFrame(app, fbW, fbH)) return false;
    const bool lastFrame = app.options.frames > 0 && app.frame >= app.options.frames;
    takeScreenshot(app, lastFrame, fbW, fbH);
    applyUiRequests(app);
    glfwSwapBuffers(app.window);
    return !lastFrame;
}

int shutdownWindowApp(WindowApp& app) {
    saveSettings(app);
    // A hidden hook for the app tests (tests/app/app_window_test.cpp): the scene as the window
    // closes, e.g. h after keys sent through XTest. An environment variable, not a flag: no user
    // needs it, and a test's window can be closed by the test's X client, not by --frames.
    if (const char* at = std::getenv("SLERPVIZ_TEST_FINAL_SCENE"); at && *at)
        if (std::string err = saveSceneFile(at, app.scene, {app.scene.uiScale, app.scene.theme});
            !err.empty())
            std::fprintf(stderr, "slerpviz: final scene not saved: %s\n", err.c_str());
    reportRedraws(app.canvas);
    app.canvas.target.reset(); // GL objects: before the context goes
    app.renderer.reset();
    app.panelsGl.reset();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    glfwDestroyWindow(app.window);
    glfwTerminate();
    return app.exitCode;
}

} // namespace slerpviz
