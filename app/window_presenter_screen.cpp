// The presenter screen's window (window_presenter_screen.hpp).
#include "window_presenter_screen.hpp"

#include "window_input.hpp"
#include "window_loop.hpp"

#include "render/gl_api.hpp"
#include "ui/presenter_screen.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <ctime>

namespace slerpviz {

namespace {

// Its text larger than the panels' (UI scale 1.5 at 720 px): read from a step or two away.
constexpr double kPresenterUiScale = 1.5;

// The presenter screen's contexts current for the duration of a scope, the projector's after.
struct PresenterContexts {
    WindowApp& app;
    ImGuiContext* before;
    explicit PresenterContexts(WindowApp& a) : app(a), before(ImGui::GetCurrentContext()) {
        glfwMakeContextCurrent(app.presenterScreen->window);
        ImGui::SetCurrentContext(app.presenterScreen->imgui);
    }
    ~PresenterContexts() {
        ImGui::SetCurrentContext(before);
        glfwMakeContextCurrent(app.window);
    }
};

// Where the teacher's window goes: on another monitor than the projector's window, filling its
// work area; with one monitor below the projector's window where there is room (at least 300 px
// high), else beside it; never over it where it can be helped, so the projector shows the slide
// alone.
void placePresenterScreen(GLFWwindow* projector, GLFWwindow* teacher) {
    int px = 0, py = 0, pw = 0, ph = 0;
    glfwGetWindowPos(projector, &px, &py);
    glfwGetWindowSize(projector, &pw, &ph);
    int count = 0;
    GLFWmonitor** monitors = glfwGetMonitors(&count);
    for (int i = 0; i < count; ++i) {
        int x = 0, y = 0, w = 0, h = 0;
        glfwGetMonitorWorkarea(monitors[i], &x, &y, &w, &h);
        const int cx = px + pw / 2, cy = py + ph / 2;
        if (count > 1 && !(cx >= x && cx < x + w && cy >= y && cy < y + h) && w > 0 && h > 0) {
            glfwSetWindowPos(teacher, x, y);
            glfwSetWindowSize(teacher, w, h);
            return;
        }
    }
    int x = 0, y = 0, w = 0, h = 0;
    if (count > 0) glfwGetMonitorWorkarea(monitors[0], &x, &y, &w, &h);
    const int gap = 40, below = y + h - (py + ph + gap);
    if (below >= 300) {
        glfwSetWindowPos(teacher, px, py + ph + gap);
        glfwSetWindowSize(teacher, std::min(pw, 960), std::min(below, 600));
    } else {
        glfwSetWindowPos(teacher, px + pw + gap, py);
    }
}

} // namespace

std::string openPresenterScreen(WindowApp& app) {
    auto ps = std::make_unique<PresenterScreen>();
    glfwWindowHint(GLFW_SAMPLES, 0);
    glfwWindowHint(GLFW_VISIBLE, GLFW_TRUE);
    ps->window = glfwCreateWindow(960, 600, "slerpviz: presenter", nullptr, nullptr);
    if (!ps->window) return "cannot open the presenter screen's window";
    placePresenterScreen(app.window, ps->window);
    // The teacher's keys in this window drive the deck as in the projector's.
    installKeyCallback(ps->window, app.keys);
    ps->fonts.uiScale = kPresenterUiScale;
    ps->imgui = ImGui::CreateContext();
    app.presenterScreen = std::move(ps);
    try {
        PresenterContexts in(app);
        PresenterScreen& p = *app.presenterScreen;
        glfwSwapInterval(0); // the projector's swap waits for its screen; this one need not
        ImGui::GetIO().IniFilename = nullptr;
        p.gl = std::make_unique<ImGuiDrawGl>();
        int w = 1, h = 1;
        glfwGetFramebufferSize(p.window, &w, &h);
        buildUiFonts(p.fonts, p.ui, w, h);
        p.gl->uploadFonts();
    } catch (const std::exception& e) {
        closePresenterScreen(app);
        return std::string("cannot set up the presenter screen: ") + e.what();
    }
    app.presenterScreen->startTime = glfwGetTime();
    return "";
}

void drawPresenterScreenFrame(WindowApp& app, double dt) {
    if (!app.presenterScreen || !app.presenter) return;
    if (glfwWindowShouldClose(app.presenterScreen->window)) return closePresenterScreen(app);
    PresenterContexts in(app);
    PresenterScreen& p = *app.presenterScreen;
    int w = 1, h = 1;
    glfwGetFramebufferSize(p.window, &w, &h);
    if (w <= 0 || h <= 0) return;
    if (uiFontsOutOfDate(p.fonts, p.ui, w, h)) {
        buildUiFonts(p.fonts, p.ui, w, h);
        p.gl->uploadFonts();
    }
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(float(w), float(h));
    io.DeltaTime = dt > 0.0 ? float(dt) : 1.0f / 60.0f;
    ImGui::NewFrame();
    drawPresenterScreen(presenterPage(app.presenter->deck(), app.presenter->cursor(),
                                      glfwGetTime() - p.startTime, std::time(nullptr)),
                        p.ui);
    ImGui::Render();
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, w, h);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    p.gl->render(ImGui::GetDrawData());
    glfwSwapBuffers(p.window);
}

void closePresenterScreen(WindowApp& app) {
    if (!app.presenterScreen) return;
    PresenterScreen& p = *app.presenterScreen;
    if (p.imgui) {
        ImGuiContext* before = ImGui::GetCurrentContext();
        if (p.window) glfwMakeContextCurrent(p.window);
        ImGui::SetCurrentContext(p.imgui);
        p.gl.reset(); // GL objects: in their own context
        ImGui::DestroyContext(p.imgui);
        ImGui::SetCurrentContext(before == p.imgui ? nullptr : before);
    }
    if (p.window) glfwDestroyWindow(p.window);
    app.presenterScreen.reset();
    glfwMakeContextCurrent(app.window);
}

} // namespace slerpviz
