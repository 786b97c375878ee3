// `slerpviz` (the default command): the interactive visualizer in a GLFW window. This file reads
// the flags, the saved room settings, the scene and the deck; window_loop.hpp opens the window
// and runs its frames (window_input.hpp: keys and mouse; window_canvas.hpp: the drawing). The
// panels (src/ui) and the renderer (src/render) are the same ones `slerpviz render` uses.
#include "cli_common.hpp"
#include "commands.hpp"
#include "exit_codes.hpp"
#include "output_format.hpp"
#include "scene_flags.hpp"
#include "window_loop.hpp"
#include "window_platform.hpp"
#include "window_settings.hpp"

#include "scene/deck.hpp"
#include "scene/scene_rules.hpp"

#include "io/files.hpp"

#include <CLI/CLI.hpp>

#include <string>

namespace slerpviz {

namespace {

constexpr const char* kCmd = "window";
constexpr SizeRule kWindowSize{"window",
                               kMinWindowWidth,
                               kMinWindowHeight,
                               kMaxWindowSide,
                               kDefaultWindowWidth,
                               kDefaultWindowHeight,
                               ", or the size it last had"};

void addWindowFlags(CLI::App& cli, WindowOptions& o) {
    addSceneFlags(cli, o.scene, {.h = true, .size = &kWindowSize});
#ifndef __EMSCRIPTEN__ // a page cannot go fullscreen by itself, nor write files for a script
    auto* fs =
        cli.add_flag("--fullscreen", o.fullscreen, "start fullscreen on the primary monitor");
    cli.add_flag("--windowed", o.windowed,
                 "start in a window (when the saved settings say fullscreen)")
        ->excludes(fs);
    cli.add_option("--frames", o.frames,
                   "run this many frames, then exit (0, the default: until closed)");
    cli.add_option("--screenshot", o.screenshotPath,
                   "with --frames: write the last frame (window and panels) to this image, " +
                       outputFormatList(false) + " by its extension");
#endif
    cli.add_option("--deck", o.deckPath,
                   "lesson deck (JSON) to present: PageDown/space/Right reveal or go on, "
                   "PageUp/Left back, Home/End, a number then Enter jumps");
    cli.add_option("--auto", o.autoSeconds,
                   "with --deck: the unattended mode, a step every SECONDS (1..3600), "
                   "playing, looping, the title large");
    cli.add_option("--step", o.step, "with --deck: the step to open at (1 = the first)");
#ifndef __EMSCRIPTEN__
    cli.add_flag("--presenter", o.presenterScreen,
                 "with --deck: a second window for the teacher (current and next step, the "
                 "step's notes, the clock, the time elapsed); the first shows the slide alone");
#endif
}

// The rules between the flags that CLI11 does not check. Returns an exit code, -1 when they hold.
int checkWindowFlags(const CLI::App& cli, WindowOptions& o) {
    if (o.frames < 0) return fail(kCmd, kExitUsage, "--frames must be 0 (until closed) or more");
    if (o.deckPath.empty()) {
        for (const char* flag : {"--auto", "--step"})
            if (cli.count(flag))
                return fail(kCmd, kExitUsage, std::string(flag) + " needs --deck FILE");
        if (o.presenterScreen) return fail(kCmd, kExitUsage, "--presenter needs --deck FILE");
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
    return -1;
}

// The saved room settings, the scene and the deck into app. Returns an exit code, -1 when done.
int prepareLesson(const CLI::App& cli, WindowApp& app) {
    const WindowOptions& o = app.options;
    // A scripted run (--frames N: tests, screenshots) reads the saved settings but never writes
    // them, so that its --size is not every later window's size.
    app.scripted = o.frames > 0;
    app.configDir = configDir(&app.configProblem);
    if (auto w = loadWindowSettings(app.configDir)) {
        app.geometry = *w;
        if (w->editMode < kKeyEditModes) app.ui.editMode = KeyEditMode(w->editMode);
    }
    // Room settings (README): the flags, else what the scene file sets explicitly, else the saved
    // ones, else the defaults.
    app.scene.uiScale = app.geometry.uiScale;
    app.scene.theme = app.geometry.theme;
    if (int rc = buildScene(kCmd, cli, o.scene, app.scene, &app.ui.sceneRoom); rc >= 0) return rc;
    // "save" writes back where the scene came from; any other existing file it asks about first.
    if (!o.scene.scenePath.empty()) app.ui.scenePath = app.ui.sceneOrigin = o.scene.scenePath;
    if (!app.scene.modelPath.empty()) app.ui.readOnlyInputs.push_back(app.scene.modelPath);
    if (std::string e = outputClobbersInput(o.screenshotPath, {app.scene.modelPath}); !e.empty())
        return fail(kCmd, kExitUsage, "--screenshot: " + e);
    if (!o.deckPath.empty()) {
        DeckLoad load = loadDeckFile(o.deckPath);
        if (!load.ok) return fail(kCmd, load.exitCode, load.error);
        // Its steps' scene files and models: a screenshot never replaces one, nor does "save".
        app.ui.readOnlyInputs = deckInputFiles(load.deck);
        app.ui.readOnlyInputs.push_back(o.deckPath);
        if (std::string e = outputClobbersInput(o.screenshotPath, app.ui.readOnlyInputs);
            !e.empty())
            return fail(kCmd, kExitUsage, "--screenshot: " + e);
        app.presenter.emplace(std::move(load.deck), o.autoSeconds);
        app.presenter->start(app.scene, app.ui, o.step);
    } else {
        app.ui.savedScene = app.scene; // what Ctrl+Q compares with (a deck's steps: nothing)
    }
    if (o.scene.tab) app.ui.selectTab = int(*o.scene.tab);
    if (cli.count("--size")) {
        app.geometry.width = o.scene.width;
        app.geometry.height = o.scene.height;
        app.geometry.x = app.geometry.y = -1;
    }
    return -1;
}

} // namespace

int runWindowCommand(int argc, char** argv) {
    CLI::App cli{
        "The interactive visualizer of SLERP vs LERP.\n"
        "Mouse: drag to orbit, drag the object to rotate the selected key, wheel to zoom;\n"
        "in the S3 view a drag turns it in 4D, a right drag orbits, the wheel zooms.\n"
        "Keys: 1-9 presets, arrows and PageUp/PageDown step h, Home/End first/last key, "
        "space or P play/pause, H panels, Q the S3 view, C component curves, B or . black-out, "
        "R view, S screenshot, F11 fullscreen, Esc leave it, Ctrl+Q quit.\n"
        "With no display use `slerpviz render` instead.\n" +
            std::string(kRotationFormsHelp),
        "slerpviz"};
    // On the heap: in a browser the app outlives this function (window_platform.hpp).
    auto app = std::make_unique<WindowApp>();
    addWindowFlags(cli, app->options);
    if (int rc = parseCli(cli, argc, argv); rc >= 0) return rc;
    if (int rc = checkSceneFlags(kCmd, cli, app->options.scene); rc >= 0) return rc;
    if (int rc = checkWindowFlags(cli, app->options); rc >= 0) return rc;
    if (int rc = prepareLesson(cli, *app); rc >= 0) return rc;

    if (!initWindowApp(*app)) return app->exitCode;
    return runWindowFrames(std::move(app));
}

} // namespace slerpviz
