// The real window under Xvfb: `slerpviz --frames N --screenshot FILE` must start, draw the scene
// and the panels, write the PNG and exit 0; and the failure paths must exit with their codes.
// Label "app". Each test runs the executable through xvfb-run -a (its own server).
#include "core/rotation.hpp"
#include "output/png.hpp"
#include "render/image.hpp"
#include "render/frame.hpp"
#include "run_process.hpp"
#include "scene/deck.hpp"
#include "scene/presets.hpp"
#include "scene/scene_io.hpp"

#include <stb_image.h>

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <thread>

// Last: Xlib's macros (None, Status, True, ...) would rename things in the headers above.
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <X11/extensions/XTest.h>
#include <X11/keysym.h>

namespace slerpviz {
namespace {

namespace fs = std::filesystem;

struct RunResult {
    int rc = -1;
    std::string out; // stdout and stderr together
};

std::string quote(const std::string& s) { return test::shellQuote(s); }

// cmd through /bin/sh in dir; stdout and stderr together (the tests look for messages in either).
RunResult runShell(const std::string& cmd, const fs::path& dir) {
    const test::ProcessResult p = test::runShell("cd " + quote(dir.string()) + " && " + cmd);
    return {p.exitCode, p.out + p.err};
}

std::string readText(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

bool haveXvfb() { return std::system("command -v xvfb-run >/dev/null 2>&1") == 0; }

// On CI a missing Xvfb is a failure (the set-up script installs it), elsewhere a skip.
#define REQUIRE_XVFB()                                                                             \
    do {                                                                                           \
        if (!haveXvfb()) {                                                                         \
            const char* ci = std::getenv("CI");                                                    \
            if (ci && std::string(ci) == "true") FAIL() << "xvfb-run is missing on CI";            \
            GTEST_SKIP() << "xvfb-run is not installed";                                           \
        }                                                                                          \
    } while (0)

struct Png {
    int w = 0, h = 0;
    std::vector<unsigned char> px; // RGBA
    const unsigned char* at(int x, int y) const { return &px[(size_t(y) * size_t(w) + size_t(x)) * 4]; }
};

Png readPng(const fs::path& path) {
    Png p;
    int n = 0;
    unsigned char* data = stbi_load(path.string().c_str(), &p.w, &p.h, &n, 4);
    if (!data) return p;
    p.px.assign(data, data + size_t(p.w) * size_t(p.h) * 4);
    stbi_image_free(data);
    return p;
}

bool near(const unsigned char* c, int r, int g, int b, int tol) {
    return std::abs(c[0] - r) <= tol && std::abs(c[1] - g) <= tol && std::abs(c[2] - b) <= tol;
}

class WindowTest : public ::testing::Test {
protected:
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        // The process id too: two checkouts running these tests at once must not share a folder.
        dir = fs::temp_directory_path() / ("slerpviz_app_" + std::to_string(::getpid()) + "_" + info->name());
        fs::remove_all(dir);
        fs::create_directories(dir);
    }
    // Kept when the test failed, to look at.
    void TearDown() override {
        if (!HasFailure()) fs::remove_all(dir);
    }
    // The window under its own Xvfb, with a fresh config directory. The X authority file is the
    // test's own (-f): xvfb-run's temporary directory for it failed to be removed once in a CI
    // run (`rm -r` racing the server's exit; xvfb-run then exits 5 whatever the window did).
    RunResult window(const std::string& args, const std::string& env = "") {
        return runShell("env XDG_CONFIG_HOME=" + quote((dir / "config").string()) + " " + env +
                            " xvfb-run -a -f " + quote((dir / "Xauthority").string()) +
                            " -s '-screen 0 1600x1000x24' " + quote(SLERPVIZ_EXE) + " " + args,
                        dir);
    }
    // The config directory's window.json, as an interactive run would have saved it.
    fs::path saveSettings(const std::string& json) {
        const fs::path conf = dir / "config" / "slerpviz";
        fs::create_directories(conf);
        std::ofstream(conf / "window.json") << json;
        return conf;
    }
    fs::path dir;
};

// WindowBg (0.07, 0.08, 0.10) at alpha 0.94 over the renderer's background (0.11, 0.12, 0.15).
constexpr int kPanelR = 19, kPanelG = 21, kPanelB = 26;
constexpr int kBgR = 28, kBgG = 31, kBgB = 38; // the renderer's background, 0.11, 0.12, 0.15

TEST_F(WindowTest, ScreenshotShowsPanelsAndScene) {
    REQUIRE_XVFB();
    const RunResult r = window("--frames 5 --size 1280x720 --screenshot shot.png");
    ASSERT_EQ(r.rc, 0) << r.out;
    EXPECT_NE(r.out.find("shot.png"), std::string::npos) << r.out; // says where
    const Png img = readPng(dir / "shot.png");
    ASSERT_EQ(img.w, 1280);
    ASSERT_EQ(img.h, 720);
    // Written atomically: nothing else beside it that starts with its name (the temporary is
    // "shot.png.tmp-XXXXXX", see io/output_file.cpp; any other scheme starts with the name too).
    for (const auto& e : fs::directory_iterator(dir)) {
        const std::string name = e.path().filename().string();
        EXPECT_TRUE(name == "shot.png" || name.rfind("shot.png", 0) != 0) << "left behind: " << name;
    }

    std::set<unsigned> colours;
    for (size_t i = 0; i < img.px.size(); i += 4)
        colours.insert(unsigned(img.px[i]) << 16 | unsigned(img.px[i + 1]) << 8 | img.px[i + 2]);
    EXPECT_GT(colours.size(), 500u) << "image is (nearly) uniform";

    // Each panel's rectangle, as the one layout places it, holds a panel: mostly its background,
    // with text (bright pixels); the graph's holds its plot (bright axes, labels and curves) on a
    // background other than the scene's. A panel drawn elsewhere, or not at all, fails here.
    const FrameLayout lay = frameLayout(SceneState{}, 1280, 720);
    auto inside = [&](const RectPx& box, const char* what, bool panelBackground) {
        ASSERT_FALSE(box.empty()) << what << " has no place in the layout";
        int panel = 0, total = 0, bright = 0, sceneBg = 0;
        for (int y = int(box.y0) + 4; y < int(box.y1) - 4; y += 2)
            for (int x = int(box.x0) + 4; x < int(box.x1) - 4; x += 2) {
                ++total;
                panel += near(img.at(x, y), kPanelR, kPanelG, kPanelB, 4);
                sceneBg += near(img.at(x, y), kBgR, kBgG, kBgB, 2);
                bright += img.at(x, y)[0] > 150 || img.at(x, y)[1] > 150;
            }
        if (panelBackground) {
            EXPECT_GT(panel, total * 3 / 10) << "no ImGui window in the " << what;
        }
        EXPECT_GT(bright, total / 200) << "no text in the " << what;
        EXPECT_LT(sceneBg, total / 2) << "the " << what << " is the scene's background";
    };
    inside(lay.controls, "controls panel", true);
    inside(lay.readouts, "readouts panel", true);
    inside(lay.graph, "graph", false);

    // Scene: around the scene's centre (frameLayout) the object and axes differ from the
    // background; far in the bottom-left corner of the scene area it is background.
    int object = 0, box = 0;
    for (int y = int(lay.sceneCenterPx.y) - 60; y < int(lay.sceneCenterPx.y) + 60; ++y)
        for (int x = int(lay.sceneCenterPx.x) - 60; x < int(lay.sceneCenterPx.x) + 60; ++x) {
            ++box;
            object += !near(img.at(x, y), kBgR, kBgG, kBgB, 20);
        }
    EXPECT_GT(object, box / 5) << "no object at the scene's centre";
}

TEST_F(WindowTest, WithoutADisplayExits69AndPointsToRender) {
    const RunResult r = runShell("env -u DISPLAY -u WAYLAND_DISPLAY " + quote(SLERPVIZ_EXE) + " --frames 1", dir);
    EXPECT_EQ(r.rc, 69) << r.out;
    EXPECT_NE(r.out.find("slerpviz render"), std::string::npos) << r.out;
}

TEST_F(WindowTest, MissingSceneFileExits66BeforeOpeningAWindow) {
    const RunResult r = runShell("env -u DISPLAY " + quote(SLERPVIZ_EXE) + " --scene nowhere.json", dir);
    EXPECT_EQ(r.rc, 66) << r.out;
}

// Each deck step shows its own model in the window too (it kept the opening step's): the
// unattended mode moves from step 1 to step 2 after 1 s (60 frames), and step 2 names a
// tetrahedron in one deck and no model in the other; the screenshots at frame 75 differ.
TEST_F(WindowTest, EachDeckStepShowsItsOwnModel) {
    REQUIRE_XVFB();
    std::ofstream(dir / "tet.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n"
                                      "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
    const std::string scene = R"({"format": "slerpviz-scene", "version": 1, "keys": [{"time": 0,)"
                              R"( "quat": [1,0,0,0]}, {"time": 1, "quat": [0.7071,0,0,0.7071]}])";
    for (const char* model : {"tet.obj", ""})
        std::ofstream(dir / (std::string(*model ? "tet" : "plane") + ".json"))
            << R"({"format": "slerpviz-deck", "version": 1, "steps": [{"title": "one", "scene": )"
            << scene << R"(}}, {"title": "two", "scene": )" << scene << R"(, "model": ")" << model
            << R"("}}]})";
    for (const char* deck : {"tet", "plane"}) {
        const RunResult r = window(std::string("--deck ") + deck +
                                   ".json --auto 1 --frames 75 "
                                   "--size 320x240 --screenshot " +
                                   deck + ".png");
        ASSERT_EQ(r.rc, 0) << r.out;
        EXPECT_NE(r.out.find("step 2 / 2"), std::string::npos) << r.out;
    }
    std::ifstream a(dir / "tet.png", std::ios::binary), b(dir / "plane.png", std::ios::binary);
    const std::string tet((std::istreambuf_iterator<char>(a)), {}),
        plane((std::istreambuf_iterator<char>(b)), {});
    EXPECT_FALSE(tet.empty());
    EXPECT_NE(tet, plane) << "step 2 did not show its model";
}

TEST_F(WindowTest, ScreenshotWithoutFramesIsAUsageError) {
    const RunResult r = runShell(quote(SLERPVIZ_EXE) + " --screenshot x.png", dir);
    EXPECT_EQ(r.rc, 64) << r.out;
}

TEST_F(WindowTest, GlBelow33Exits69WithAClearMessage) {
    REQUIRE_XVFB();
    // Mesa then offers at most 3.0, so the 3.3 core context cannot be made.
    const RunResult r = window("--frames 1", "MESA_GL_VERSION_OVERRIDE=3.0 MESA_GLSL_VERSION_OVERRIDE=130");
    EXPECT_EQ(r.rc, 69) << r.out;
    EXPECT_NE(r.out.find("OpenGL 3.3"), std::string::npos) << r.out;
}

TEST_F(WindowTest, BrokenShaderExits70WithFileStageAndLog) {
    REQUIRE_XVFB();
    const fs::path shaders = dir / "shaders";
    fs::copy(fs::path(SLERPVIZ_SOURCE_DIR) / "shaders", shaders);
    std::ofstream(shaders / "mesh.frag") << "void main() { this is not glsl; }\n";
    const RunResult r = window("--frames 1 --screenshot never.png", "SLERPVIZ_SHADER_DIR=" + quote(shaders.string()));
    EXPECT_EQ(r.rc, 70) << r.out;
    EXPECT_NE(r.out.find("mesh.frag"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("fragment"), std::string::npos) << r.out;
    EXPECT_FALSE(fs::exists(dir / "never.png"));
}

// Saved settings (what an interactive run writes when it closes) open the next window at
// their size and UI scale; a scripted run (--frames) reads them but never writes them.
TEST_F(WindowTest, SavedSettingsApplyAndScriptedRunsLeaveThemAlone) {
    REQUIRE_XVFB();
    const fs::path conf = saveSettings(R"({"x": -1, "y": -1, "width": 1440, "height": 810, "ui_scale": 1.5})");
    const std::string before = readText(conf / "window.json");
    const RunResult r = window("--frames 2 --screenshot again.png");
    ASSERT_EQ(r.rc, 0) << r.out;
    const Png img = readPng(dir / "again.png");
    EXPECT_EQ(img.w, 1440);
    EXPECT_EQ(img.h, 810);
    ASSERT_EQ(window("--frames 2 --size 640x400 --ui-scale 2").rc, 0);
    EXPECT_EQ(readText(conf / "window.json"), before) << "a scripted run rewrote the settings";
    EXPECT_FALSE(fs::exists(conf / "imgui.ini"));
}

// Room settings (README: Room settings): a lesson that does not set the UI scale or the theme
// leaves the saved ones (./run.sh always passes --scene); a flag beats the saved setting; a
// scene that sets the theme itself beats the saved one, and its silence on the UI scale keeps
// the saved scale. The scene at close (SLERPVIZ_TEST_FINAL_SCENE) says what the window used.
TEST_F(WindowTest, RoomSettingsSurviveALessonFlagsAndExplicitScenesBeatThem) {
    REQUIRE_XVFB();
    const fs::path conf = saveSettings(R"({"width": 1280, "height": 720, "ui_scale": 1.5, "theme": "light"})");
    const std::string before = readText(conf / "window.json");
    const std::string lesson = quote((fs::path(SLERPVIZ_SOURCE_DIR) / "assets/lessons/default.json").string());
    const std::string finalScene = "SLERPVIZ_TEST_FINAL_SCENE=" + quote((dir / "final.json").string());
    auto run = [&](const std::string& args) {
        fs::remove(dir / "final.json");
        const RunResult r = window("--frames 2 " + args, finalScene);
        EXPECT_EQ(r.rc, 0) << args << ": " << r.out;
        const SceneLoad l = loadSceneFile((dir / "final.json").string());
        EXPECT_TRUE(l.ok) << args << ": " << l.error;
        return l.state;
    };
    SceneState s = run("--scene " + lesson + " --screenshot room.png");
    EXPECT_EQ(s.uiScale, 1.5);
    EXPECT_EQ(s.theme, Theme::Light);
    const Png img = readPng(dir / "room.png");
    ASSERT_EQ(img.w, 1280);
    EXPECT_TRUE(near(img.at(640, 10), 247, 247, 250, 6)) << "the light background: " << int(img.at(640, 10)[0]);

    s = run("--scene " + lesson + " --theme dark --ui-scale 2");
    EXPECT_EQ(s.uiScale, 2.0);
    EXPECT_EQ(s.theme, Theme::Dark);

    std::ofstream(dir / "hc.json") << R"({"format": "slerpviz-scene", "version": 1, "view": {"theme": "high-contrast"},
        "keys": [{"time": 0, "quat": [1, 0, 0, 0]}, {"time": 1, "axis": [0, 0, 1], "angle_deg": 90}]})";
    s = run("--scene hc.json");
    EXPECT_EQ(s.theme, Theme::HighContrast);
    EXPECT_EQ(s.uiScale, 1.5);
    s = run("--scene hc.json --theme light");
    EXPECT_EQ(s.theme, Theme::Light);
    EXPECT_EQ(readText(conf / "window.json"), before) << "a scripted run rewrote the settings";
}

// Settings files that are FIFOs (or devices) are not waited on: the window starts with its
// defaults, says so, and they stay what they were.
TEST_F(WindowTest, SettingsThatAreFifosDoNotHangTheStart) {
    REQUIRE_XVFB();
    const fs::path conf = dir / "config" / "slerpviz";
    fs::create_directories(conf);
    ASSERT_EQ(::mkfifo((conf / "window.json").c_str(), 0600), 0);
    ASSERT_EQ(::mkfifo((conf / "imgui.ini").c_str(), 0600), 0);
    const RunResult r = window("--frames 2 --size 640x400 --screenshot fifo.png", "timeout 60");
    ASSERT_EQ(r.rc, 0) << r.out;
    EXPECT_NE(r.out.find("imgui.ini: is a FIFO"), std::string::npos) << r.out;
    EXPECT_EQ(readPng(dir / "fifo.png").w, 640);
    struct stat st {};
    ASSERT_EQ(::lstat((conf / "window.json").c_str(), &st), 0);
    EXPECT_TRUE(S_ISFIFO(st.st_mode));
}

TEST_F(WindowTest, FlagsSetTheScene) {
    REQUIRE_XVFB();
    // A bad rotation flag is a data error before any window opens.
    EXPECT_EQ(runShell(quote(SLERPVIZ_EXE) + " --q 0,0,0,0", dir).rc, 65);
    const RunResult r = window("--frames 2 --size 1000x700 --q 0,0,1@90 --method lerp --method slerp --h 0.5 "
                         "--screenshot flags.png");
    ASSERT_EQ(r.rc, 0) << r.out;
    EXPECT_EQ(readPng(dir / "flags.png").w, 1000);
}

// The window's screenshot and `slerpviz render --scene` of the same saved state show the same
// image. The difference is antialiasing only: the headless target is 4x MSAA, Xvfb's GLX visual
// has no multisampling, so the object's edges differ by up to a full level step while everything
// else is identical. Measured on Xvfb + llvmpipe (Mesa 22.3.6), 1280x720, this scene: mean
// 0.146 channel levels, 0.019 % of channels off by more than 96; the same window against the
// headless render at h = 0.65 instead of 0.6 (a small step of h: the object, the traces' markers
// and the graph's cursor move): mean 0.819, 0.335 %. Tolerances: 3x and 5x the agreement, mean
// 0.45 and 0.1 %, each well short of the h = 0.65 gap, which the test checks they refuse.
struct ImageGap {
    double mean = 0.0, shareOver96 = 0.0;
};
ImageGap imageGap(const Png& a, const Png& b) {
    double sum = 0.0;
    size_t over = 0, n = 0;
    for (size_t i = 0; i < a.px.size(); ++i) {
        if (i % 4 == 3) continue;
        const int d = std::abs(int(a.px[i]) - int(b.px[i]));
        sum += d;
        over += d > 96;
        ++n;
    }
    return {sum / double(n), double(over) / double(n)};
}
constexpr double kWindowMeanTolerance = 0.45, kWindowShareTolerance = 0.001;

TEST_F(WindowTest, ScreenshotMatchesHeadlessRenderOfTheSavedScene) {
    REQUIRE_XVFB();
    SceneState s = presetScene(5); // different axes: form 5 departs
    s.h = 0.6;
    ASSERT_EQ(saveSceneFile((dir / "scene.json").string(), s), "");
    const RunResult w = window("--scene scene.json --frames 3 --size 1280x720 --screenshot window.png");
    ASSERT_EQ(w.rc, 0) << w.out;
    const RunResult h = runShell(quote(SLERPVIZ_EXE) + " render --scene scene.json --size 1280x720 --out headless.png", dir);
    ASSERT_EQ(h.rc, 0) << h.out;
    const Png a = readPng(dir / "window.png"), b = readPng(dir / "headless.png");
    ASSERT_EQ(a.w, b.w);
    ASSERT_EQ(a.h, b.h);
    const ImageGap same = imageGap(a, b);
    std::printf("window vs headless, same h: mean %.3f, %.3f %% over 96\n", same.mean, 100 * same.shareOver96);
    EXPECT_LE(same.mean, kWindowMeanTolerance);
    EXPECT_LE(same.shareOver96, kWindowShareTolerance);
    // A nearby h is told apart by the same measure.
    const RunResult n = runShell(quote(SLERPVIZ_EXE) + " render --scene scene.json --h 0.65 --size 1280x720 --out near.png", dir);
    ASSERT_EQ(n.rc, 0) << n.out;
    const ImageGap near = imageGap(a, readPng(dir / "near.png"));
    std::printf("window vs headless, h 0.65: mean %.3f, %.3f %% over 96\n", near.mean, 100 * near.shareOver96);
    EXPECT_GT(near.mean, kWindowMeanTolerance) << "the tolerances do not tell h = 0.6 from h = 0.65";
    EXPECT_GT(near.shareOver96, kWindowShareTolerance) << "the tolerances do not tell h = 0.6 from h = 0.65";
}

// On a CPU rasteriser the window redraws only what changed from frame to frame (a canvas copied
// to the window): while h plays, its last frame is the one drawn whole every frame, byte for
// byte (SLERPVIZ_WHOLE_FRAMES=1 turns the partial redraw off; --frames makes playback steady).
TEST_F(WindowTest, PartialRedrawsWhilePlayingGiveTheWholeFrames) {
    REQUIRE_XVFB();
    SceneState s = presetScene(1);
    s.playing = true;
    ASSERT_EQ(saveSceneFile((dir / "play.json").string(), s), "");
    const RunResult partial = window("--scene play.json --frames 24 --size 1280x720 --screenshot partial.png",
                                     "SLERPVIZ_TIMING=1");
    ASSERT_EQ(partial.rc, 0) << partial.out;
    // The partial path was taken: after the first frames (drawn whole: nothing drawn yet, then the
    // panels settling) most frames redraw a part, and a part well short of the whole.
    int partialFrames = -1, frames = -1;
    double share = 100;
    const size_t line = partial.out.find(" frames redrawn in part");
    ASSERT_NE(line, std::string::npos) << partial.out;
    ASSERT_EQ(std::sscanf(partial.out.c_str() + partial.out.rfind("slerpviz: ", line), "slerpviz: %d of %d frames redrawn in part, %lf",
                          &partialFrames, &frames, &share), 3) << partial.out;
    EXPECT_GE(frames, 24) << partial.out;
    EXPECT_GE(partialFrames, frames / 2) << partial.out;
    EXPECT_LT(share, 50.0) << partial.out;
    const RunResult whole = window("--scene play.json --frames 24 --size 1280x720 --screenshot whole.png", "SLERPVIZ_WHOLE_FRAMES=1 ");
    ASSERT_EQ(whole.rc, 0) << whole.out;
    const Png a = readPng(dir / "partial.png"), b = readPng(dir / "whole.png");
    ASSERT_EQ(a.w, b.w);
    ASSERT_EQ(a.h, b.h);
    EXPECT_TRUE(a.px == b.px);
    SceneState paused = s;
    paused.playing = false;
    ASSERT_EQ(saveSceneFile((dir / "still.json").string(), paused), "");
    const RunResult still = window("--scene still.json --frames 24 --size 1280x720 --screenshot still.png");
    ASSERT_EQ(still.rc, 0) << still.out;
    EXPECT_FALSE(readPng(dir / "still.png").px == a.px) << "h did not move while playing";
}

// A presenter's clicker: an X client on the window's Xvfb that finds the window, gives it the
// keyboard, taps keys through XTest (the server sees them as a keyboard's) and closes the window
// as a window manager's close button does (WM_DELETE_WINDOW).
class XClient {
public:
    explicit XClient(const std::string& display) : dpy_(XOpenDisplay(display.c_str())) {
        // Windows come and go while the client looks for its window (slerpviz makes its window
        // again without multisampling on llvmpipe): a request about one that just went is a
        // BadWindow error, which Xlib's default handler turns into exit(1). Such a request
        // fails (XFetchName returns 0) and the search goes on.
        XSetErrorHandler([](Display*, XErrorEvent*) -> int { return 0; });
        // Xlib exits the process when the server goes away; say why first (the window died
        // and xvfb-run stopped its server: see out.txt).
        XSetIOErrorHandler([](Display*) -> int {
            std::fprintf(stderr, "the X server went away while the test used it: did the window crash?\n");
            std::_Exit(1);
        });
    }
    ~XClient() {
        if (dpy_) XCloseDisplay(dpy_);
    }
    bool open() const { return dpy_ != nullptr; }
    bool hasXTest() {
        int ev = 0, err = 0, major = 0, minor = 0;
        return XTestQueryExtension(dpy_, &ev, &err, &major, &minor);
    }
    // The mapped top-level window titled `title`, waiting up to `seconds`; 0 if none.
    Window waitForWindow(const std::string& title, double seconds) {
        const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
        while (std::chrono::steady_clock::now() < until) {
            Window root = 0, parent = 0, *children = nullptr;
            unsigned n = 0;
            Window found = 0;
            if (XQueryTree(dpy_, DefaultRootWindow(dpy_), &root, &parent, &children, &n)) {
                for (unsigned i = 0; i < n && !found; ++i) {
                    char* name = nullptr;
                    XWindowAttributes a{};
                    if (XFetchName(dpy_, children[i], &name) && name) {
                        if (title == name && XGetWindowAttributes(dpy_, children[i], &a) && a.map_state == IsViewable)
                            found = children[i];
                        XFree(name);
                    }
                }
                if (children) XFree(children);
            }
            if (found) return found;
            std::this_thread::sleep_for(std::chrono::milliseconds(50));
        }
        return 0;
    }
    void focus(Window w) {
        XSetInputFocus(dpy_, w, RevertToParent, CurrentTime);
        XSync(dpy_, False);
    }
    // n taps of keysym: down for downMs, then up for upMs. Each event is a round trip (XSync),
    // so that the server stamps it when it is sent: flushed alone, the events of a busy machine
    // queued in the socket and the server stamped several presses with the same millisecond,
    // and GLFW 3.3's X11 backend drops a press whose time equals the last press of that key (its
    // filter of the input method's duplicates): WindowTest.QuickKeyTapsEachStepHOnce saw 9 steps
    // for 10 taps in 3 runs of 8 at load 4. A physical key's events carry their own times.
    void tap(KeySym sym, int n, int downMs, int upMs) {
        const KeyCode code = XKeysymToKeycode(dpy_, sym);
        for (int i = 0; i < n; ++i) {
            XTestFakeKeyEvent(dpy_, code, True, CurrentTime);
            XSync(dpy_, False);
            std::this_thread::sleep_for(std::chrono::milliseconds(downMs));
            XTestFakeKeyEvent(dpy_, code, False, CurrentTime);
            XSync(dpy_, False);
            std::this_thread::sleep_for(std::chrono::milliseconds(upMs));
        }
    }
    // Resized by the client itself: with no window manager on Xvfb, the window's minimum size
    // (WM_NORMAL_HINTS) is not enforced, as a window manager that ignores it would not.
    void resize(Window w, unsigned width, unsigned height) {
        XResizeWindow(dpy_, w, width, height);
        XSync(dpy_, False);
    }
    // The minimum size the window asks the window manager for (0x0: none).
    std::pair<int, int> minSize(Window w) {
        XSizeHints hints{};
        long supplied = 0;
        if (!XGetWMNormalHints(dpy_, w, &hints, &supplied) || !(hints.flags & PMinSize))
            return {0, 0};
        return {hints.min_width, hints.min_height};
    }
    // A key held down (true) or let go: for Ctrl+A, Ctrl+Q.
    void key(KeySym sym, bool down) {
        XTestFakeKeyEvent(dpy_, XKeysymToKeycode(dpy_, sym), down ? True : False, CurrentTime);
        XSync(dpy_, False);
    }
    // Characters typed as quick taps (ASCII letters, digits, '.').
    void type(const std::string& text, int downMs, int upMs) {
        for (char c : text) {
            const KeySym sym = c == '.' ? XK_period : XStringToKeysym(std::string(1, c).c_str());
            tap(sym, 1, downMs, upMs);
        }
    }
    // A left click (10 ms down) at (x, y) in the window's pixels.
    void click(Window w, int x, int y) {
        int rx = 0, ry = 0;
        Window child = 0;
        XTranslateCoordinates(dpy_, w, DefaultRootWindow(dpy_), x, y, &rx, &ry, &child);
        XTestFakeMotionEvent(dpy_, -1, rx, ry, CurrentTime);
        XSync(dpy_, False);
        std::this_thread::sleep_for(std::chrono::milliseconds(300)); // a frame sees it there
        XTestFakeButtonEvent(dpy_, 1, True, CurrentTime);
        XSync(dpy_, False);
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
        XTestFakeButtonEvent(dpy_, 1, False, CurrentTime);
        XSync(dpy_, False);
    }
    // The mouse wheel turned `clicks` notches down (X buttons 5) at (x, y) in the window.
    void wheelDown(Window w, int x, int y, int clicks) {
        int rx = 0, ry = 0;
        Window child = 0;
        XTranslateCoordinates(dpy_, w, DefaultRootWindow(dpy_), x, y, &rx, &ry, &child);
        XTestFakeMotionEvent(dpy_, -1, rx, ry, CurrentTime);
        XSync(dpy_, False);
        for (int i = 0; i < clicks; ++i) {
            XTestFakeButtonEvent(dpy_, 5, True, CurrentTime);
            XTestFakeButtonEvent(dpy_, 5, False, CurrentTime);
            XSync(dpy_, False);
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
        }
    }
    // The window as the server shows it, top row first (empty when it cannot be read).
    Image grab(Window w) {
        Image out;
        XWindowAttributes a{};
        if (!XGetWindowAttributes(dpy_, w, &a)) return out;
        XImage* img = XGetImage(dpy_, w, 0, 0, unsigned(a.width), unsigned(a.height), AllPlanes, ZPixmap);
        if (!img) return out;
        out.width = a.width;
        out.height = a.height;
        out.rgba.resize(size_t(a.width) * size_t(a.height) * 4);
        for (int y = 0; y < a.height; ++y)
            for (int x = 0; x < a.width; ++x) {
                const unsigned long px = XGetPixel(img, x, y);
                std::uint8_t* o = &out.rgba[(size_t(y) * size_t(a.width) + size_t(x)) * 4];
                o[0] = std::uint8_t(px >> 16);
                o[1] = std::uint8_t(px >> 8);
                o[2] = std::uint8_t(px);
                o[3] = 255;
            }
        XDestroyImage(img);
        return out;
    }
    // The share of the window's pixels that are black (each channel below 8), as the server
    // shows them.
    double blackShare(Window w) {
        XWindowAttributes a{};
        if (!XGetWindowAttributes(dpy_, w, &a)) return -1.0;
        XImage* img = XGetImage(dpy_, w, 0, 0, unsigned(a.width), unsigned(a.height), AllPlanes, ZPixmap);
        if (!img) return -1.0;
        long black = 0;
        for (int y = 0; y < a.height; ++y)
            for (int x = 0; x < a.width; ++x) {
                const unsigned long px = XGetPixel(img, x, y);
                if ((px & 0xff) < 8 && ((px >> 8) & 0xff) < 8 && ((px >> 16) & 0xff) < 8) ++black;
            }
        XDestroyImage(img);
        return double(black) / (double(a.width) * double(a.height));
    }
    // Sent after the taps on the same connection, so the window gets it after every one of them.
    void close(Window w) {
        XEvent ev{};
        ev.xclient.type = ClientMessage;
        ev.xclient.window = w;
        ev.xclient.message_type = XInternAtom(dpy_, "WM_PROTOCOLS", False);
        ev.xclient.format = 32;
        ev.xclient.data.l[0] = long(XInternAtom(dpy_, "WM_DELETE_WINDOW", False));
        ev.xclient.data.l[1] = CurrentTime;
        XSendEvent(dpy_, w, False, NoEventMask, &ev);
        XSync(dpy_, False);
    }

private:
    Display* dpy_;
};

// Waits up to `seconds` for `path` to hold a whole line; returns it without the newline.
std::string waitForLine(const fs::path& path, double seconds) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < until) {
        const std::string text = readText(path);
        if (const size_t nl = text.find('\n'); nl != std::string::npos) return text.substr(0, nl);
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return "";
}

// Waits up to `seconds` for the window's output (out.txt) to hold `text`; the output then.
std::string waitForOutput(const fs::path& dir, const std::string& text, double seconds) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    std::string out;
    while (std::chrono::steady_clock::now() < until) {
        out = readText(dir / "out.txt");
        if (out.find(text) != std::string::npos) return out;
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return out;
}

// The window in the background under its own Xvfb, in dir; the shell inside writes the display's
// name for the test's X client (returned; empty if none came within 30 s), the outer one the exit
// status into rc.txt, the window's output into out.txt. SLERPVIZ_TEST_FINAL_SCENE makes the
// window save its scene as it closes (final.json).
std::string startWindowInBackground(const fs::path& dir, const std::string& args, const std::string& env = "") {
    const fs::path auth = dir / "Xauthority";
    const std::string inner = "echo \"$DISPLAY\" > display.tmp && mv display.tmp display.txt && "
                              "exec \"$0\" " + args;
    const std::string cmd = "cd " + quote(dir.string()) + " && env XDG_CONFIG_HOME=" +
                            quote((dir / "config").string()) +
                            " SLERPVIZ_TEST_FINAL_SCENE=final.json " + env + " timeout 90 xvfb-run -a -f " +
                            quote(auth.string()) + " -s '-screen 0 1600x1000x24' sh -c " + quote(inner) +
                            " " + quote(SLERPVIZ_EXE) + " > out.txt 2>&1; echo $? > rc.txt";
    if (std::system(("(" + cmd + ") </dev/null >/dev/null 2>&1 &").c_str()) != 0) return "";
    return waitForLine(dir / "display.txt", 30);
}

// Issue 12: a clicker's taps (here 10 ms down, 10 ms up, so that several fall within one frame,
// press and release together) each step h once. io.KeysDown saw at most one press a frame and
// none of a key released within the frame: ten taps moved h six steps.
TEST_F(WindowTest, QuickKeyTapsEachStepHOnce) {
    REQUIRE_XVFB();
    SceneState s;
    s.h = 0.2;
    s.ticks = 20; // a step is 1/20
    ASSERT_EQ(saveSceneFile((dir / "taps.json").string(), s), "");
    const std::string display = startWindowInBackground(dir, "--scene taps.json --size 1280x720");
    ASSERT_FALSE(display.empty()) << "xvfb-run did not start: " << readText(dir / "out.txt");
    const fs::path auth = dir / "Xauthority";
    ::setenv("XAUTHORITY", auth.c_str(), 1);
    {
        XClient x(display);
        ASSERT_TRUE(x.open()) << "cannot open " << display;
        ASSERT_TRUE(x.hasXTest()) << "Xvfb has no XTEST extension";
        const Window w = x.waitForWindow("slerpviz: SLERP vs LERP", 60);
        ASSERT_NE(w, Window(0)) << "no window appeared: " << readText(dir / "out.txt");
        x.focus(w);
        x.tap(XK_Page_Down, 10, 10, 10);
        x.close(w);
    }
    const std::string rc = waitForLine(dir / "rc.txt", 60);
    ASSERT_EQ(rc, "0") << readText(dir / "out.txt");
    const SceneLoad closed = loadSceneFile((dir / "final.json").string());
    ASSERT_TRUE(closed.ok) << closed.error << "\n" << readText(dir / "out.txt");
    EXPECT_NEAR(closed.state.h, 0.7, 1e-9) << "steps of h: " << (closed.state.h - 0.2) * 20;
}

// A lesson deck under the clicker: taps walk the shipped lecture deck through its reveal stages
// and steps, back, to a typed step number and to the end, each tap once; the window says where it
// is after each move (stdout), and that is where the deck model's cursor goes for the same keys.
TEST_F(WindowTest, ClickerTapsWalkTheLectureDeck) {
    REQUIRE_XVFB();
    const std::string deckPath = SLERPVIZ_SOURCE_DIR "/assets/lessons/lecture.json";
    const DeckLoad deck = loadDeckFile(deckPath);
    ASSERT_TRUE(deck.ok) << deck.error;
    const std::string display = startWindowInBackground(dir, "--deck " + quote(deckPath) + " --size 1280x720");
    ASSERT_FALSE(display.empty()) << "xvfb-run did not start: " << readText(dir / "out.txt");
    ::setenv("XAUTHORITY", (dir / "Xauthority").c_str(), 1);
    {
        XClient x(display);
        ASSERT_TRUE(x.open()) << "cannot open " << display;
        const Window w = x.waitForWindow("slerpviz: SLERP vs LERP", 60);
        ASSERT_NE(w, Window(0)) << "no window appeared: " << readText(dir / "out.txt");
        x.focus(w);
        x.tap(XK_Page_Down, 3, 10, 10);
        x.tap(XK_Page_Up, 1, 10, 10);
        x.tap(XK_1, 1, 10, 10);
        x.tap(XK_0, 1, 10, 10);
        x.tap(XK_Return, 1, 10, 10);
        x.tap(XK_End, 1, 10, 10);
        // A frame's keys end at a deck move (the keys after it wait for the next frame, to act
        // on the step it shows): the window is closed once the last move is out.
        waitForOutput(dir, "slerpviz: step " + std::to_string(deck.deck.steps.size()) + " / ", 30);
        x.close(w);
    }
    ASSERT_EQ(waitForLine(dir / "rc.txt", 60), "0") << readText(dir / "out.txt");
    // The same keys through the model: what the window must have printed, move by move.
    DeckCursor c;
    std::vector<std::string> want;
    auto said = [&] {
        const DeckView v = deckViewAt(deck.deck, c);
        want.push_back("slerpviz: step " + v.counter + ": " + v.title + " (stage " + std::to_string(c.stage + 1) +
                       " of " + std::to_string(v.stageCount) + ")");
    };
    said(); // the start
    for (int i = 0; i < 3; ++i)
        if (next(deck.deck, c)) said();
    if (back(deck.deck, c)) said();
    if (jumpTo(deck.deck, c, 10)) said();
    if (last(deck.deck, c)) said();
    std::vector<std::string> got;
    std::istringstream lines(readText(dir / "out.txt"));
    for (std::string line; std::getline(lines, line);)
        if (line.rfind("slerpviz: step ", 0) == 0) got.push_back(line);
    EXPECT_EQ(got, want) << readText(dir / "out.txt");
    ASSERT_EQ(want.size(), 7u); // every tap moved: the deck is long enough for the walk
}

// The centre of a widget as the window printed it last (SLERPVIZ_TEST_WIDGETS=1: "slerpviz:
// widget NAME x0 y0 x1 y1"), waiting up to 30 s for it; {-1, -1} if it never came.
std::pair<int, int> widgetCentre(const fs::path& dir, const std::string& name) {
    const std::string tag = "slerpviz: widget " + name + " ";
    const std::string out = waitForOutput(dir, tag, 30);
    const size_t at = out.rfind(tag);
    if (at == std::string::npos) return {-1, -1};
    float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    if (std::sscanf(out.c_str() + at + tag.size(), "%f %f %f %f", &x0, &y0, &x1, &y1) != 4) return {-1, -1};
    return {int(0.5f * (x0 + x1)), int(0.5f * (y0 + y1))};
}

// Issue 24, a clicker alone drives the lecture, with every frame 150 ms long (a slow projector
// PC; SLERPVIZ_TEST_FRAME_MS) and taps of 10 ms, several to a frame: the tour (--auto) stops at
// the first key and only stops; at every stage each clicker key once (PageDown, PageUp, Right,
// Left, space) and H twice; the black-out and back; the keypad's digits and Enter; a text field
// with the keyboard gets a Backspace tap shorter than a frame (ImGui 1.86 lost it) and lets the
// clicker's PageDown through; Ctrl+Q closes the window. What the window printed, move by move,
// is what the deck model says for the same keys.
TEST_F(WindowTest, EveryClickerKeyAt150MsAFrame) {
    REQUIRE_XVFB();
    const std::string deckPath = SLERPVIZ_SOURCE_DIR "/assets/lessons/lecture.json";
    const DeckLoad deck = loadDeckFile(deckPath);
    ASSERT_TRUE(deck.ok) << deck.error;
    const std::string display =
        startWindowInBackground(dir, "--deck " + quote(deckPath) + " --auto 60 --size 1280x720",
                                "SLERPVIZ_TEST_FRAME_MS=150 SLERPVIZ_TEST_WIDGETS=1");
    ASSERT_FALSE(display.empty()) << "xvfb-run did not start: " << readText(dir / "out.txt");
    ::setenv("XAUTHORITY", (dir / "Xauthority").c_str(), 1);
    // The same keys through the model: what the window must print, move by move.
    DeckCursor c{0, deck.deck.steps[0].stageCount() - 1}; // the tour shows each step whole
    std::vector<std::string> want;
    auto said = [&] {
        const DeckView v = deckViewAt(deck.deck, c);
        want.push_back("slerpviz: step " + v.counter + ": " + v.title + " (stage " + std::to_string(c.stage + 1) +
                       " of " + std::to_string(v.stageCount) + ")");
    };
    said();
    double black = -1.0, picture = -1.0;
    {
        XClient x(display);
        ASSERT_TRUE(x.open()) << "cannot open " << display;
        ASSERT_NE(waitForOutput(dir, "slerpviz: step ", 60).find("slerpviz: step "), std::string::npos)
            << readText(dir / "out.txt");
        const Window w = x.waitForWindow("slerpviz: SLERP vs LERP", 60);
        ASSERT_NE(w, Window(0)) << "no window appeared: " << readText(dir / "out.txt");
        x.focus(w);
        x.tap(XK_Page_Down, 1, 10, 10); // stops the tour, and only that
        want.push_back("slerpviz: tour stopped at step 1 / 12: the keys drive the deck");
        x.tap(XK_Home, 1, 10, 10);
        if (first(deck.deck, c)) said();
        for (size_t i = 0; i + 1 < cursorCount(deck.deck); ++i) {
            x.tap(XK_Page_Down, 1, 10, 10);
            if (next(deck.deck, c)) said();
            x.tap(XK_Page_Up, 1, 10, 10);
            if (back(deck.deck, c)) said();
            x.tap(XK_Right, 1, 10, 10);
            if (next(deck.deck, c)) said();
            x.tap(XK_Left, 1, 10, 10);
            if (back(deck.deck, c)) said();
            x.tap(XK_space, 1, 10, 10);
            if (next(deck.deck, c)) said();
            x.tap(XK_h, 2, 10, 10);
        }
        // Black-out and back: the window as the server shows it, a few frames after each.
        waitForOutput(dir, want.back(), 30);
        x.tap(XK_b, 1, 10, 10);
        std::this_thread::sleep_for(std::chrono::milliseconds(800));
        black = x.blackShare(w);
        x.tap(XK_period, 1, 10, 10);
        std::this_thread::sleep_for(std::chrono::milliseconds(800));
        picture = x.blackShare(w);
        // The keypad: 1, 0, Enter go to step 10.
        x.tap(XK_KP_1, 1, 10, 10);
        x.tap(XK_KP_0, 1, 10, 10);
        x.tap(XK_KP_Enter, 1, 10, 10);
        if (jumpTo(deck.deck, c, 10)) said();
        // A text field with the keyboard: the panels out (H), the scene file's field, its text
        // replaced by "tap.jsonn" and a Backspace tap, then the clicker's PageDown goes on.
        ASSERT_NE(waitForOutput(dir, want.back(), 30).find(want.back()), std::string::npos)
            << readText(dir / "out.txt");
        x.tap(XK_h, 1, 10, 10);
        // The sections above the scene file's folded (a click on each header) until its field
        // is in view: each fold moves the file's header up (waited for, however slow the frames).
        auto clickAndWaitForMove = [&](const std::string& name, const std::string& moves) {
            const auto before = widgetCentre(dir, moves);
            const auto at = widgetCentre(dir, name);
            x.click(w, at.first, at.second);
            for (int tries = 0; tries < 100 && widgetCentre(dir, moves) == before; ++tries)
                std::this_thread::sleep_for(std::chrono::milliseconds(100));
            return widgetCentre(dir, moves) != before;
        };
        std::this_thread::sleep_for(std::chrono::milliseconds(1000)); // the panels drawn
        for (const char* section : {"presets", "keys", "h", "methods"})
            ASSERT_TRUE(clickAndWaitForMove(std::string("header ") + section, "header file"))
                << section << "\n" << readText(dir / "out.txt");
        const auto header = widgetCentre(dir, "header file");
        x.click(w, header.first, header.second);
        ASSERT_NE(waitForOutput(dir, "slerpviz: widget scene path", 30).find("widget scene path"), std::string::npos)
            << readText(dir / "out.txt");
        const auto field = widgetCentre(dir, "scene path");
        ASSERT_TRUE(field.first >= 0 && field.second < 600) << field.second << readText(dir / "out.txt");
        x.click(w, field.first, field.second);
        std::this_thread::sleep_for(std::chrono::milliseconds(400));
        x.key(XK_Control_L, true);
        x.tap(XK_a, 1, 10, 10);
        x.key(XK_Control_L, false);
        x.type("tap.jsonn", 10, 10);
        x.tap(XK_BackSpace, 1, 10, 10);
        x.tap(XK_Page_Down, 1, 10, 10);
        if (next(deck.deck, c)) said();
        // The field let go: save the scene under the name typed, then digits are a step number.
        ASSERT_NE(waitForOutput(dir, want.back(), 30).find(want.back()), std::string::npos)
            << readText(dir / "out.txt");
        x.tap(XK_h, 1, 10, 10);
        std::this_thread::sleep_for(std::chrono::milliseconds(1000)); // the panels drawn
        const auto save = widgetCentre(dir, "save");
        ASSERT_TRUE(save.first >= 0 && save.second < 600) << save.second << readText(dir / "out.txt");
        x.click(w, save.first, save.second);
        waitForOutput(dir, "saved scene to", 30);
        x.tap(XK_1, 1, 10, 10);
        x.tap(XK_2, 1, 10, 10);
        x.tap(XK_Return, 1, 10, 10);
        if (jumpTo(deck.deck, c, 12)) said();
        waitForOutput(dir, want.back(), 30);
        x.key(XK_Control_L, true); // Ctrl+Q: no scene edits to lose in a deck, so it quits
        x.tap(XK_q, 1, 10, 10);
        x.key(XK_Control_L, false);
    }
    ASSERT_EQ(waitForLine(dir / "rc.txt", 60), "0") << readText(dir / "out.txt");
    const std::string out = readText(dir / "out.txt");
    std::vector<std::string> got;
    std::istringstream lines(out);
    for (std::string line; std::getline(lines, line);)
        if (line.rfind("slerpviz: step ", 0) == 0 || line.rfind("slerpviz: tour", 0) == 0) got.push_back(line);
    EXPECT_EQ(got, want) << out;
    EXPECT_GT(black, 0.99) << "B blanks the window";
    EXPECT_LT(picture, 0.5) << "'.' brings the picture back";
    EXPECT_TRUE(fs::exists(dir / "tap.json")) << "the Backspace tap reached the field: " << out;
    EXPECT_FALSE(fs::exists(dir / "tap.jsonn")) << "the Backspace tap was lost";
}

// Issue 24's presenter screen: --presenter opens a second window for the teacher beside the
// projector's; its keys drive the deck too; it shows where the deck is, what comes next and the
// step's notes (the deck's `notes`), the clock and the time elapsed (SLERPVIZ_TEST_WIDGETS says
// where it drew each), and the projector's window is the slide the deck renders, notes nowhere.
TEST_F(WindowTest, PresenterScreenIsASecondWindowWithNotesAndClocks) {
    REQUIRE_XVFB();
    // A two-step deck whose first step has notes (the lecture's scene files, by absolute path).
    const std::string lessons = SLERPVIZ_SOURCE_DIR "/assets/lessons/";
    std::ofstream(dir / "deck.json") << R"({"format": "slerpviz-deck", "version": 1, "steps": [
        {"title": "First", "scene": ")" << lessons << R"(default.json", "show": ["object"],
         "notes": "Ask first: which is faster?\nThen reveal the graph.",
         "reveal": [{"show": ["graph"]}]},
        {"title": "Second", "scene": ")" << lessons << R"(default.json"}]})";
    const DeckLoad deck = loadDeckFile((dir / "deck.json").string());
    ASSERT_TRUE(deck.ok) << deck.error;
    ASSERT_EQ(deck.deck.steps[0].notes, "Ask first: which is faster?\nThen reveal the graph.");
    const std::string display = startWindowInBackground(dir, "--deck deck.json --presenter --size 1024x600",
                                                        "SLERPVIZ_TEST_WIDGETS=1");
    ASSERT_FALSE(display.empty()) << "xvfb-run did not start: " << readText(dir / "out.txt");
    ::setenv("XAUTHORITY", (dir / "Xauthority").c_str(), 1);
    Image teacher, projector;
    {
        XClient x(display);
        ASSERT_TRUE(x.open()) << "cannot open " << display;
        ASSERT_NE(waitForOutput(dir, "slerpviz: widget presenter notes", 60).find("presenter notes"),
                  std::string::npos)
            << readText(dir / "out.txt");
        const Window main = x.waitForWindow("slerpviz: SLERP vs LERP", 60);
        const Window second = x.waitForWindow("slerpviz: presenter", 60);
        ASSERT_NE(main, Window(0)) << readText(dir / "out.txt");
        ASSERT_NE(second, Window(0)) << "no presenter window: " << readText(dir / "out.txt");
        x.focus(second);
        x.tap(XK_Page_Down, 1, 10, 10); // in the teacher's window: the deck's reveal
        ASSERT_NE(waitForOutput(dir, "step 1 / 2: First (stage 2 of 2)", 30).find("stage 2 of 2"), std::string::npos)
            << readText(dir / "out.txt");
        std::this_thread::sleep_for(std::chrono::milliseconds(500));
        teacher = x.grab(second);
        projector = x.grab(main);
        x.close(main);
    }
    ASSERT_EQ(waitForLine(dir / "rc.txt", 60), "0") << readText(dir / "out.txt");
    ASSERT_EQ(writePngAtomic((dir / "teacher.png").string(), teacher), "");
    ASSERT_EQ(writePngAtomic((dir / "projector.png").string(), projector), "");
    const std::string out = readText(dir / "out.txt");
    for (const char* part : {"presenter clock", "presenter now", "presenter next", "presenter notes"})
        EXPECT_NE(out.find(std::string("slerpviz: widget ") + part + " "), std::string::npos) << part << "\n" << out;
    // Text drawn in the teacher's window: more than its background's colour.
    ASSERT_GT(teacher.width, 0);
    std::set<unsigned> colours;
    for (size_t i = 0; i < teacher.rgba.size(); i += 4)
        colours.insert(unsigned(teacher.rgba[i]) << 16 | unsigned(teacher.rgba[i + 1]) << 8 | teacher.rgba[i + 2]);
    EXPECT_GT(colours.size(), 20u) << "the presenter window is blank: see " << dir / "teacher.png";
    // The projector shows the slide as `render --deck` draws that stage: the notes are not on it.
    const RunResult r = runShell(quote(SLERPVIZ_EXE) + " render --deck deck.json --size 1024x600 --out slide_{02}.png", dir);
    ASSERT_EQ(r.rc, 0) << r.out;
    const Png slide = readPng(dir / "slide_02.png");
    ASSERT_EQ(slide.w, projector.width);
    ASSERT_EQ(slide.h, projector.height);
    double sum = 0.0;
    for (size_t i = 0; i < slide.px.size(); ++i)
        if (i % 4 != 3) sum += std::abs(int(slide.px[i]) - int(projector.rgba[i]));
    EXPECT_LE(sum / double(slide.px.size() * 3 / 4), 1.0) << "see " << dir / "projector.png";
}

// The window opens a deck at a step (--step) and shows it as `render --deck` draws it: the same
// picture (one render path), and another step is another picture.
TEST_F(WindowTest, DeckStepsInTheWindowAreRenderDecksImages) {
    REQUIRE_XVFB();
    const std::string deckPath = SLERPVIZ_SOURCE_DIR "/assets/lessons/lecture.json";
    const DeckLoad deck = loadDeckFile(deckPath);
    ASSERT_TRUE(deck.ok) << deck.error;
    const RunResult h = runShell(quote(SLERPVIZ_EXE) + " render --deck " + quote(deckPath) +
                                     " --size 1280x720 --out slide_{02}.png", dir);
    ASSERT_EQ(h.rc, 0) << h.out;
    Png previous;
    for (int step : {2, 3}) {
        const RunResult w = window("--deck " + quote(deckPath) + " --step " + std::to_string(step) +
                                   " --frames 3 --size 1280x720 --screenshot window.png");
        ASSERT_EQ(w.rc, 0) << w.out;
        // The slide of that step's first stage: after every stage of the steps before it.
        int index = 1;
        for (int i = 0; i + 1 < step; ++i) index += deck.deck.steps[size_t(i)].stageCount();
        char name[32];
        std::snprintf(name, sizeof name, "slide_%02d.png", index);
        const Png a = readPng(dir / "window.png"), b = readPng(dir / name);
        ASSERT_EQ(a.w, b.w) << name;
        ASSERT_EQ(a.h, b.h) << name;
        double sum = 0.0;
        for (size_t i = 0; i < a.px.size(); ++i)
            if (i % 4 != 3) sum += std::abs(int(a.px[i]) - int(b.px[i]));
        EXPECT_LE(sum / double(a.px.size() * 3 / 4), 0.75) << "step " << step << " differs from " << name;
        if (!previous.px.empty()) {
            EXPECT_FALSE(previous.px == a.px) << "steps 2 and 3 look the same";
        }
        previous = a;
    }
}

// The scene flags' rules in the window (app/scene_flags.hpp) are render's: --p on a sequence sets
// its first key, the keys between stay. And --screenshot's format follows its extension.
TEST_F(WindowTest, POnASequenceSetsTheFirstKeyAndTheScreenshotIsAJpeg) {
    REQUIRE_XVFB();
    const std::string squad = SLERPVIZ_SOURCE_DIR "/assets/lessons/squad_sequence.json";
    const SceneLoad file = loadSceneFile(squad);
    ASSERT_TRUE(file.ok);
    const RunResult r = window("--scene " + quote(squad) +
                                   " --p 0,1,0@40 --frames 2 --size 640x400 --screenshot shot.JPG",
                               "SLERPVIZ_TEST_FINAL_SCENE=" + quote((dir / "final.json").string()));
    ASSERT_EQ(r.rc, 0) << r.out;
    const SceneLoad closed = loadSceneFile((dir / "final.json").string());
    ASSERT_TRUE(closed.ok) << closed.error;
    const auto& keys = closed.state.sequence.keys;
    ASSERT_EQ(keys.size(), file.state.sequence.keys.size()) << "the sequence was replaced";
    const Quatd p = parseRotation("0,1,0@40").q;
    EXPECT_NEAR(keys[0].q.y, p.y, 1e-12);
    EXPECT_NEAR(keys[0].q.w, p.w, 1e-12);
    for (size_t i = 1; i < keys.size(); ++i) {
        EXPECT_EQ(keys[i].time, file.state.sequence.keys[i].time);
        EXPECT_NEAR(keys[i].q.x, file.state.sequence.keys[i].q.x, 1e-12) << "key " << i;
    }
    const std::string shot = readText(dir / "shot.JPG");
    EXPECT_EQ(shot.rfind("\xff\xd8\xff", 0), 0u) << "not a JPEG";
    int w = 0, h = 0, n = 0;
    unsigned char* px = stbi_load((dir / "shot.JPG").c_str(), &w, &h, &n, 3);
    EXPECT_TRUE(px);
    stbi_image_free(px);
    EXPECT_EQ(w, 640);
    EXPECT_EQ(h, 400);
}

// The first PNG to appear in folder within `seconds` (the S key's screenshot); empty if none.
fs::path waitForScreenshot(const fs::path& folder, double seconds) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < until) {
        std::error_code ec;
        for (const auto& e : fs::directory_iterator(folder, ec))
            if (e.path().extension() == ".png") return e.path();
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    return {};
}

// The S key: a PNG in $XDG_PICTURES_DIR/slerpviz (made when missing), its path said on stdout and
// in the toast (PanelsTest.TheToastShowsOverTheScene).
TEST_F(WindowTest, SKeySavesIntoThePicturesFolder) {
    REQUIRE_XVFB();
    const fs::path pictures = dir / "Pictures";
    ::setenv("XDG_PICTURES_DIR", pictures.c_str(), 1);
    const std::string display = startWindowInBackground(dir, "--size 800x500");
    ::unsetenv("XDG_PICTURES_DIR");
    ASSERT_FALSE(display.empty()) << "xvfb-run did not start: " << readText(dir / "out.txt");
    ::setenv("XAUTHORITY", (dir / "Xauthority").c_str(), 1);
    fs::path saved;
    {
        XClient x(display);
        ASSERT_TRUE(x.open()) << "cannot open " << display;
        const Window w = x.waitForWindow("slerpviz: SLERP vs LERP", 60);
        ASSERT_NE(w, Window(0)) << "no window appeared: " << readText(dir / "out.txt");
        x.focus(w);
        x.tap(XK_s, 1, 30, 30);
        saved = waitForScreenshot(pictures / "slerpviz", 30);
        x.close(w);
    }
    ASSERT_EQ(waitForLine(dir / "rc.txt", 60), "0") << readText(dir / "out.txt");
    ASSERT_FALSE(saved.empty()) << "no screenshot in " << pictures / "slerpviz"
                                << ": " << readText(dir / "out.txt");
    EXPECT_EQ(saved.filename().string().rfind("slerpviz-", 0), 0u) << saved;
    EXPECT_EQ(readPng(saved).w, 800);
    EXPECT_NE(readText(dir / "out.txt").find("slerpviz: screenshot saved: " + saved.string()),
              std::string::npos)
        << readText(dir / "out.txt");
    for (const auto& e : fs::directory_iterator(dir))
        EXPECT_NE(e.path().extension(), ".png")
            << "a screenshot in the working directory: " << e.path();
}

// Issue 28: resized below its minimum (by a window manager that ignores it), to 70x70 and then
// 60x300, the window went down on ImGui's scrollbar assertion with the lesson's unsaved edits.
// It asks for a minimum of 200x150 (--size's), keeps running at any size it gets, takes keys
// there, saves a screenshot of the size it has, and closes with its state.
TEST_F(WindowTest, ResizedBelowItsMinimumItKeepsRunningAndItsState) {
    REQUIRE_XVFB();
    SceneState s;
    s.h = 0.2;
    s.ticks = 20; // a Page Down is 1/20
    ASSERT_EQ(saveSceneFile((dir / "small.json").string(), s), "");
    const fs::path pictures = dir / "Pictures";
    ::setenv("XDG_PICTURES_DIR", pictures.c_str(), 1);
    const std::string display = startWindowInBackground(dir, "--scene small.json --size 640x400");
    ::unsetenv("XDG_PICTURES_DIR");
    ASSERT_FALSE(display.empty()) << "xvfb-run did not start: " << readText(dir / "out.txt");
    ::setenv("XAUTHORITY", (dir / "Xauthority").c_str(), 1);
    fs::path saved;
    {
        XClient x(display);
        ASSERT_TRUE(x.open()) << "cannot open " << display;
        const Window w = x.waitForWindow("slerpviz: SLERP vs LERP", 60);
        ASSERT_NE(w, Window(0)) << "no window appeared: " << readText(dir / "out.txt");
        EXPECT_EQ(x.minSize(w), std::make_pair(200, 150));
        x.focus(w);
        for (const auto& [width, height] : {std::pair{70u, 70u}, std::pair{60u, 300u}}) {
            x.resize(w, width, height);
            std::this_thread::sleep_for(std::chrono::milliseconds(700)); // frames at that size
            x.tap(XK_Page_Down, 1, 30, 30);
        }
        x.tap(XK_s, 1, 30, 30);
        saved = waitForScreenshot(pictures / "slerpviz", 30);
        x.close(w);
    }
    ASSERT_EQ(waitForLine(dir / "rc.txt", 60), "0") << readText(dir / "out.txt");
    ASSERT_FALSE(saved.empty()) << "no screenshot: " << readText(dir / "out.txt");
    const auto png = readPng(saved);
    EXPECT_EQ(png.w, 60);
    EXPECT_EQ(png.h, 300);
    const SceneLoad closed = loadSceneFile((dir / "final.json").string());
    ASSERT_TRUE(closed.ok) << closed.error << "\n" << readText(dir / "out.txt");
    EXPECT_NEAR(closed.state.h, 0.3, 1e-9) << "the two Page Downs at 70x70 and 60x300";
}

} // namespace
} // namespace slerpviz
