// Small helpers shared by the panel files (not part of the ui module's interface).
#pragma once

#include "panels.hpp"
#include "render/layout.hpp"
#include "render/palette.hpp"

#include <imgui.h>

#include <functional>
#include <string>
#include <string_view>

namespace slerpviz::uidetail {

inline ImVec4 toImVec4(const glm::vec4& c) {
    return ImVec4(c.r, c.g, c.b, c.a);
}

// The theme the panels are drawn in: drawPanels() sets it from the scene each frame, as ImGui's
// style (applyUiStyle) is set for it; the colours below follow it.
Theme panelTheme();
void setPanelTheme(Theme t);

inline ImVec4 methodImColor(Method m) {
    return toImVec4(methodColor(m, panelTheme()));
}

inline constexpr double kRadToDeg = 180.0 / M_PI;
inline constexpr double kDegToRad = M_PI / 180.0;

// Colours of notes in the panels, readable on the theme's panels (render/palette.hpp).
inline ImVec4 errorColor() {
    return toImVec4(themePalette(panelTheme()).error);
}
inline ImVec4 warnColor() {
    return toImVec4(themePalette(panelTheme()).warn);
}
inline ImVec4 okColor() {
    return toImVec4(themePalette(panelTheme()).ok);
}

void drawReadoutsWindow(SceneState& s, UiState& ui, const RectPx& r);

// Steps of the arrow keys and the h buttons: one tick of the trace (1/ticks of the range), or
// 1/20 without ticks; and h kept in its range (hRange).
double hStep(const SceneState& s);
void clampH(SceneState& s);

// shortcuts.cpp: every queued key press (ui.pendingKeys) handled once, in order, then forgotten.
void handleShortcuts(SceneState& s, UiState& ui);
// H, and the classroom's "hide panels" button: in a deck, the step's hidden panels brought out
// (or its shown ones put away) and back; else all panels hidden or shown.
void togglePanels(SceneState& s, UiState& ui);
// N and the View section's box: the band of numbers (number_band.hpp) on, the shown methods'
// (defaultBand), or off.
void toggleBand(SceneState& s);

// ui_common.cpp: the status line (also printed), and where the last item was drawn
// (UiState::widgetRects).
void setStatus(UiState& ui, std::string text, bool isError);
void noteRect(UiState& ui, const std::string& name);

// Narrow panels (large UI scales, small windows): rows of widgets wrap instead of running past
// the panel's edge, and a field leaves room for its label.
float labelWidth(const char* label); // the visible part (up to "##") and its spacing; 0 if none
float buttonWidth(const char* label);
float checkboxWidth(const char* label); // also radio buttons
// SameLine() when an item itemWidth wide still fits on the line, else the item starts a new one.
void sameLineIfFits(float itemWidth);
// SetNextItemWidth so that the field and its label fill the line (the field at least minEm wide).
void fitField(const char* label, float minEm = 4.0f);

// Text in the panels, as ImGui::Text, TextColored, TextDisabled, TextWrapped and
// TextUnformatted draw it, except where a line wraps (ImGui::PushTextWrapPos, TextWrapped): ImGui
// 1.86 also breaks a line after '.', ',', ';', '!', '?' and '"', and so splits a number at its
// decimal point ("0." then "0000"); these break at blanks only, and split only a word wider than
// the line (a path: after a '/' where they can).
void panelText(const char* fmt, ...) IM_FMTARGS(1);
void panelTextColored(const ImVec4& color, const char* fmt, ...) IM_FMTARGS(2);
void panelTextDisabled(const char* fmt, ...) IM_FMTARGS(1);
void panelTextWrapped(const char* fmt, ...) IM_FMTARGS(1);
void panelTextUnformatted(const char* text);
// The size of text as these draw it wrapped at wrapWidth (a window sized to its text).
ImVec2 panelTextSize(const char* text, float wrapWidth);
// Where breaking at blanks ends text's lines within `width` pixels: text with a '\n' for each
// break (in place of the blank, or inserted where a word wider than the line is split). Measured by
// `widthOf` (ImGui::CalcTextSize in the panels; a parameter so that the rule is tested without a
// font).
std::string breakAtBlanks(std::string_view text, float width,
                          const std::function<float(std::string_view)>& widthOf);

// key_editor.cpp: the editor of key `key` in ui.editMode; name prefixes its widget rects
// ("p axis", "key raw", ...). Returns true when the key changed.
bool keyEditor(const char* label, const char* name, SceneState& s, UiState& ui, KeyEditBuffer& b,
               int key);

// keyframes.cpp: the keyframe list with its buttons, the sequence method (piecewise / SQUAD) and
// sign alignment, the timeline scrubber over [tMin, tMax] with key markers, and the CSV export.
void keyframeList(SceneState& s, UiState& ui);
void sequenceControls(SceneState& s, UiState& ui);
void timeline(SceneState& s, UiState& ui);
void csvExportRow(SceneState& s, UiState& ui);

} // namespace slerpviz::uidetail
