// The ImGui panels of the visualizer: they read and edit SceneState (what the user set) and
// UiState (transient UI-only state). They only call ImGui widgets: no GLFW, no GL, no window, so
// the window (app/window_command.cpp) and the headless renderer (src/headless) draw the same
// panels, and the tests drive them with a backend-less ImGui context.
//
// Frame order for a caller (window or headless):
//   loadFonts(scale) + applyUiStyle(scale, highContrast)   once, and again when ui.fontRebuild
//   ImGui::NewFrame(); drawPanels(scene, ui); ImGui::Render(); then draw the scene, then ImGui.
// The panels sit where the renderer's frameLayout() leaves room: a controls column on the left
// edge and a readouts window in the top-right corner above the graph (see panelsLayout()).
#pragma once

#include "core/rotation.hpp"
#include "scene/scene.hpp"

#include <map>
#include <string>

namespace slerpviz {

// How a key (p, q, or the selected sequence key) is typed in.
enum class KeyEditMode { AxisAngle, Euler, Raw };

// Keyboard shortcuts read from io.KeysDown[]. The values are GLFW's key codes, which the GLFW
// backend writes into io.KeysDown (ImGui 1.86: native key indices); the window checks that they
// agree with GLFW_KEY_* at compile time. Headless callers and tests set io.KeysDown[code].
enum ShortcutKey : int {
    kKeyDigit1 = 49, // '1'..'9' are 49..57: presets
    kKeyH = 72,      // hide/show panels
    kKeyR = 82,      // reset the view
    kKeyS = 83,      // screenshot
    kKeySpace = 32,  // play / pause
    kKeyRight = 262,
    kKeyLeft = 263,
    kKeyDown = 264,
    kKeyUp = 265,
    kKeyF11 = 300,   // fullscreen
};

// Typed-in text of one key being edited: kept apart from the key's quaternion so that a raw
// w,x,y,z entry can be non-unit (or zero) while typing without ever putting a NaN in the scene.
struct KeyEditBuffer {
    int key = -1;                  // index into sequence.keys this buffer was filled from
    double axis[3] = {0, 0, 1};
    double angleDeg = 0.0;
    double eulerDeg[3] = {0, 0, 0};
    double raw[4] = {1, 0, 0, 0};  // w, x, y, z
    std::string error;             // e.g. "zero-length quaternion: not applied"
    Quatd synced{0, 0, 0, 0};      // the key's value when the buffer was last filled or applied
    EulerOrder syncedOrder = EulerOrder::XYZ;
};

// Where the panels are, in pixels of ImGui's display (origin top-left).
struct PanelsRect {
    float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    bool contains(float x, float y) const { return x >= x0 && x < x1 && y >= y0 && y < y1; }
};
struct PanelsLayout {
    PanelsRect controls; // left column
    PanelsRect readouts; // top-right window
};
PanelsLayout panelsLayout(float displayW, float displayH, float uiScale);

struct UiState {
    KeyEditMode editMode = KeyEditMode::AxisAngle;
    EulerOrder editEulerOrder = EulerOrder::XYZ;
    KeyEditBuffer edit[2];         // [0]: p (or the selected key), [1]: q
    bool keyboardShortcuts = true; // number keys, arrows, H, R, S, F11, space

    // Requests for the window to act on after drawPanels (the panels cannot do these themselves).
    bool requestScreenshot = false;
    bool requestFullscreenToggle = false;
    bool requestResetView = false;
    bool fontRebuild = false;      // uiScale or contrast changed: call loadFonts/applyUiStyle again
    float loadedFontScale = 0.0f;  // the scale the current atlas was built at

    // The arcball drag of the object (driven by the window; the panels show whether it is on).
    bool arcballEnabled = true;
    bool arcballDragging = false;

    // Scene file box, and the CSV export beside it (the bytes of `slerpviz sample --scene`).
    std::string scenePath = "scene.json";
    std::string csvPath = "samples.csv";
    int csvSteps = 100;

    // Keyframe list: the time being typed into key timeEditKey's field (applied, or refused with
    // a message, when the field is left), and the last edit's message.
    int timeEditKey = -1;
    double timeEditValue = 0.0;
    std::string keyframeMessage;
    bool keyframeMessageIsError = false;

    // Homework panel: r = (axis, angle), r^h by the closed form and by exp(h log r).
    double hwAxis[3] = {0, 0, 1};
    double hwAngleDeg = 120.0;
    double hwH = 0.5;
    // The homework's answer (the closed form's numbers, p r^h against SLERP) stays hidden until
    // the student asks ("show answer"), or always shown in teacher mode (Classroom section).
    bool homeworkAnswerShown = false;
    bool teacherMode = false;

    // One status line (saved screenshot, loaded file, errors).
    std::string status;
    bool statusIsError = false;

    // Readouts tab to bring to the front on the next frame (0 Live, 1 Equivalence, 2 Homework;
    // -1: leave as the user chose). Reset to -1 once applied.
    int selectTab = -1;
    int lastPreset = -1;           // index of the last preset applied (for the title line)
    bool fullscreen = false;       // shown in the classroom panel; set by the window
    double playDirection = 1.0;    // ping-pong: +1 forwards, -1 backwards

    // Where some widgets were drawn in the last frame, by name ("h slider", "negate q",
    // "p raw", "method slerp", "save", "load", ...): for the headless UI tests (ImGui 1.86 has
    // no test engine) and for anything that points at a control, e.g. a guided tour.
    std::map<std::string, PanelsRect> widgetRects;
};

// Builds the font atlas: DejaVu Sans at 16 px * scale (rasterised at that size, not stretched).
// Clears io.Fonts first. Falls back to ImGui's built-in font (at its size) and returns false when
// the TTF is missing. The caller re-uploads the atlas texture (ImGui_ImplOpenGL3_*FontsTexture).
bool loadFonts(float scale);
// Dark (default) or high-contrast style, sizes scaled by scale. Resets the style first.
void applyUiStyle(float scale, bool highContrast);

// All the panels for one frame, between ImGui::NewFrame() and ImGui::Render().
void drawPanels(SceneState& s, UiState& ui);

// Playback: advances h by dtSec (PlayMode once/loop/ping-pong, playSpeed, durationSec; a
// duration of 0 means 2 s per unit h). Does nothing unless s.playing.
void advancePlayback(SceneState& s, UiState& ui, double dtSec);

// Applies preset index (0..8) to s, keeping the user's view settings (UI scale, contrast, panels,
// camera); sets the status line.
void applyPreset(SceneState& s, UiState& ui, int index);

} // namespace slerpviz
