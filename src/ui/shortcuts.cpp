// The keyboard shortcuts (UiState::pendingKeys, panels.hpp): a lesson deck's presenter keys first
// (when a deck is open), then the window's own. Only edits of SceneState / UiState, and requests
// the window acts on (ui.request*): no GLFW, so the UI tests press keys with KeyPress values.
#include "ui_common.hpp"

#include "scene/number_band.hpp"
#include "scene/presets.hpp"

#include <imgui.h>

#include <string>

namespace slerpviz::uidetail {

namespace {

// The keypad's digits, '.' and Enter do what the main keys do (a clicker with a keypad, a
// laptop's numpad), so they are read as those.
int mainKey(int key) {
    if (key >= kKeyKp0 && key <= kKeyKp9) return kKeyDigit0 + (key - kKeyKp0);
    if (key == kKeyKpDecimal) return kKeyPeriod;
    if (key == kKeyKpEnter) return kKeyEnter;
    return key;
}

// The step number being typed, over the scene (the toast), for as long as it is being typed:
// the teacher sees what Enter will do, and that Esc forgets it.
constexpr const char* kDigitsToast = "go to step ";

void showDigits(UiState& ui) {
    const bool shown = ui.toast.rfind(kDigitsToast, 0) == 0;
    if (ui.deckDigits.empty()) {
        if (shown) ui.toastSeconds = 0.0f;
        return;
    }
    ui.toast = kDigitsToast + ui.deckDigits + "_  (Enter: go there, Esc: forget it)";
    ui.toastIsError = false;
    ui.toastSeconds = kToastSeconds; // kept up while the digits wait for their Enter
}

// Shortcuts a key press gives in a deck (ui.deckActive): true when it was a deck key.
bool deckShortcut(UiState& ui, const KeyPress& k) {
    auto request = [&](PresenterAction a, int slide = 0) {
        if (!k.repeat) ui.presenterRequests.push_back({a, slide});
        ui.deckDigits.clear();
    };
    // The unattended mode gives way to the first key, which does nothing else: the step stays
    // as the tour showed it, whole, not one stage on with its reveals hidden.
    // Off at once: a second key in the same frame is the deck's again.
    if (ui.deckTour) {
        request(PresenterAction::StopTour);
        ui.deckTour = false;
        return true;
    }
    switch (k.key) {
    case kKeyPageDown:
    case kKeySpace:
    case kKeyRight: request(PresenterAction::Next); return true;
    case kKeyPageUp:
    case kKeyLeft: request(PresenterAction::Back); return true;
    case kKeyHome: request(PresenterAction::First); return true;
    case kKeyEnd: request(PresenterAction::Last); return true;
    case kKeyEnter:
        if (!ui.deckDigits.empty()) request(PresenterAction::JumpTo, std::stoi(ui.deckDigits));
        return true;
    case kKeyEscape:
        // Esc forgets a number being typed, and only that (it does not also leave fullscreen).
        if (ui.deckDigits.empty()) return false;
        ui.deckDigits.clear();
        return true;
    default: break;
    }
    if (k.key >= kKeyDigit0 && k.key <= kKeyDigit9) {
        // Six digits are more slides than any deck has, and stoi cannot overflow on them.
        if (!k.repeat && ui.deckDigits.size() < 6) ui.deckDigits += char('0' + (k.key - kKeyDigit0));
        return true;
    }
    return false;
}

// The window's own shortcuts: true when k is one of their keys (whether or not it acted).
bool windowShortcut(SceneState& s, UiState& ui, const KeyPress& k) {
    switch (k.key) {
    case kKeyPageDown:
    case kKeyRight:
    case kKeyUp: s.h += hStep(s); clampH(s); return true;
    case kKeyPageUp:
    case kKeyLeft:
    case kKeyDown: s.h -= hStep(s); clampH(s); return true;
    default: break;
    }
    if (k.repeat) return true; // only the h steps repeat while a key is held
    switch (k.key) {
    case kKeyHome:
    case kKeyEnd:
        // The first or last key: p or q (0 or 1, not the extrapolated range's ends), or the
        // sequence's first or last key time.
        if (k.key == kKeyHome) s.h = s.isTwoKey() ? 0.0 : s.tMin();
        if (k.key == kKeyEnd) s.h = s.isTwoKey() ? 1.0 : s.tMax();
        return true;
    case kKeyH: togglePanels(s, ui); return true;
    case kKeyN: toggleBand(s); return true;
    case kKeyR: ui.requestResetView = true; return true;
    case kKeyS: ui.requestScreenshot = true; return true;
    case kKeySpace:
    case kKeyP: s.playing = !s.playing; return true;
    case kKeyQ: s.views.s3 = !s.views.s3; return true;
    case kKeyC: s.views.components = !s.views.components; return true;
    case kKeyB:
    case kKeyPeriod: ui.blackout = true; return true; // back: handleKey, any key
    // A request per press: F11 twice in one frame is back where it was. Esc leaves fullscreen
    // only when the window is fullscreen once this frame's requests are done.
    case kKeyF11: ui.requestFullscreenToggle = !ui.requestFullscreenToggle; return true;
    case kKeyEscape:
        if (ui.fullscreen != ui.requestFullscreenToggle) ui.requestFullscreenToggle = !ui.requestFullscreenToggle;
        return true;
    default: break;
    }
    if (k.key < kKeyDigit1 || k.key >= kKeyDigit1 + kPresetCount) return false;
    applyPreset(s, ui, k.key - kKeyDigit1);
    return true;
}

// Ctrl+Q: quit, asking first when the scene has unsaved edits.
void quitKey(const SceneState& s, UiState& ui) {
    if (ui.quitAsked || !hasUnsavedEdits(s, ui)) {
        ui.requestQuit = true;
        return;
    }
    ui.quitAsked = true;
    showToast(ui, "The scene has unsaved edits: Ctrl+Q again quits without saving them, any other "
                  "key stays.", true);
}

// One key press: out of the black-out (any key: back to the picture, and nothing else, so that
// no reveal happens unseen), a quit being asked for (any other key stays), the presenter's deck
// keys (when a deck is open), then the window's own, which forget a slide number being typed.
void handleKey(SceneState& s, UiState& ui, KeyPress k) {
    k.key = mainKey(k.key);
    if (ui.quitAsked && !(k.key == kKeyQ && (k.mods & kModCtrl))) {
        ui.quitAsked = false;
        ui.toastSeconds = 0.0f;
    }
    if ((k.mods & kModCtrl) && k.key == kKeyQ) return quitKey(s, ui);
    if (k.mods & (kModCtrl | kModAlt | kModSuper)) return;
    if (ui.blackout) {
        if (!k.repeat) ui.blackout = false;
        return;
    }
    if (ui.deckActive && deckShortcut(ui, k)) return;
    if (windowShortcut(s, ui, k)) ui.deckDigits.clear();
}

// The clicker's keys reach the deck also while a text field has the keyboard: the field lets
// go of it (focus off every window: ImGui clears the active widget), so that the keys after
// them are shortcuts again.
bool clickerKey(const UiState& ui, const KeyPress& k) {
    return ui.deckActive && (k.key == kKeyPageDown || k.key == kKeyPageUp);
}

} // namespace

void toggleBand(SceneState& s) {
    if (s.band.empty())
        s.band = defaultBand(s);
    else
        s.band.clear();
}

void togglePanels(SceneState& s, UiState& ui) {
    if (!ui.deckActive) {
        // Panels a scene hides come out with H (a student asks "what if"); else H toggles.
        if (s.showUi && !s.views.controls && !s.views.readouts)
            s.views.controls = s.views.readouts = true;
        else
            s.showUi = !s.showUi;
        return;
    }
    if (const auto before = ui.deckPanelsBeforeH) { // the second press: as the deck had them
        s.showUi = before->showUi;
        s.views.controls = before->controls;
        s.views.readouts = before->readouts;
        ui.deckPanelsBeforeH.reset();
        return;
    }
    ui.deckPanelsBeforeH = UiState::PanelsShown{s.showUi, s.views.controls, s.views.readouts};
    if (s.showUi && s.views.controls && s.views.readouts) {
        s.showUi = false; // the step shows them all: put them away
    } else {
        s.showUi = true; // bring out what the step hides
        s.views.controls = s.views.readouts = true;
    }
}

void handleShortcuts(SceneState& s, UiState& ui) {
    const ImGuiIO& io = ImGui::GetIO();
    size_t handled = ui.pendingKeys.size();
    if (ui.keyboardShortcuts) {
        bool letGo = false;
        for (size_t i = 0; i < ui.pendingKeys.size(); ++i) {
            const KeyPress& k = ui.pendingKeys[i];
            const size_t requests = ui.presenterRequests.size();
            if (!io.WantTextInput || letGo) {
                handleKey(s, ui, k);
            } else if (clickerKey(ui, k)) {
                ImGui::SetWindowFocus(nullptr);
                letGo = true;
                handleKey(s, ui, k);
            }
            // A deck move ends the frame's keys: those after it wait for the next frame, so that
            // they act on the step the move shows (an H pressed after Enter brings out the new
            // step's panels, not the old step's, which the move would put back).
            if (ui.presenterRequests.size() != requests) {
                handled = i + 1;
                break;
            }
        }
    }
    ui.pendingKeys.erase(ui.pendingKeys.begin(), ui.pendingKeys.begin() + long(handled));
    // A click also ends the unattended mode (on a panel it does what it does there too).
    if (ui.deckTour)
        for (int b = 0; b < 3; ++b)
            if (ImGui::IsMouseClicked(b)) {
                ui.presenterRequests.push_back({PresenterAction::StopTour, 0});
                break;
            }
    showDigits(ui);
}

} // namespace slerpviz::uidetail
