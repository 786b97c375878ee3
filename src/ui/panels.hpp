// The ImGui panels of the visualizer: they read and edit SceneState (what the user set) and
// UiState (transient UI-only state). They only call ImGui widgets: no GLFW, no GL, no window, so
// the window (app/window_loop.cpp) and the headless renderer (src/headless) draw the same
// panels, and the tests drive them with a backend-less ImGui context.
//
// Frame order for a caller (window or headless):
//   buildUiFonts(scene, ui, w, h)   once, and again when uiFontsOutOfDate()
//   ImGui::NewFrame(); drawPanels(scene, ui); ImGui::Render(); then draw the scene, then ImGui.
// The panels sit where frameLayout() (src/render/layout.hpp) puts them, at its panelScale: the
// caller builds the fonts and style at that scale for the display size (io.DisplaySize).
#pragma once

#include "core/rotation.hpp"
#include "scene/scene.hpp"
#include "scene/scene_io.hpp"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace slerpviz {

// How a key (p, q, or the selected sequence key) is typed in.
// How a key is edited: number fields (axis-angle, Euler, w,x,y,z) or a typed rotation in any of
// the text forms (parseRotation: z@90, euler:XYZ:30,40,50, xyzw:..., as on the command line).
enum class KeyEditMode { AxisAngle, Euler, Raw, Text };
inline constexpr int kKeyEditModes = 4;

// Keyboard shortcuts. The values are GLFW's key codes; the window checks that they agree with
// GLFW_KEY_* at compile time. Shortcuts are read from UiState::pendingKeys (below), never from
// io.KeysDown: a clicker's ~12 ms tap can press and release within one frame, and io.KeysDown
// then never shows it down.
enum ShortcutKey : int {
    kKeyDigit0 = 48, // '0'..'9' are 48..57: '1'..'9' presets; with a deck, digits of a slide number
    kKeyDigit1 = 49,
    kKeyDigit9 = 57,
    kKeyPeriod = 46, // black-out, as B
    kKeyB = 66,      // black-out: the screen blank, a second press returns
    kKeyC = 67,      // the component curves on / off
    kKeyH = 72,      // hide/show panels
    kKeyN = 78,      // the band of numbers on or off (number_band.hpp)
    kKeyP = 80,      // play / pause (also in a deck, where space goes on)
    kKeyQ = 81,      // the S^3 (quaternion) view on / off; with Ctrl: quit
    kKeyR = 82,      // reset the view
    kKeyS = 83,      // screenshot
    kKeySpace = 32,  // play / pause (deck: next)
    kKeyEscape = 256, // leave fullscreen
    kKeyEnter = 257,  // deck: jump to the slide number typed
    kKeyRight = 262,
    kKeyLeft = 263,
    kKeyDown = 264,
    kKeyUp = 265,
    kKeyPageUp = 266,   // what a presenter's clicker sends for "back"
    kKeyPageDown = 267, // ... and for "forward"
    kKeyHome = 268,
    kKeyEnd = 269,
    kKeyF11 = 300,      // fullscreen
    kKeyKp0 = 320,      // the keypad's digits 0..9 (320..329), as the digits
    kKeyKp9 = 329,
    kKeyKpDecimal = 330, // the keypad's '.', as '.'
    kKeyKpEnter = 335,  // the keypad's Enter, as Enter
};

// Modifier bits of a KeyPress: GLFW's GLFW_MOD_* values (the window checks them too).
enum KeyMod : int { kModShift = 0x1, kModCtrl = 0x2, kModAlt = 0x4, kModSuper = 0x8 };

// One key press as the window's key callback saw it (GLFW_PRESS or GLFW_REPEAT; releases are not
// queued). Headless callers and tests push these into UiState::pendingKeys themselves.
struct KeyPress {
    int key = 0;         // a GLFW key code; those that are no ShortcutKey do nothing
    bool repeat = false; // the system's auto-repeat of a held key
    int mods = 0;        // KeyMod bits held at the press
};

// What a presenter asked of a lesson deck (the slides of src/scene/deck.*), while ui.deckActive.
// StopTour: the first key or click of the unattended mode (--auto) ends the tour, and only that.
enum class PresenterAction { Next, Back, First, Last, JumpTo, StopTour };
struct PresenterRequest {
    PresenterAction action = PresenterAction::Next;
    int slide = 0; // JumpTo only: the number typed, as typed (1 = the first slide; not clamped)
    bool operator==(const PresenterRequest& o) const { return action == o.action && slide == o.slide; }
};

// Typed-in text of one key being edited: kept apart from the key's quaternion so that a raw
// w,x,y,z entry can be non-unit (or zero) while typing without ever putting a NaN in the scene.
struct KeyEditBuffer {
    int key = -1;                  // index into sequence.keys this buffer was filled from
    double axis[3] = {0, 0, 1};
    double angleDeg = 0.0;
    double eulerDeg[3] = {0, 0, 0};
    double raw[4] = {1, 0, 0, 0};  // w, x, y, z
    char text[160] = "";           // the text form, applied on Enter
    std::string error;             // e.g. "zero-length quaternion: not applied"
    Quatd synced{0, 0, 0, 0};      // the key's value when the buffer was last filled or applied
    EulerOrder syncedOrder = EulerOrder::XYZ;
};

// Where the panels are, in pixels of ImGui's display (origin top-left).
struct PanelsRect {
    float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    bool contains(float x, float y) const { return x >= x0 && x < x1 && y >= y0 && y < y1; }
};

struct UiState {
    KeyEditMode editMode = KeyEditMode::AxisAngle;
    EulerOrder editEulerOrder = EulerOrder::XYZ;
    KeyEditBuffer edit[2];         // [0]: p (or the selected key), [1]: q
    bool keyboardShortcuts = true; // the keys of pendingKeys below

    // Key presses not yet handled, oldest first: the window's GLFW key callback appends every press
    // and auto-repeat (so a press released in the same frame is still here); drawPanels hands each
    // to the shortcuts exactly once and empties the queue (up to and including a key that makes a
    // deck move: the keys after it wait for the next frame, to act on the step it shows), also
    // when shortcuts are off or a text
    // field has the keyboard (io.WantTextInput: the field gets the keys through ImGui's own
    // callback, and no shortcut fires, except a deck's PageDown / PageUp: the clicker's keys
    // always reach the deck, and the field lets go). Presses with Alt or Super are not
    // shortcuts, nor with Ctrl except Ctrl+Q. The keypad's digits, '.' and Enter are the digits,
    // '.' and Enter.
    //   step h forward: PageDown, Right, Up (repeats too)    back: PageUp, Left, Down (repeats too)
    //   Home / End: h to the first / last key's time (0 / 1 for p and q)
    //   space or P play/pause; 1..9 presets; H panels; R reset view; S screenshot; F11
    //   fullscreen; Q the S^3 view; C the component curves; B or '.' black-out (again: back);
    //   Esc leaves the black-out, else fullscreen (only when fullscreen, or F11 just asked for
    //   it); Ctrl+Q quits (twice when the scene has unsaved edits: requestQuit)
    // Repeats of keys other than the h steps are ignored (holding S takes one screenshot).
    std::vector<KeyPress> pendingKeys;

    // Lesson decks. While deckActive (set by the window when a deck is open) the presenter's keys
    // drive the deck instead of h and the presets: PageDown, space, Right give Next; PageUp, Left
    // give Back; Home / End give First / Last; digits typed then Enter (or the keypad's Enter)
    // give JumpTo(the number typed), and the digits pick no preset; the number is shown over the
    // scene while typed, and Esc forgets it (and does nothing else). Up / Down still step h, the
    // other keys are as above; repeats give no request (a held clicker button is one slide).
    // Any other shortcut key forgets the digits typed so far. While deckTour (the unattended
    // mode runs) the first key press or click gives StopTour and nothing else.
    // H in a deck brings out the panels the step hides (or, where it shows them all, puts them
    // away); the next H puts back what the first changed, and so does the deck's next move:
    // the deck's own panels always follow the deck (deckPanelsBeforeH: as the deck had them).
    // Contract: drawPanels only appends to presenterRequests, oldest first (at most one a frame,
    // see pendingKeys); the window consumes them in order after drawPanels (clamping JumpTo to
    // the deck) and clears the vector. Nothing is queued while deckActive is false.
    bool deckActive = false;
    bool deckTour = false; // the unattended mode (--auto) is running (set by DeckPresenter)
    std::vector<PresenterRequest> presenterRequests;
    std::string deckDigits; // digits typed so far towards a JumpTo (at most 6 kept)
    struct PanelsShown {
        bool showUi, controls, readouts;
    };
    std::optional<PanelsShown> deckPanelsBeforeH;
    // A preset or a scene file opened while a deck is open leaves the deck's scene: the panels set
    // this, DeckPresenter says so in the band and the next deck key returns to the step.
    bool leftDeck = false;

    // The black-out (B or '.'): the window draws a black frame and nothing else until the next
    // B, '.' or Esc. A presenter's way to take the class's eyes off the screen.
    bool blackout = false;
    // Ctrl+Q: the window closes. With unsaved edits (hasUnsavedEdits) the first press only asks
    // (quitAsked, said over the scene) and a second Ctrl+Q quits; any other key stays.
    bool requestQuit = false;
    bool quitAsked = false;
    // The scene as last loaded or saved (the window sets it at the start, "save" and "load"
    // again): what hasUnsavedEdits compares with. Unset: nothing counts as unsaved (a deck).
    std::optional<SceneState> savedScene;

    // Requests for the window to act on after drawPanels (the panels cannot do these themselves).
    bool requestScreenshot = false;
    bool requestFullscreenToggle = false;
    bool requestResetView = false;
    bool fontRebuild = false;      // uiScale or theme changed: call loadFonts/applyUiStyle again
    float loadedFontScale = 0.0f;  // the scale the current atlas was built at

    // The arcball drag of the object (driven by the window; the panels show whether it is on).
    bool arcballEnabled = true;
    bool arcballDragging = false;

    // Scene file box, and the CSV export beside it (the bytes of `slerpviz sample --scene`).
    std::string scenePath = "scene.json";
    // The file the open scene came from (--scene, "load") or was last saved to: "save" writes
    // over it without asking. Over any other existing file it asks first: the first press sets
    // replacePending to that path, a second press with the same path replaces it.
    std::string sceneOrigin;
    std::string replacePending;
    // Files the lesson reads that "save" never writes over (a deck, its steps' scenes, models).
    std::vector<std::string> readOnlyInputs;
    // In a browser (the web build) files come and go through the page: "save" and the CSV
    // export write their file, then append its path to downloads (the page hands it to the
    // user and clears the list), and "load" sets requestFilePicker for the page's file picker.
    bool filesLeaveAsDownloads = false;
    std::vector<std::string> downloads;
    bool requestFilePicker = false;
    // The room settings the open scene file set explicitly (UI scale, theme): saving writes
    // those, and only those, back into it (README: Room settings).
    RoomFields sceneRoom;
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
    // A message over the scene, top centre, for toastSeconds more (counted down by drawPanels):
    // where the eyes are when S is pressed, and shown with the panels hidden too. Set by showToast.
    std::string toast;
    bool toastIsError = false;
    float toastSeconds = 0.0f;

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

// Loads the scene file at path into s as the panels' "load" does: the lesson, not the room (UI
// scale and theme change only where the file sets them), the selected key kept where it can be.
// The status line says what happened (the file named shownAs, or path); on failure s is unchanged.
bool openSceneFile(SceneState& s, UiState& ui, const std::string& path,
                   const std::string& shownAs = "");

// Makes ImGui's allocations throw std::bad_alloc when memory runs out (ImGui itself would use the
// null pointer): an out-of-memory render or window then ends as every other one does (exit 70,
// nothing half written) instead of crashing. Call before ImGui::CreateContext.
void useThrowingImGuiAllocator();

// Builds the font atlas: DejaVu Sans at 16 px * scale (rasterised at that size, not stretched).
// Clears io.Fonts first. Falls back to ImGui's built-in font (at its size) and returns false when
// the TTF is missing. The caller re-uploads the atlas texture (ImGuiDrawGl::uploadFonts).
bool loadFonts(float scale);
// The theme's style (dark, light or high contrast; colours from render/palette.hpp), sizes scaled
// by scale. Resets the style first.
void applyUiStyle(float scale, Theme theme);

// The fonts and style the panels need for s in a display of that size are built at frameLayout's
// panelScale (the UI scale relative to a 720 px high display). Out of date when that scale or the
// contrast changed (ui.fontRebuild): then the caller calls buildUiFonts() and re-uploads the atlas.
bool uiFontsOutOfDate(const SceneState& s, const UiState& ui, int displayW, int displayH);
// loadFonts + applyUiStyle at that scale; sets ui.loadedFontScale and clears ui.fontRebuild.
// Returns loadFonts()'s result (false: the TTF is missing, ImGui's own font is used).
bool buildUiFonts(const SceneState& s, UiState& ui, int displayW, int displayH);

// All the panels for one frame, between ImGui::NewFrame() and ImGui::Render(); and the toast, if
// any (not in a frame that asks for a screenshot: the picture is the scene, not the message).
void drawPanels(SceneState& s, UiState& ui);

// Shows text over the scene for kToastSeconds (the screenshot's path after S).
inline constexpr float kToastSeconds = 4.0f;
void showToast(UiState& ui, std::string text, bool isError);

// Whether s differs from ui.savedScene in what a scene file holds, leaving out what moves by
// itself or belongs to the room (h, playing, the cameras, UI scale, theme, panels shown).
bool hasUnsavedEdits(const SceneState& s, const UiState& ui);

// Playback: advances h by dtSec (PlayMode once/loop/ping-pong, playSpeed, durationSec; a
// duration of 0 means 2 s per unit h). Does nothing unless s.playing.
void advancePlayback(SceneState& s, UiState& ui, double dtSec);

// Applies preset index (0..8) to s, keeping the user's view settings (UI scale, contrast, panels,
// camera); sets the status line.
void applyPreset(SceneState& s, UiState& ui, int index);

} // namespace slerpviz
