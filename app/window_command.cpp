// `slerpviz` (the default command): the interactive visualizer in a GLFW window. main loop as in
// Dear ImGui's example_glfw_opengl3: init, loop (poll, new frame, UI, render, swap), shutdown in
// reverse. The panels (src/ui) and the renderer (src/render) are the same ones the headless
// `slerpviz render` uses; this file only adds the window, the mouse and the screenshot.
#include "cli_common.hpp"
#include "commands.hpp"
#include "exit_codes.hpp"
#include "headless/library_pin.hpp"
#include "output_format.hpp"
#include "scene_flags.hpp"
#include "window_settings.hpp"

#include "scene/deck.hpp"
#include "ui/presenter.hpp"

#include "io/files.hpp"

#include "headless/image_file.hpp"
#include "headless/imgui_diff.hpp"
#include "headless/offscreen.hpp"
#include "render/font_lookup.hpp"
#include "render/frame.hpp"
#include "render/renderer.hpp"
#include "scene/scene_io.hpp"
#include "scene/scene_rules.hpp"
#include "ui/arcball.hpp"
#include "ui/panels.hpp"

#include <glad/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <CLI/CLI.hpp>

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

namespace slerpviz {

// The panels' shortcut keys and modifier bits are GLFW's codes (ui.pendingKeys, filled below).
static_assert(kKeyDigit0 == GLFW_KEY_0 && kKeyDigit1 == GLFW_KEY_1 && kKeyDigit9 == GLFW_KEY_9 &&
              kKeyH == GLFW_KEY_H && kKeyR == GLFW_KEY_R && kKeyS == GLFW_KEY_S &&
              kKeySpace == GLFW_KEY_SPACE && kKeyRight == GLFW_KEY_RIGHT && kKeyLeft == GLFW_KEY_LEFT &&
              kKeyDown == GLFW_KEY_DOWN && kKeyUp == GLFW_KEY_UP && kKeyF11 == GLFW_KEY_F11 &&
              kKeyPageUp == GLFW_KEY_PAGE_UP && kKeyPageDown == GLFW_KEY_PAGE_DOWN &&
              kKeyHome == GLFW_KEY_HOME && kKeyEnd == GLFW_KEY_END && kKeyEscape == GLFW_KEY_ESCAPE &&
              kKeyEnter == GLFW_KEY_ENTER && kKeyKpEnter == GLFW_KEY_KP_ENTER);
static_assert(kModShift == GLFW_MOD_SHIFT && kModCtrl == GLFW_MOD_CONTROL && kModAlt == GLFW_MOD_ALT &&
              kModSuper == GLFW_MOD_SUPER);

namespace {

constexpr const char* kCmd = "window";
constexpr SizeRule kWindowSize{"window",
                               kMinWindowWidth,
                               kMinWindowHeight,
                               kMaxWindowSide,
                               kDefaultWindowWidth,
                               kDefaultWindowHeight,
                               ", or the size it last had"};

struct WindowOptions {
    SceneFlags scene; // --scene, --p, --q, ..., --size, --theme (scene_flags.hpp)
    std::string screenshotPath;
    OutputFormat screenshotFormat = OutputFormat::Png;
    std::string deckPath;       // a lesson deck: the clicker walks its steps
    double autoSeconds = 0.0;   // > 0: the unattended mode, a step every so many seconds
    int step = 1;               // the deck's step to open at
    int frames = 0; // 0: run until closed
    bool fullscreen = false, windowed = false;
};

void glfwErrorCallback(int code, const char* description) {
    std::fprintf(stderr, "slerpviz: GLFW error %d: %s\n", code, description);
}

// Every press and auto-repeat goes into ui.pendingKeys (the window's user pointer is the UiState),
// so that a tap released within the same frame still counts once; ImGui's own callback then sees
// the key too (text fields, navigation). Installed after ImGui_ImplGlfw_InitForOpenGL(window,
// true), in place of the callback that installed, which is why it calls ImGui's itself.
void keyCallback(GLFWwindow* window, int key, int scancode, int action, int mods) {
    ImGui_ImplGlfw_KeyCallback(window, key, scancode, action, mods);
    if (action == GLFW_RELEASE || key == GLFW_KEY_UNKNOWN) return;
    if (auto* ui = static_cast<UiState*>(glfwGetWindowUserPointer(window)))
        ui->pendingKeys.push_back({key, action == GLFW_REPEAT, mods});
}

// Mouse state of the 3D view: what the current left/right drag does.
enum class Drag { None, Orbit, Arcball, S3Turn, S3Orbit };
struct ViewInput {
    Drag drag = Drag::None;
    ImVec2 last{0, 0};
};

// The window-side state: everything that lives between frames apart from SceneState/UiState.
struct App {
    GLFWwindow* window = nullptr;
    std::unique_ptr<Renderer> renderer;
    std::string configDir, iniPath;
    WindowSettings geometry;   // windowed position and size (kept while fullscreen)
    bool fullscreen = false;
    ViewInput view;
    // On a CPU rasteriser the frame is kept in an offscreen canvas, and each frame redraws only
    // what changed since the one before (the scene's items and the panels' triangles, as
    // `render --frames` does), then is copied to the window: playing h at 1080p costs a part of
    // a frame instead of all of it.
    bool redrawChangesOnly = false;
    std::unique_ptr<OffscreenTarget> canvas;
    std::optional<FrameData> drawn; // what the canvas holds
    ImGuiDrawDiff panelsDrawn;
};

// Draws f and the panels into the canvas, only where they changed, and copies it to the window.
void drawChanges(App& app, FrameData&& f, int width, int height) {
    if (!app.canvas || app.canvas->width() != width || app.canvas->height() != height) {
        app.canvas = std::make_unique<OffscreenTarget>(width, height, 0);
        app.drawn.reset();
    }
    app.canvas->bind();
    ImDrawData* panels = ImGui::GetDrawData();
    const SceneOverlay imgui{[&] { return app.panelsDrawn.changedSince(panels); },
                             [&](const PixelRect* r) {
                                 if (r) renderImGuiWithin(panels, *r, ImGui_ImplOpenGL3_RenderDrawData);
                                 else ImGui_ImplOpenGL3_RenderDrawData(panels);
                             }};
    // SLERPVIZ_WHOLE_FRAMES=1: every frame drawn whole into the canvas (to compare, and to measure).
    static const bool wholeFrames = std::getenv("SLERPVIZ_WHOLE_FRAMES") != nullptr;
    app.renderer->drawOver(app.drawn && !wholeFrames ? &*app.drawn : nullptr, f, &imgui);
    app.panelsDrawn.remember(panels);
    app.drawn = std::move(f);
    app.canvas->blitTo(0);
}

// Reads the back buffer (the finished frame, ImGui included) as GL has it: bottom-up rows,
// which the PNG encoder flips (and writes as opaque RGB).
Image readBackBuffer(int width, int height) {
    Image img;
    img.width = width;
    img.height = height;
    img.bottomUp = true;
    img.rgba.resize(size_t(width) * size_t(height) * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadBuffer(GL_BACK);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, img.rgba.data());
    return img;
}

// Rebuilds the font atlas at the panels' scale for this framebuffer and re-uploads it (ImGui's
// GL3 backend keeps one texture), and restyles.
void rebuildFonts(const SceneState& s, UiState& ui, int fbW, int fbH) {
    buildUiFonts(s, ui, fbW, fbH);
    ImGui_ImplOpenGL3_DestroyFontsTexture();
    ImGui_ImplOpenGL3_CreateFontsTexture();
}

void toggleFullscreen(App& app) {
    if (!app.fullscreen) {
        glfwGetWindowPos(app.window, &app.geometry.x, &app.geometry.y);
        glfwGetWindowSize(app.window, &app.geometry.width, &app.geometry.height);
        GLFWmonitor* mon = glfwGetPrimaryMonitor();
        const GLFWvidmode* mode = mon ? glfwGetVideoMode(mon) : nullptr;
        if (!mode) return;
        glfwSetWindowMonitor(app.window, mon, 0, 0, mode->width, mode->height, mode->refreshRate);
        app.fullscreen = true;
    } else {
        glfwSetWindowMonitor(app.window, nullptr, std::max(app.geometry.x, 0), std::max(app.geometry.y, 0),
                             app.geometry.width, app.geometry.height, GLFW_DONT_CARE);
        app.fullscreen = false;
    }
}

// Orbit (left drag off the object, or right drag anywhere), arcball on the selected key (left
// drag on the object), zoom (wheel); only when ImGui does not want the mouse.
void handleViewMouse(App& app, SceneState& s, UiState& ui, int fbW, int fbH) {
    const ImGuiIO& io = ImGui::GetIO();
    // Mouse positions are in window coordinates; the frame is in framebuffer pixels.
    const float sx = io.DisplaySize.x > 0 ? float(fbW) / io.DisplaySize.x : 1.0f;
    const float sy = io.DisplaySize.y > 0 ? float(fbH) / io.DisplaySize.y : 1.0f;
    const ImVec2 mouse(io.MousePos.x * sx, io.MousePos.y * sy);
    ViewInput& v = app.view;
    const RectPx s3Room = frameLayout(s, fbW, fbH).s3;
    if (v.drag == Drag::None && !io.WantCaptureMouse && s3Room.contains(glm::vec2(mouse.x, mouse.y))) {
        // The S^3 view: a left drag turns it in 4D, a right drag orbits its camera, the wheel zooms.
        if (io.MouseClicked[0]) v.drag = Drag::S3Turn;
        else if (io.MouseClicked[1]) v.drag = Drag::S3Orbit;
        if (io.MouseWheel != 0.0f) zoomCamera(s.s3View.camera, io.MouseWheel);
        v.last = mouse;
    } else if (v.drag == Drag::None && !io.WantCaptureMouse) {
        const ObjectDisc disc = objectDisc(s, fbW, fbH);
        if (io.MouseClicked[0]) {
            const bool onObject = ui.arcballEnabled && disc.contains({mouse.x, mouse.y});
            v.drag = onObject ? Drag::Arcball : Drag::Orbit;
            if (onObject) {
                // Show the key being dragged: h jumps to its time and playback stops.
                s.selectedKey = std::clamp(s.selectedKey, 0, int(s.sequence.keys.size()) - 1);
                s.h = s.sequence.keys[size_t(s.selectedKey)].time;
                s.playing = false;
            }
        } else if (io.MouseClicked[1]) {
            v.drag = Drag::Orbit;
        }
        v.last = mouse;
        if (io.MouseWheel != 0.0f) zoomCamera(s.camera, io.MouseWheel);
    }
    if (v.drag != Drag::None && !io.MouseDown[0] && !io.MouseDown[1]) v.drag = Drag::None;
    if (v.drag == Drag::S3Turn) {
        s.s3View.rotation = normalisedRotation(
            s.s3View.rotation.then(s3DragRotation(s, fbW, fbH, mouse.x - v.last.x, mouse.y - v.last.y)));
    } else if (v.drag == Drag::S3Orbit) {
        orbitCamera(s.s3View.camera, mouse.x - v.last.x, mouse.y - v.last.y, float(fbH));
    } else if (v.drag == Drag::Orbit) {
        orbitCamera(s.camera, mouse.x - v.last.x, mouse.y - v.last.y, float(fbH));
    } else if (v.drag == Drag::Arcball) {
        const ObjectDisc disc = objectDisc(s, fbW, fbH);
        const Quatd d = arcballDelta(s.camera, disc, {v.last.x, v.last.y}, {mouse.x, mouse.y});
        Quatd& k = s.sequence.keys[size_t(s.selectedKey)].q;
        if (auto unit = safeNormalize(d * k)) k = *unit;
    }
    ui.arcballDragging = v.drag == Drag::Arcball;
    v.last = mouse;
}

std::string saveScreenshot(const std::string& path, ImageFormat format, int fbW, int fbH) {
    return writeImageAtomic(path, readBackBuffer(fbW, fbH), format);
}

} // namespace

int runWindowCommand(int argc, char** argv) {
    // ---- flags ---------------------------------------------------------------------------------
    CLI::App cli{"The interactive visualizer of SLERP vs LERP.\n"
                 "Mouse: drag to orbit, drag the object to rotate the selected key, wheel to zoom;\n"
                 "in the S3 view a drag turns it in 4D, a right drag orbits, the wheel zooms.\n"
                 "Keys: 1-9 presets, arrows and PageUp/PageDown step h, Home/End first/last key, "
                 "space play/pause, H panels, R view, S screenshot, F11 fullscreen, Esc leave it.\n"
                 "With no display use `slerpviz render` instead.\n" +
                     std::string(kRotationFormsHelp),
                 "slerpviz"};
    WindowOptions o;
    addSceneFlags(cli, o.scene, {.h = true, .size = &kWindowSize});
    auto* fs = cli.add_flag("--fullscreen", o.fullscreen, "start fullscreen on the primary monitor");
    cli.add_flag("--windowed", o.windowed,
                 "start in a window (when the saved settings say fullscreen)")
        ->excludes(fs);
    cli.add_option("--frames", o.frames, "run this many frames, then exit (0, the default: until closed)");
    cli.add_option("--screenshot", o.screenshotPath,
                   "with --frames: write the last frame (window and panels) to this image, " +
                       outputFormatList(false) + " by its extension");
    cli.add_option("--deck", o.deckPath, "lesson deck (JSON) to present: PageDown/space/Right reveal or go on, "
                                         "PageUp/Left back, Home/End, a number then Enter jumps");
    cli.add_option("--auto", o.autoSeconds, "with --deck: the unattended mode, a step every SECONDS (1..3600), "
                                            "playing, looping, the title large");
    cli.add_option("--step", o.step, "with --deck: the step to open at (1 = the first)");
    if (int rc = parseCli(cli, argc, argv); rc >= 0) return rc;
    if (int rc = checkSceneFlags(kCmd, cli, o.scene); rc >= 0) return rc;
    if (o.frames < 0) return fail(kCmd, kExitUsage, "--frames must be 0 (until closed) or more");
    if (o.deckPath.empty()) {
        for (const char* flag : {"--auto", "--step"})
            if (cli.count(flag)) return fail(kCmd, kExitUsage, std::string(flag) + " needs --deck FILE");
    } else {
        // A deck is its own lesson: the flags that would make one scene do not apply to it.
        if (const char* flag = lessonFlagGiven(cli))
            return fail(kCmd, kExitUsage,
                        std::string("--deck and ") + flag + " do not go together");
        if (cli.count("--auto") && !(o.autoSeconds >= 1.0 && o.autoSeconds <= 3600.0))
            return fail(kCmd, kExitUsage, "--auto must be in 1..3600 seconds");
    }
    if (!o.screenshotPath.empty() && o.frames <= 0)
        return fail(kCmd, kExitUsage, "--screenshot needs --frames N (N >= 1)");
    if (!o.screenshotPath.empty())
        if (std::string e =
                outputFormatOf("--screenshot", o.screenshotPath, false, o.screenshotFormat);
            !e.empty())
            return fail(kCmd, kExitUsage, e);
    if (std::string e = outputClobbersInput(o.screenshotPath, {o.scene.scenePath, o.deckPath});
        !e.empty())
        return fail(kCmd, kExitUsage, "--screenshot: " + e);
    // A scripted run (--frames N: tests, screenshots) reads the saved settings but never writes
    // them, so that its --size is not every later window's size.
    const bool scripted = o.frames > 0;

    SceneState scene;
    UiState ui;
    App app;
    app.configDir = configDir();
    if (auto w = loadWindowSettings(app.configDir)) {
        app.geometry = *w;
        if (w->editMode < kKeyEditModes) ui.editMode = KeyEditMode(w->editMode);
    }
    // Room settings (README): the flags, else what the scene file sets explicitly, else the saved
    // ones, else the defaults.
    scene.uiScale = app.geometry.uiScale;
    scene.theme = app.geometry.theme;
    if (int rc = buildScene(kCmd, cli, o.scene, scene, &ui.sceneRoom); rc >= 0) return rc;
    std::optional<DeckPresenter> presenter;
    if (!o.deckPath.empty()) {
        DeckLoad load = loadDeckFile(o.deckPath);
        if (!load.ok) return fail(kCmd, load.exitCode, load.error);
        presenter.emplace(std::move(load.deck), o.autoSeconds);
        presenter->start(scene, ui, o.step);
    }
    if (o.scene.tab) ui.selectTab = int(*o.scene.tab);
    if (cli.count("--size")) {
        app.geometry.width = o.scene.width;
        app.geometry.height = o.scene.height;
        app.geometry.x = app.geometry.y = -1;
    }

    // ---- init: GLFW, window + GL 3.3 core context, glad, ImGui, renderer -------------------------
    const char* display = std::getenv("DISPLAY");
    const char* wayland = std::getenv("WAYLAND_DISPLAY");
    if ((!display || !*display) && (!wayland || !*wayland))
        return fail(kCmd, kExitUnavailable,
                    "no display (DISPLAY and WAYLAND_DISPLAY are not set). To draw without a display "
                    "use `slerpviz render --out FILE.png` (it takes the same scene flags: --scene, "
                    "--p, --q, --h, --method, --size, --theme, --deck ...), or run under xvfb-run.");
    if (const FontChoice& font = defaultFont(); font.path.empty())
        return fail(kCmd, kExitUnavailable, font.problem);
    glfwSetErrorCallback(glfwErrorCallback);
    pinGlLibraries(); // before GLFW can dlclose libGL (see library_pin.hpp)
    if (!glfwInit())
        return fail(kCmd, kExitUnavailable,
                    "cannot open the display (glfwInit failed). To draw without a display use "
                    "`slerpviz render --out FILE.png`.");
    // The window is made hidden with 4 samples, and made again without them when the driver is a
    // CPU rasteriser (a projector PC with no GPU driver gets llvmpipe): there multisampling
    // multiplies every frame's cost (2.5-3x at 1080p), while lines, dots and text are smooth without it.
    auto openWindow = [&](int samples) {
        glfwDefaultWindowHints();
        glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
        glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
        glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
        glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
        glfwWindowHint(GLFW_SAMPLES, samples);
        glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
        // No larger than the monitor (a saved size from a bigger screen, or a typo in --size).
        if (GLFWmonitor* mon = glfwGetPrimaryMonitor())
            if (const GLFWvidmode* mode = glfwGetVideoMode(mon)) {
                app.geometry.width = std::min(app.geometry.width, std::max(mode->width, kMinWindowWidth));
                app.geometry.height = std::min(app.geometry.height, std::max(mode->height, kMinWindowHeight));
            }
        app.window = glfwCreateWindow(app.geometry.width, app.geometry.height, "slerpviz: SLERP vs LERP", nullptr, nullptr);
        if (!app.window) return 0;
        glfwMakeContextCurrent(app.window);
        pinGlLibraries(); // the driver GLX loaded for this context
        return gladLoadGL(glfwGetProcAddress);
    };
    int glVersion = openWindow(4);
    if (app.window && glVersion && isSoftwareRasterizer()) {
        glfwDestroyWindow(app.window);
        glVersion = openWindow(0);
        app.redrawChangesOnly = glVersion != 0;
    }
    if (!app.window) {
        pinGlLibraries(); // the driver GLX loaded while it tried: glfwTerminate would unload it
        glfwTerminate();
        return fail(kCmd, kExitUnavailable,
                    "cannot create an OpenGL 3.3 core context: the graphics driver offers less "
                    "(see the GLFW error above). `slerpviz render` may still work (Mesa's software "
                    "renderer).");
    }
    if (!glVersion || GLAD_VERSION_MAJOR(glVersion) * 10 + GLAD_VERSION_MINOR(glVersion) < 33) {
        glfwDestroyWindow(app.window);
        glfwTerminate();
        return fail(kCmd, kExitUnavailable, "OpenGL 3.3 core is needed; the context offers less.");
    }
    if (app.geometry.x >= 0 && app.geometry.y >= 0) glfwSetWindowPos(app.window, app.geometry.x, app.geometry.y);
    glfwShowWindow(app.window);
    glfwSwapInterval(1); // vsync

    IMGUI_CHECKVERSION();
    useThrowingImGuiAllocator();
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    // imgui.ini read and written by us, not by ImGui's fopen: a FIFO or device there must not
    // hang the start, and the file is replaced atomically like every other.
    app.iniPath = app.configDir.empty() ? std::string() : app.configDir + "/imgui.ini";
    io.IniFilename = nullptr;
    if (!app.iniPath.empty()) {
        const InputFile ini = readInputFile(app.iniPath, kMaxSettingsBytes);
        if (ini.ok) ImGui::LoadIniSettingsFromMemory(ini.bytes.data(), ini.bytes.size());
        else if (ini.exitCode != 66 || ::access(app.iniPath.c_str(), F_OK) == 0)
            note(kCmd, ini.error + " (ignored)");
    }
    ImGui_ImplGlfw_InitForOpenGL(app.window, true);
    glfwSetWindowUserPointer(app.window, &ui);
    glfwSetKeyCallback(app.window, keyCallback);
    ImGui_ImplOpenGL3_Init("#version 330 core");
    {
        int fbW = 1, fbH = 1;
        glfwGetFramebufferSize(app.window, &fbW, &fbH);
        rebuildFonts(scene, ui, fbW, fbH);
    }

    int exitCode = kExitOk;
    try {
        const ModelLoad model = loadObjModel(scene.modelPath.empty() ? defaultModelPath() : scene.modelPath);
        if (!model.ok) throw RenderError(model.error);
        app.renderer = std::make_unique<Renderer>(RendererConfig{}, model.mesh);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "slerpviz window: cannot set up the renderer: %s\n", e.what());
        exitCode = kExitSoftware;
    }
    if ((o.fullscreen || (app.geometry.fullscreen && !o.windowed)) && exitCode == kExitOk) toggleFullscreen(app);

    // ---- loop: poll, new frame, UI, render, swap -------------------------------------------------
    double lastTime = glfwGetTime();
    for (int frame = 1; exitCode == kExitOk && !glfwWindowShouldClose(app.window); ++frame) {
        glfwPollEvents();
        if (glfwGetWindowAttrib(app.window, GLFW_ICONIFIED)) {
            glfwWaitEvents(); // minimised: sleep until something happens
            lastTime = glfwGetTime();
            continue;
        }
        int fbW = 1, fbH = 1;
        glfwGetFramebufferSize(app.window, &fbW, &fbH);
        if (uiFontsOutOfDate(scene, ui, fbW, fbH)) {
            rebuildFonts(scene, ui, fbW, fbH);
            app.drawn.reset(); // new glyphs may sit at the old ones' places: draw the next frame whole
        }
        const double now = glfwGetTime();
        // --frames: time goes 1/60 s a frame, whatever the machine's speed, so that a run (and
        // its screenshot) is the same every time.
        const double dt = o.frames > 0 ? 1.0 / 60.0 : now - lastTime;
        advancePlayback(scene, ui, dt);
        lastTime = now;

        ImGui_ImplOpenGL3_NewFrame();
        ImGui_ImplGlfw_NewFrame();
        ImGui::NewFrame();
        ui.fullscreen = app.fullscreen;
        drawPanels(scene, ui);
        handleViewMouse(app, scene, ui, fbW, fbH);
        if (presenter) {
            presenter->update(scene, ui, dt);
            for (const std::string& move : presenter->takeMoves()) // where the presenter went, for scripts
                std::printf("slerpviz: %s\n", move.c_str());
            std::fflush(stdout);
        }
        ImGui::Render();

        try {
            FrameData f = buildFrame(scene, std::max(fbW, 1), std::max(fbH, 1));
            if (app.redrawChangesOnly) {
                drawChanges(app, std::move(f), std::max(fbW, 1), std::max(fbH, 1));
            } else {
                app.renderer->draw(f);
                ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
            }
        } catch (const std::exception& e) {
            std::fprintf(stderr, "slerpviz window: drawing failed: %s\n", e.what());
            exitCode = kExitSoftware;
            break;
        }

        const bool lastFrame = o.frames > 0 && frame >= o.frames;
        if (ui.requestScreenshot || (lastFrame && !o.screenshotPath.empty())) {
            // --screenshot: that file; the S key: a new name in the pictures folder (created).
            const bool scriptedShot = lastFrame && !o.screenshotPath.empty();
            std::string path = o.screenshotPath, err;
            if (!scriptedShot) {
                const std::string folder = screenshotFolder();
                std::error_code ec;
                std::filesystem::create_directories(folder, ec);
                if (ec) err = "cannot create the folder " + folder + ": " + ec.message();
                path = timestampedScreenshotName(folder);
            }
            if (err.empty())
                err = saveScreenshot(
                    path, scriptedShot ? imageFormat(o.screenshotFormat) : ImageFormat::Png, fbW,
                    fbH);
            const std::string where = std::filesystem::absolute(path).string();
            ui.status = err.empty() ? "screenshot saved: " + where : "screenshot failed: " + err;
            ui.statusIsError = !err.empty();
            // Shown over the scene for a few seconds, where the eyes are when S is pressed.
            showToast(ui, ui.status, ui.statusIsError);
            // A screenshot to standard output ("-") keeps stdout for the PNG alone.
            std::fprintf(err.empty() && path != "-" ? stdout : stderr, "slerpviz: %s\n", ui.status.c_str());
            if (!err.empty() && lastFrame) exitCode = kExitCantCreate;
            ui.requestScreenshot = false;
        }
        if (ui.requestResetView) {
            scene.camera = CameraState{};
            scene.s3View = S3ViewState{}; // its camera and its turn in 4D
            ui.requestResetView = false;
        }
        if (ui.requestFullscreenToggle) {
            toggleFullscreen(app);
            ui.requestFullscreenToggle = false;
        }
        glfwSwapBuffers(app.window);
        if (lastFrame) break;
    }

    // ---- shutdown, in reverse ---------------------------------------------------------------------
    if (!app.fullscreen) {
        glfwGetWindowPos(app.window, &app.geometry.x, &app.geometry.y);
        glfwGetWindowSize(app.window, &app.geometry.width, &app.geometry.height);
    }
    // The room keeps its own settings: a lesson's UI scale or theme (set by its file, unchanged
    // since) is not saved as the room's; one chosen in the panels or by a flag is.
    if (scene.uiScale != ui.sceneRoom.uiScale) app.geometry.uiScale = scene.uiScale;
    if (scene.theme != ui.sceneRoom.theme) app.geometry.theme = scene.theme;
    app.geometry.fullscreen = app.fullscreen;
    app.geometry.editMode = int(ui.editMode);
    if (!app.configDir.empty() && !scripted) {
        if (std::string err = saveWindowSettings(app.configDir, app.geometry); !err.empty())
            note(kCmd, "window settings not saved: " + err);
        size_t iniSize = 0;
        const char* ini = ImGui::SaveIniSettingsToMemory(&iniSize);
        if (std::string err = writeFileAtomic(app.iniPath, std::string_view(ini, iniSize)); !err.empty())
            note(kCmd, "panel layout not saved: " + err);
    }
    // A hidden hook for the app tests (tests/app/app_window_test.cpp): the scene as the window
    // closes, e.g. h after keys sent through XTest. An environment variable, not a flag: no user
    // needs it, and a test's window can be closed by the test's X client, not by --frames.
    if (const char* at = std::getenv("SLERPVIZ_TEST_FINAL_SCENE"); at && *at)
        if (std::string err = saveSceneFile(at, scene, {scene.uiScale, scene.theme}); !err.empty())
            std::fprintf(stderr, "slerpviz: final scene not saved: %s\n", err.c_str());
    app.canvas.reset(); // GL objects: before the context goes
    app.renderer.reset();
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    glfwDestroyWindow(app.window);
    glfwTerminate();
    return exitCode;
}

} // namespace slerpviz
