// The window's keys and mouse (window_input.hpp).
#include "window_input.hpp"

#include "render/layout.hpp"
#include "ui/arcball.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>

#include <algorithm>

namespace slerpviz {

// The panels' shortcut keys and modifier bits are GLFW's codes (ui.pendingKeys, filled below).
static_assert(kKeyDigit0 == GLFW_KEY_0 && kKeyDigit1 == GLFW_KEY_1 && kKeyDigit9 == GLFW_KEY_9 &&
              kKeyH == GLFW_KEY_H && kKeyR == GLFW_KEY_R && kKeyS == GLFW_KEY_S &&
              kKeySpace == GLFW_KEY_SPACE && kKeyRight == GLFW_KEY_RIGHT &&
              kKeyLeft == GLFW_KEY_LEFT && kKeyDown == GLFW_KEY_DOWN && kKeyUp == GLFW_KEY_UP &&
              kKeyF11 == GLFW_KEY_F11 && kKeyPageUp == GLFW_KEY_PAGE_UP &&
              kKeyPageDown == GLFW_KEY_PAGE_DOWN && kKeyHome == GLFW_KEY_HOME &&
              kKeyEnd == GLFW_KEY_END && kKeyEscape == GLFW_KEY_ESCAPE &&
              kKeyEnter == GLFW_KEY_ENTER && kKeyKpEnter == GLFW_KEY_KP_ENTER);
static_assert(kModShift == GLFW_MOD_SHIFT && kModCtrl == GLFW_MOD_CONTROL &&
              kModAlt == GLFW_MOD_ALT && kModSuper == GLFW_MOD_SUPER);

namespace {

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

// A press that starts a drag in the S^3 view: a left drag turns it in 4D, a right drag orbits
// its camera; the wheel zooms it.
void startS3Drag(ViewInput& v, SceneState& s, const ImGuiIO& io) {
    if (io.MouseClicked[0])
        v.drag = Drag::S3Turn;
    else if (io.MouseClicked[1])
        v.drag = Drag::S3Orbit;
    if (io.MouseWheel != 0.0f) zoomCamera(s.s3View.camera, io.MouseWheel);
}

// A press that starts a drag in the scene: the arcball on the object, else an orbit; the wheel
// zooms.
void startSceneDrag(ViewInput& v, SceneState& s, const UiState& ui, const ImGuiIO& io,
                    const ImVec2& mouse, int fbW, int fbH) {
    if (io.MouseClicked[0]) {
        const ObjectDisc disc = objectDisc(s, fbW, fbH);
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
    if (io.MouseWheel != 0.0f) zoomCamera(s.camera, io.MouseWheel);
}

// What the drag under way does with the mouse's move since the frame before.
void continueDrag(const ViewInput& v, SceneState& s, const ImVec2& mouse, int fbW, int fbH) {
    const float dx = mouse.x - v.last.x, dy = mouse.y - v.last.y;
    switch (v.drag) {
    case Drag::S3Turn:
        s.s3View.rotation =
            normalisedRotation(s.s3View.rotation.then(s3DragRotation(s, fbW, fbH, dx, dy)));
        break;
    case Drag::S3Orbit: orbitCamera(s.s3View.camera, dx, dy, float(fbH)); break;
    case Drag::Orbit: orbitCamera(s.camera, dx, dy, float(fbH)); break;
    case Drag::Arcball: {
        const ObjectDisc disc = objectDisc(s, fbW, fbH);
        const Quatd d = arcballDelta(s.camera, disc, {v.last.x, v.last.y}, {mouse.x, mouse.y});
        Quatd& k = s.sequence.keys[size_t(s.selectedKey)].q;
        if (auto unit = safeNormalize(d * k)) k = *unit;
        break;
    }
    case Drag::None: break;
    }
}

} // namespace

void installKeyCallback(GLFWwindow* window, UiState& ui) {
    glfwSetWindowUserPointer(window, &ui);
    glfwSetKeyCallback(window, keyCallback);
}

void handleViewMouse(ViewInput& v, SceneState& s, UiState& ui, int fbW, int fbH) {
    const ImGuiIO& io = ImGui::GetIO();
    // Mouse positions are in window coordinates; the frame is in framebuffer pixels.
    const float sx = io.DisplaySize.x > 0 ? float(fbW) / io.DisplaySize.x : 1.0f;
    const float sy = io.DisplaySize.y > 0 ? float(fbH) / io.DisplaySize.y : 1.0f;
    const ImVec2 mouse(io.MousePos.x * sx, io.MousePos.y * sy);
    if (v.drag == Drag::None && !io.WantCaptureMouse) {
        const RectPx s3Room = frameLayout(s, fbW, fbH).s3;
        if (s3Room.contains(glm::vec2(mouse.x, mouse.y)))
            startS3Drag(v, s, io);
        else
            startSceneDrag(v, s, ui, io, mouse, fbW, fbH);
        v.last = mouse;
    }
    if (v.drag != Drag::None && !io.MouseDown[0] && !io.MouseDown[1]) v.drag = Drag::None;
    continueDrag(v, s, mouse, fbW, fbH);
    ui.arcballDragging = v.drag == Drag::Arcball;
    v.last = mouse;
}

} // namespace slerpviz
