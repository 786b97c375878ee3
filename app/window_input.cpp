// The window's keys and mouse (window_input.hpp).
#include "window_input.hpp"

#include "render/layout.hpp"
#include "ui/arcball.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>

#include <algorithm>
#include <vector>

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

// Every key event and character waits in forImGui (the window's user pointer is the KeyInput)
// for feedImGuiKeys, which hands it to ImGui and each press and auto-repeat to ui.pendingKeys,
// so that a tap released within the same frame still counts once. Installed after
// ImGui_ImplGlfw_InitForOpenGL(window, true), in place of the callbacks that installed.
void keyCallback(GLFWwindow* window, int key, int scancode, int action, int mods) {
    if (auto* in = static_cast<KeyInput*>(glfwGetWindowUserPointer(window)))
        in->forImGui.push_back({false, key, scancode, action, mods, 0});
}

void charCallback(GLFWwindow* window, unsigned codepoint) {
    if (auto* in = static_cast<KeyInput*>(glfwGetWindowUserPointer(window)))
        in->forImGui.push_back({true, 0, 0, 0, 0, codepoint});
}

// Keys whose state ImGui 1.86 reads: those of io.KeyMap (Tab, the arrows, Enter, Backspace, A
// for Ctrl+A, ...) and the modifiers. A change of any other (a letter typed) changes nothing
// ImGui sees, so it holds nothing back.
bool imguiReads(const ImGuiIO& io, int key) {
    switch (key) {
    case GLFW_KEY_LEFT_CONTROL: case GLFW_KEY_RIGHT_CONTROL: case GLFW_KEY_LEFT_SHIFT:
    case GLFW_KEY_RIGHT_SHIFT: case GLFW_KEY_LEFT_ALT: case GLFW_KEY_RIGHT_ALT:
    case GLFW_KEY_LEFT_SUPER: case GLFW_KEY_RIGHT_SUPER: return true;
    default: break;
    }
    for (int mapped : io.KeyMap)
        if (mapped == key && key >= 0) return true;
    return false;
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

void installKeyCallback(GLFWwindow* window, KeyInput& in) {
    if (!in.window) in.window = window; // the first: the one ImGui's backend was set up for
    glfwSetWindowUserPointer(window, &in);
    glfwSetKeyCallback(window, keyCallback);
    glfwSetCharCallback(window, charCallback);
}

size_t feedImGuiKeys(KeyInput& in) {
    const ImGuiIO& io = ImGui::GetIO();
    // Only a text field being typed in needs each change seen (the panels use no keyboard
    // navigation): otherwise everything goes at once, and nothing waits to land in a field
    // later (a lecture's taps at 150 ms a frame would pile up for seconds).
    const bool trickle = io.WantTextInput;
    std::vector<int> changed; // keys ImGui reads that changed this frame
    bool text = false;
    size_t given = 0;
    while (!in.forImGui.empty()) {
        const ImGuiKeyEvent& e = in.forImGui.front();
        const bool counts =
            trickle && !e.isChar && e.action != GLFW_REPEAT && imguiReads(io, e.key);
        if (counts && (text || std::find(changed.begin(), changed.end(), e.key) != changed.end()))
            break;
        if (trickle && e.isChar && !changed.empty()) break;
        if (counts) changed.push_back(e.key);
        text = text || e.isChar;
        if (e.isChar)
            ImGui_ImplGlfw_CharCallback(in.window, e.codepoint);
        else
            ImGui_ImplGlfw_KeyCallback(in.window, e.key, e.scancode, e.action, e.mods);
        // The shortcuts see a press when ImGui does: a PageDown after a word typed into a field
        // reaches the deck after the word reached the field (which it then lets go of).
        if (!e.isChar && e.action != GLFW_RELEASE && e.key != GLFW_KEY_UNKNOWN && in.ui)
            in.ui->pendingKeys.push_back({e.key, e.action == GLFW_REPEAT, e.mods});
        in.forImGui.pop_front();
        ++given;
    }
    return given;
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
