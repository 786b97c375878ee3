// The window in a browser (window_platform.hpp): emscripten's GLFW over the page's canvas, a
// WebGL 2 context, the browser's animation frames as the loop; and what the page adds
// (app/web/page.js): files from its file picker and the lessons menu, downloads for what the
// program writes, the status line beside the canvas.
#include "window_platform.hpp"
#include "web_page.hpp"

#include "window_loop.hpp"

#include "cli_common.hpp"
#include "exit_codes.hpp"
#include "render/gl_api.hpp"
#include "scene/deck.hpp"
#include "scene/scene_io.hpp"
#include "io/files.hpp"
#include "ui/panels.hpp"

#include <GLFW/glfw3.h>
#include <emscripten.h>
#include <emscripten/html5.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <string>
#include <vector>

namespace slerpviz {

namespace {

constexpr const char* kCmd = "window";

// The page's one app (from runWindowFrames on) and what the page was last told.
struct WebPage {
    WindowApp* app = nullptr;
    std::string status;
    bool statusIsError = false;
};
WebPage page;

void glfwErrorCallback(int code, const char* description) {
    std::fprintf(stderr, "slerpviz: GLFW error %d: %s\n", code, description);
}

// The canvas's size on the page in device pixels: its drawing buffer follows it, so that the
// picture is sharp at any zoom and on high-density screens (unless --size fixed it).
void followCanvasSize(WindowApp& app) {
    if (fixedCanvasSize) return;
    double cssW = 0, cssH = 0;
    emscripten_get_element_css_size("#canvas", &cssW, &cssH);
    const double ratio = emscripten_get_device_pixel_ratio();
    const int w = std::max(int(std::lround(cssW * ratio)), kMinWindowWidth / 4);
    const int h = std::max(int(std::lround(cssH * ratio)), kMinWindowHeight / 4);
    int curW = 0, curH = 0;
    glfwGetWindowSize(app.window, &curW, &curH);
    if (w != curW || h != curH) glfwSetWindowSize(app.window, w, h);
}

std::string baseName(const std::string& path) {
    return std::filesystem::path(path).filename().string();
}

const char* mimeType(const std::string& name) {
    if (name.ends_with(".png")) return "image/png";
    if (name.ends_with(".csv")) return "text/csv";
    if (name.ends_with(".json")) return "application/json";
    return "application/octet-stream";
}

void download(const std::string& path) {
    const std::string name = baseName(path);
    EM_ASM({ Module.download(UTF8ToString($0), UTF8ToString($1), UTF8ToString($2)); }, path.c_str(),
           name.c_str(), mimeType(name));
}

// What the panels asked of the page, and the status line mirrored beside the canvas.
void serveThePage(WindowApp& app) {
    UiState& ui = app.ui;
    for (const std::string& path : ui.downloads) download(path);
    ui.downloads.clear();
    if (ui.requestFilePicker) EM_ASM({ Module.pickFile(); });
    ui.requestFilePicker = false;
    if (ui.status != page.status || ui.statusIsError != page.statusIsError) {
        page.status = ui.status;
        page.statusIsError = ui.statusIsError;
        EM_ASM({ Module.onStatus(UTF8ToString($0), $1); }, ui.status.c_str(), ui.statusIsError);
    }
}

void webFrame(void* arg) {
    WindowApp& app = *static_cast<WindowApp*>(arg);
    followCanvasSize(app);
    const bool goOn = stepWindowFrame(app);
    serveThePage(app);
    if (!goOn) {
        emscripten_cancel_main_loop();
        if (app.exitCode != kExitOk)
            EM_ASM({ Module.onFailure("slerpviz stopped (exit code " + $0 + "); the console says why."); },
                   app.exitCode);
        return;
    }
    EM_ASM({ Module.onFrame($0); }, app.frame);
}

// A lesson deck, by its "format" (a deck whose steps fail to load is still a deck, and says why).
bool isDeckDocument(const std::string& path) {
    const InputFile f = readInputFile(path);
    if (!f.ok) return false;
    const nlohmann::json doc = nlohmann::json::parse(f.bytes, nullptr, false);
    return doc.is_object() && doc.value("format", "") == "slerpviz-deck";
}

} // namespace

bool fixedCanvasSize = false;

int checkPlatformDisplay() {
    return -1; // the page's canvas
}

int openPlatformWindow(WindowApp& app) {
    glfwSetErrorCallback(glfwErrorCallback);
    if (!glfwInit()) return fail(kCmd, kExitUnavailable, "cannot start GLFW in this page");
    glfwDefaultWindowHints();
    glfwWindowHint(GLFW_CLIENT_API, GLFW_OPENGL_ES_API);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 0);
    // No multisampling: the canvas is redrawn where it changed, through an offscreen target
    // (window_canvas.hpp), and lines, dots and text are smooth without it. A browser without a
    // GPU (SwiftShader) rasterises on the CPU, where samples cost as on llvmpipe.
    glfwWindowHint(GLFW_SAMPLES, 0);
    const int w = app.geometry.width, h = app.geometry.height; // --size, else the defaults
    app.window = glfwCreateWindow(w, h, "slerpviz: SLERP vs LERP", nullptr, nullptr);
    if (!app.window)
        return fail(kCmd, kExitUnavailable,
                    "cannot create a WebGL 2 context in this page (the browser offers no WebGL 2)");
    glfwMakeContextCurrent(app.window);
    if (fixedCanvasSize) EM_ASM({ Module.fixSize($0, $1); }, w, h);
    setUpRedrawCanvas(app.canvas, true);
    return -1;
}

void togglePlatformFullscreen(WindowApp& app) {
    // The page's stage (the canvas and its room) goes fullscreen; the browser's Esc leaves it.
    EM_ASM({ Module.toggleFullscreen(); });
    app.fullscreen = !app.fullscreen;
}

std::string saveUserScreenshot(int fbW, int fbH, std::string& where) {
    char name[64];
    const std::time_t now = std::time(nullptr);
    std::strftime(name, sizeof name, "slerpviz-%Y%m%d-%H%M%S.png", std::localtime(&now));
    const std::string path = std::string("/tmp/") + name;
    // The frame as the canvas's offscreen target holds it (every web frame is drawn through it):
    // the page's own drawing buffer reads back as zeros in Chromium's WebGL 2 (seen: a black PNG).
    RedrawCanvas& canvas = page.app->canvas;
    if (!canvas.target || canvas.target->width() != fbW || canvas.target->height() != fbH)
        return "no frame drawn yet";
    const std::string err = writeImageAtomic(path, canvas.target->readback(), ImageFormat::Png);
    if (!err.empty()) return err;
    download(path);
    where = std::string("a download, ") + name;
    return {};
}

int runWindowFrames(std::unique_ptr<WindowApp> app) {
    page.app = app.release(); // lives as long as the page
    emscripten_set_main_loop_arg(webFrame, page.app, 0, false);
    return kExitOk;
}

} // namespace slerpviz

// The page's calls (page.js, Module.ccall).
extern "C" {

// Opens a scene file or a lesson deck at path (the packaged lessons, or a file the page copied
// from its file picker): a deck is presented from its first step; a scene ends a deck. Errors
// go to the status line and change nothing. Returns 0, or the exit code the desktop would give.
EMSCRIPTEN_KEEPALIVE int slerpviz_web_open(const char* path) {
    using namespace slerpviz;
    if (!page.app) return kExitSoftware;
    WindowApp& app = *page.app;
    const std::string shown = std::filesystem::path(path).filename().string();
    DeckLoad deck = loadDeckFile(path);
    if (deck.ok) {
        app.presenter.emplace(std::move(deck.deck), 0.0);
        app.presenter->start(app.scene, app.ui, 1);
        app.ui.status = "opened the deck " + shown;
        app.ui.statusIsError = false;
        return 0;
    }
    if (isDeckDocument(path)) { // a deck, but a broken one: its own message
        app.ui.status = "open failed (scene kept): " + deck.error;
        app.ui.statusIsError = true;
        return deck.exitCode;
    }
    if (!openSceneFile(app.scene, app.ui, path, shown)) return kExitDataErr;
    app.presenter.reset();
    app.ui.deckActive = false;
    return 0;
}

// The scene as it is now, downloaded as a scene file (the panels' "save" with its name).
EMSCRIPTEN_KEEPALIVE int slerpviz_web_save() {
    using namespace slerpviz;
    if (!page.app) return kExitSoftware;
    WindowApp& app = *page.app;
    const std::string name = baseName(app.ui.scenePath.empty() ? "scene.json" : app.ui.scenePath);
    const std::string path = "/tmp/" + name;
    if (std::string err = saveSceneFile(path, app.scene, app.ui.sceneRoom); !err.empty()) {
        app.ui.status = "save failed: " + err;
        app.ui.statusIsError = true;
        return kExitCantCreate;
    }
    download(path);
    app.ui.status = "scene downloaded as " + name;
    app.ui.statusIsError = false;
    return 0;
}

// The scene as it is now, as a scene file's text (for the page's tests and scripts).
EMSCRIPTEN_KEEPALIVE const char* slerpviz_web_scene() {
    static std::string json;
    json = slerpviz::page.app ? slerpviz::sceneToJson(slerpviz::page.app->scene) : "";
    return json.c_str();
}

// Where the panels drew the widget called name in the last frame ("h slider", "preset 2", ...;
// UiState::widgetRects), as "x0 y0 x1 y1" in the canvas's pixels; empty when it was not drawn.
EMSCRIPTEN_KEEPALIVE const char* slerpviz_web_widget(const char* name) {
    static std::string rect;
    rect.clear();
    if (!slerpviz::page.app) return rect.c_str();
    const auto& rects = slerpviz::page.app->ui.widgetRects;
    if (auto it = rects.find(name); it != rects.end())
        rect = std::to_string(it->second.x0) + " " + std::to_string(it->second.y0) + " " +
               std::to_string(it->second.x1) + " " + std::to_string(it->second.y1);
    return rect.c_str();
}

// The S key's screenshot, at the end of the next frame.
EMSCRIPTEN_KEEPALIVE int slerpviz_web_screenshot() {
    if (!slerpviz::page.app) return slerpviz::kExitSoftware;
    slerpviz::page.app->ui.requestScreenshot = true;
    return 0;
}

} // extern "C"
