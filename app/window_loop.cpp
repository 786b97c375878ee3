// The window's init, frame and shutdown (window_loop.hpp).
#include "window_loop.hpp"

#include "window_platform.hpp"
#include "window_presenter_screen.hpp"

#include "cli_common.hpp"
#include "exit_codes.hpp"

#include "render/imgui_draw_gl.hpp"
#include "io/files.hpp"
#include "render/font_lookup.hpp"
#include "scene/scene_io.hpp"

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

// Rebuilds the font atlas at the panels' scale for this framebuffer and re-uploads it, and
// restyles.
void rebuildFonts(WindowApp& app, int fbW, int fbH) {
    buildUiFonts(app.scene, app.ui, fbW, fbH);
    app.panelsGl->uploadFonts();
}

// ---- init ---------------------------------------------------------------------------------------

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
    app.keys.ui = &app.ui;
    installKeyCallback(app.window, app.keys);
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
        app.modelShown = path;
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

// The test hook's lines (WindowApp::printWidgets): "slerpviz: widget NAME x0 y0 x1 y1", in
// window pixels, for each widget new or moved since it was last printed.
void printWidgetRects(WindowApp& app) {
    std::map<std::string, PanelsRect> rects = app.ui.widgetRects;
    if (app.presenterScreen) rects.insert(app.presenterScreen->ui.widgetRects.begin(), app.presenterScreen->ui.widgetRects.end());
    for (const auto& [name, r] : rects) {
        auto it = app.widgetsPrinted.find(name);
        if (it != app.widgetsPrinted.end() && it->second.x0 == r.x0 && it->second.y0 == r.y0 &&
            it->second.x1 == r.x1 && it->second.y1 == r.y1)
            continue;
        app.widgetsPrinted[name] = r;
        std::printf("slerpviz: widget %s %.0f %.0f %.0f %.0f\n", name.c_str(), r.x0, r.y0, r.x1, r.y1);
    }
    std::fflush(stdout);
}

// ImGui's frame: the panels, the mouse over the view, the deck's presenter; ends in
// ImGui::Render().
void runUi(WindowApp& app, double dt, int fbW, int fbH) {
    feedImGuiKeys(app.keys);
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
    if (app.printWidgets) printWidgetRects(app);
}

// The scene's model, when it names another than the renderer has (a deck's step shows its own,
// and so does a scene loaded in the panels): loaded once; one that cannot be read is said in the
// status line, and the model shown stays.
void showScenesModel(WindowApp& app) {
    const std::string& path = app.scene.modelPath;
    if (path == app.modelShown) return;
    app.modelShown = path; // tried once
    const ModelLoad model = loadObjModel(path.empty() ? defaultModelPath() : path);
    if (!model.ok) {
        app.ui.status = model.error;
        app.ui.statusIsError = true;
        std::fprintf(stderr, "slerpviz window: %s\n", model.error.c_str());
        return;
    }
    app.renderer->setModel(model.mesh);
    app.canvas.drawn.reset(); // drawn whole: the frames' comparison cannot see the model
}

// The scene and the panels into the back buffer. False (app.exitCode set) when drawing failed.
bool drawFrame(WindowApp& app, int fbW, int fbH) {
    try {
        showScenesModel(app);
        const int w = std::max(fbW, 1), h = std::max(fbH, 1);
        if (app.ui.blackout) {
            drawBlackFrame(w, h);
            return true;
        }
        drawWindowFrame(app.canvas, *app.renderer, *app.panelsGl, buildFrame(app.scene, w, h), w, h);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "slerpviz window: drawing failed: %s\n", e.what());
        app.exitCode = kExitSoftware;
        return false;
    }
    return true;
}

// --screenshot on the last frame: that file; the S key: the platform's (a new name in the
// pictures folder, or a download). Said in the status line, over the scene, and on stdout (stderr when it failed).
void takeScreenshot(WindowApp& app, bool lastFrame, int fbW, int fbH) {
    const WindowOptions& o = app.options;
    UiState& ui = app.ui;
    const bool scriptedShot = lastFrame && !o.screenshotPath.empty();
    if (!ui.requestScreenshot && !scriptedShot) return;
    std::string where, err;
    if (scriptedShot) {
        where = o.screenshotPath == "-" ? "-" : std::filesystem::absolute(o.screenshotPath).string();
        err = saveBackBuffer(o.screenshotPath, imageFormat(o.screenshotFormat), fbW, fbH);
    } else {
        err = saveUserScreenshot(fbW, fbH, where);
    }
    ui.status = err.empty() ? "screenshot saved: " + where : "screenshot failed: " + err;
    ui.statusIsError = !err.empty();
    // Shown over the scene for a few seconds, where the eyes are when S is pressed.
    showToast(ui, ui.status, ui.statusIsError);
    // A screenshot to standard output ("-") keeps stdout for the PNG alone.
    std::fprintf(err.empty() && where != "-" ? stdout : stderr, "slerpviz: %s\n", ui.status.c_str());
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
        togglePlatformFullscreen(app);
        app.ui.requestFullscreenToggle = false;
    }
    if (app.ui.requestQuit) glfwSetWindowShouldClose(app.window, GLFW_TRUE); // Ctrl+Q
}

// The test hook's slow frame (WindowApp::minFrameSeconds): sleeps out the rest of it.
void padFrame(const WindowApp& app, double frameStart) {
    const double left = app.minFrameSeconds - (glfwGetTime() - frameStart);
    if (left > 0.0) ::usleep(useconds_t(left * 1e6));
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
    if (app.scripted) return;
    if (app.configDir.empty()) return note(kCmd, "window settings not saved: " + app.configProblem);
    if (std::string err = saveWindowSettings(app.configDir, app.geometry); !err.empty())
        note(kCmd, "window settings not saved: " + err);
    size_t iniSize = 0;
    const char* ini = ImGui::SaveIniSettingsToMemory(&iniSize);
    if (std::string err = writeFileAtomic(app.iniPath, std::string_view(ini, iniSize));
        !err.empty())
        note(kCmd, "panel layout not saved: " + err);
}

} // namespace

WindowApp::WindowApp() = default;
WindowApp::~WindowApp() = default;

bool initWindowApp(WindowApp& app) {
    app.exitCode = kExitOk;
    if (int rc = checkPlatformDisplay(); rc >= 0) {
        app.exitCode = rc;
        return false;
    }
    if (const FontChoice& font = defaultFont(); font.path.empty()) {
        app.exitCode = fail(kCmd, kExitUnavailable, font.problem);
        return false;
    }
    if (int rc = openPlatformWindow(app); rc >= 0) {
        app.exitCode = rc;
        return false;
    }
    startImGui(app);
    app.exitCode = startRenderer(app);
    const WindowOptions& o = app.options;
    if ((o.fullscreen || (app.geometry.fullscreen && !o.windowed)) && app.exitCode == kExitOk)
        togglePlatformFullscreen(app);
#ifndef __EMSCRIPTEN__ // a page has one canvas
    if (o.presenterScreen && app.exitCode == kExitOk)
        if (std::string err = openPresenterScreen(app); !err.empty()) note(kCmd, err);
#endif
    app.lastTime = glfwGetTime();
    if (const char* ms = std::getenv("SLERPVIZ_TEST_FRAME_MS"); ms && *ms)
        app.minFrameSeconds = std::clamp(std::atof(ms), 0.0, 10000.0) / 1000.0;
    if (const char* w = std::getenv("SLERPVIZ_TEST_WIDGETS"); w && std::string(w) == "1")
        app.printWidgets = true;
    return true;
}

bool stepWindowFrame(WindowApp& app) {
    if (app.exitCode != kExitOk || glfwWindowShouldClose(app.window)) return false;
    ++app.frame;
    const double frameStart = glfwGetTime();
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
#ifndef __EMSCRIPTEN__
    drawPresenterScreenFrame(app, dt);
#endif
    padFrame(app, frameStart);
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
#ifndef __EMSCRIPTEN__
    closePresenterScreen(app);
#endif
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
