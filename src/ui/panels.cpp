// The controls column: presets, the keys (axis-angle, Euler angles or raw w,x,y,z), h and
// playback, the methods, the classroom settings and the scene file; and the keyboard shortcuts.
// Only ImGui calls and edits of SceneState / UiState: the window acts on ui.request* afterwards.
#include "panels.hpp"
#include "ui_common.hpp"

#include "scene/presets.hpp"
#include "scene/scene_io.hpp"
#include "render/layout.hpp"
#include "io/files.hpp"
#include "io/quote.hpp"

#include <sys/stat.h>

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <string_view>
#include <cmath>
#include <cstdio>

namespace slerpviz {

using namespace uidetail;

namespace {

void keysSection(SceneState& s, UiState& ui) {
    int mode = int(ui.editMode);
    ImGui::RadioButton("axis-angle", &mode, int(KeyEditMode::AxisAngle));
    sameLineIfFits(checkboxWidth("Euler"));
    ImGui::RadioButton("Euler", &mode, int(KeyEditMode::Euler));
    sameLineIfFits(checkboxWidth("w,x,y,z"));
    ImGui::RadioButton("w,x,y,z", &mode, int(KeyEditMode::Raw));
    sameLineIfFits(checkboxWidth("text"));
    ImGui::RadioButton("text", &mode, int(KeyEditMode::Text));
    ui.editMode = KeyEditMode(mode);
    if (ui.editMode == KeyEditMode::Text)
        panelTextDisabled("as --p takes it (z@90, euler:XYZ:30,40,50); Enter applies");
    if (ui.editMode == KeyEditMode::Euler) {
        ImGui::SetNextItemWidth(ImGui::GetFontSize() * 6.0f);
        if (ImGui::BeginCombo("order (intrinsic)", eulerOrderName(ui.editEulerOrder))) {
            for (EulerOrder o : kEulerOrders)
                if (ImGui::Selectable(eulerOrderName(o), o == ui.editEulerOrder))
                    ui.editEulerOrder = o;
            ImGui::EndCombo();
        }
    }

    // The keyframe list (keyframes.cpp): p and q are its two-key case.
    keyframeList(s, ui);
    sequenceControls(s, ui);
    if (s.isTwoKey()) {
        keyEditor("p (start, h = 0)", "p", s, ui, ui.edit[0], 0);
        keyEditor("q (end, h = 1)", "q", s, ui, ui.edit[1], 1);
    } else {
        const int n = int(s.sequence.keys.size());
        s.selectedKey = std::clamp(s.selectedKey, 0, n - 1);
        char lbl[64];
        std::snprintf(lbl, sizeof lbl, "key %d (t = %.3f s)", s.selectedKey + 1,
                      s.sequence.keys[size_t(s.selectedKey)].time);
        keyEditor(lbl, "key", s, ui, ui.edit[0], s.selectedKey);
    }

    // Which key the arcball drag of the object rotates.
    if (s.isTwoKey()) {
        panelTextUnformatted("drag object rotates:");
        sameLineIfFits(checkboxWidth("p") * 2.0f + ImGui::GetStyle().ItemSpacing.x);
        ImGui::RadioButton("p##drag", &s.selectedKey, 0);
        ImGui::SameLine();
        ImGui::RadioButton("q##drag", &s.selectedKey, 1);
        if (ui.arcballDragging) {
            sameLineIfFits(ImGui::CalcTextSize("(dragging)").x);
            panelTextColored(warnColor(), "(dragging)");
        }
    }

    const Quatd& p = s.p();
    const Quatd& q = s.q();
    // Sequences: negate the selected key (what sign alignment undoes).
    char negLabel[32];
    std::snprintf(negLabel, sizeof negLabel, "negate key %d", s.selectedKey + 1);
    const bool negate = ImGui::Button(s.isTwoKey() ? "negate q" : negLabel);
    noteRect(ui, "negate q");
    if (negate) {
        Quatd& k = s.isTwoKey() ? s.sequence.keys.back().q : s.sequence.keys[size_t(s.selectedKey)].q;
        k = -k;
    }
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("-q is the same rotation as q, on the other side of S^3:\n"
                          "with 'shortest arc' off the path goes the long way round.");
    if (s.isTwoKey()) {
        // Symmetry: Slerp(q, p, 1 - h) = Slerp(p, q, h). With h mirrored the object stays put and
        // the path is the same one, run backwards.
        sameLineIfFits(buttonWidth("swap p, q"));
        if (ImGui::Button("swap p, q")) {
            std::swap(s.sequence.keys.front().q, s.sequence.keys.back().q);
            s.h = 1.0 - s.h;
        }
        noteRect(ui, "swap p q");
        if (ImGui::IsItemHovered())
            ImGui::SetTooltip("Symmetry: Slerp(q, p, 1-h) = Slerp(p, q, h). h becomes 1-h, so the object\n"
                              "stays where it is. When p.q < 0 each side flips its own second key:\n"
                              "the two differ by -1, the same rotation.");
    }
    sameLineIfFits(checkboxWidth("shortest arc"));
    bool shortest = s.path == Path::Shortest;
    if (ImGui::Checkbox("shortest arc", &shortest)) s.path = shortest ? Path::Shortest : Path::AsGiven;
    noteRect(ui, "shortest arc");
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("On: if p.q < 0, q is replaced by -q (same rotation, short arc).\n"
                          "Off: q is used as given.");

    // The sign of p.q: always visible, it decides the arc (sequences: see sign align above).
    if (!s.isTwoKey()) return;
    const double d = dot4(p, q);
    if (d < 0.0) {
        panelTextColored(warnColor(), "p\xC2\xB7q = %+.4f  < 0: %s", d,
                           s.path == Path::Shortest ? "shortest arc uses -q"
                                                    : "long way round (as given)");
    } else {
        panelTextColored(okColor(), "p\xC2\xB7q = %+.4f  \xE2\x89\xA5 0: q is on the short arc", d);
    }
}

// ---- h and playback ------------------------------------------------------------------------

void parameterSection(SceneState& s, UiState& ui) {
    double lo, hi;
    hRange(s, lo, hi);
    fitField(s.isTwoKey() ? "h" : "t");
    ImGui::SliderScalar(s.isTwoKey() ? "h" : "t", ImGuiDataType_Double, &s.h, &lo, &hi,
                        s.isTwoKey() ? "h = %.3f" : "t = %.3f s");
    noteRect(ui, "h slider");
    timeline(s, ui);
    if (s.isTwoKey() && ImGui::Checkbox("extrapolate h: -0.5..1.5", &s.extrapolate)) clampH(s);

    const bool playPressed = ImGui::Button(s.playing ? "pause" : "play", ImVec2(ImGui::GetFontSize() * 4.0f, 0));
    noteRect(ui, "play");
    if (playPressed) {
        s.playing = !s.playing;
        if (s.playing && s.playMode == PlayMode::Once && s.h >= hi) s.h = lo;
    }
    ImGui::SameLine();
    if (ImGui::ArrowButton("##hback", ImGuiDir_Left)) s.h -= hStep(s);
    ImGui::SameLine();
    if (ImGui::ArrowButton("##hfwd", ImGuiDir_Right)) s.h += hStep(s);
    clampH(s);
    const char* modes[] = {"once", "loop", "ping-pong"};
    const float modeW = buttonWidth("ping-pong") + ImGui::GetFrameHeight();
    sameLineIfFits(modeW);
    int mode = int(s.playMode);
    ImGui::SetNextItemWidth(std::max(ImGui::GetContentRegionAvail().x, modeW));
    ImGui::Combo("##playmode", &mode, modes, 3);
    noteRect(ui, "play mode");
    s.playMode = PlayMode(std::clamp(mode, 0, 2));

    const double speedMin = 0.05, speedMax = 4.0;
    // Side by side when both fit at 4 em a field, else one under the other.
    const float field = 4.0f * ImGui::GetFontSize();
    const bool oneLine = 2.0f * field + labelWidth("speed") + labelWidth("duration (s)") +
                             ImGui::GetStyle().ItemSpacing.x <= ImGui::GetContentRegionAvail().x;
    if (oneLine)
        ImGui::SetNextItemWidth(field);
    else
        fitField("speed");
    ImGui::SliderScalar("speed", ImGuiDataType_Double, &s.playSpeed, &speedMin, &speedMax, "%.2fx",
                        ImGuiSliderFlags_Logarithmic);
    if (oneLine) {
        ImGui::SameLine();
        ImGui::SetNextItemWidth(field);
    } else {
        fitField("duration (s)");
    }
    const double durMin = 0.0, durMax = 60.0;
    if (ImGui::DragScalar("duration (s)", ImGuiDataType_Double, &s.durationSec, 0.05f, &durMin,
                          &durMax, s.durationSec > 0.0 ? "%.2f" : "off"))
        s.durationSec = std::clamp(s.durationSec, durMin, durMax);
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("0: the graph shows rad per unit h.\n"
                          "> 0: h runs from 0 to 1 in this many seconds; the graph shows deg/s.");
}

// ---- methods -------------------------------------------------------------------------------

// One method's checkbox in its colour. Short labels ("form 1") keep the grid narrow; the
// formula is in the tooltip and in the Equivalence tab.
void methodCheckbox(SceneState& s, UiState& ui, Method m) {
    const auto it = std::find(s.methods.begin(), s.methods.end(), m);
    bool on = it != s.methods.end();
    const ImVec4 c = methodImColor(m);
    ImGui::PushID(int(m));
    ImGui::PushStyleColor(ImGuiCol_Text, c);
    ImGui::PushStyleColor(ImGuiCol_CheckMark, c);
    ImGui::PushStyleColor(ImGuiCol_Border, c);
    ImGui::PushStyleVar(ImGuiStyleVar_FrameBorderSize, std::max(1.0f, ImGui::GetFontSize() / 10.0f));
    const bool clicked = ImGui::Checkbox(shortMethodLabel(m), &on);
    ImGui::PopStyleVar();
    ImGui::PopStyleColor(3);
    ImGui::PopID();
    noteRect(ui, std::string("method ") + methodName(m));
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", methodLabel(m));
    if (clicked) {
        if (on)
            s.methods.push_back(m);
        else
            s.methods.erase(std::find(s.methods.begin(), s.methods.end(), m));
    }
}

void methodsSection(SceneState& s, UiState& ui) {
    float widest = 0.0f;
    for (Method m : kMethods) widest = std::max(widest, checkboxWidth(shortMethodLabel(m)));
    const float avail = ImGui::GetContentRegionAvail().x, spacing = ImGui::GetStyle().ItemSpacing.x;
    const int cols = std::clamp(int((avail + spacing) / (widest + spacing)), 1, 3);
    const float col = avail / float(cols);
    const float x0 = ImGui::GetCursorPosX();
    for (size_t i = 0; i < kMethods.size(); ++i) {
        if (i % size_t(cols) != 0) ImGui::SameLine(x0 + col * float(i % size_t(cols)));
        methodCheckbox(s, ui, kMethods[i]);
    }
    if (std::find(s.methods.begin(), s.methods.end(), Method::EulerLerp) != s.methods.end()) {
        ImGui::SetNextItemWidth(ImGui::GetFontSize() * 6.0f);
        if (ImGui::BeginCombo("Euler LERP order", eulerOrderName(s.eulerOrder))) {
            for (EulerOrder o : kEulerOrders)
                if (ImGui::Selectable(eulerOrderName(o), o == s.eulerOrder)) s.eulerOrder = o;
            ImGui::EndCombo();
        }
    }
    if (s.methods.empty()) panelTextColored(warnColor(), "no method shown: the object uses SLERP");
}

// ---- view, classroom and file --------------------------------------------------------------

void classroomSection(SceneState& s, UiState& ui) {
    float scale = float(s.uiScale);
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 8.0f);
    ImGui::SliderFloat("UI scale", &scale, 0.75f, 3.0f, "%.2f");
    // The atlas is rebuilt when the slider is let go, not on every frame of the drag.
    if (ImGui::IsItemDeactivatedAfterEdit() || (!ImGui::IsItemActive() && scale != float(s.uiScale))) {
        s.uiScale = std::clamp(double(scale), 0.5, 4.0);
        ui.fontRebuild = true;
    } else if (ImGui::IsItemActive()) {
        s.uiScale = scale;
    }
    // The theme: a radio button each, wrapping as the panel narrows.
    panelTextUnformatted("theme:");
    int theme = int(s.theme);
    for (const auto& [name, value] : kThemeNames) {
        sameLineIfFits(checkboxWidth(name));
        ImGui::RadioButton(name, &theme, int(value));
        noteRect(ui, std::string("theme ") + name);
    }
    if (Theme(theme) != s.theme) {
        s.theme = Theme(theme);
        ui.fontRebuild = true;
    }

    const char* fullLabel = ui.fullscreen ? "windowed (F11)" : "fullscreen (F11)";
    if (ImGui::Button(fullLabel)) ui.requestFullscreenToggle = true;
    sameLineIfFits(buttonWidth("hide panels (H)"));
    if (ImGui::Button("hide panels (H)")) togglePanels(s, ui);
    sameLineIfFits(buttonWidth("screenshot (S)"));
    if (ImGui::Button("screenshot (S)")) ui.requestScreenshot = true;
    int graph = int(s.graphMode);
    panelTextUnformatted("graph:");
    sameLineIfFits(checkboxWidth("\xCF\x89"));
    ImGui::RadioButton("\xCF\x89", &graph, int(GraphMode::Omega));
    sameLineIfFits(checkboxWidth("progress"));
    ImGui::RadioButton("progress", &graph, int(GraphMode::Progress));
    noteRect(ui, "graph progress");
    sameLineIfFits(checkboxWidth("both"));
    ImGui::RadioButton("both", &graph, int(GraphMode::Both));
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("The angle from p as a share of the whole: SLERP's is h itself (a straight\n"
                          "line), NLERP's an S-curve. Two keys only.");
    s.graphMode = GraphMode(graph);
    // The views, a checkbox each (viewNames()'s main ones, the --views names).
    panelTextUnformatted("views:");
    for (const ViewName& n : viewNames()) {
        if (n.kind != ViewName::Main) continue;
        bool on = s.views.*n.member && (!n.alsoMember || s.views.*n.alsoMember);
        const std::string label = std::string(n.name) + "##view";
        sameLineIfFits(checkboxWidth(n.name));
        if (ImGui::Checkbox(label.c_str(), &on)) {
            s.views.*n.member = on;
            if (n.alsoMember) s.views.*n.alsoMember = on;
        }
        noteRect(ui, std::string("view ") + n.name);
        if (ImGui::IsItemHovered() && n.member == &ViewSet::s3)
            ImGui::SetTooltip("The quaternion sphere S3 in stereographic projection: q and -q, the great\n"
                              "circle through p and q, each method's path. Drag it to turn it in 4D.");
    }
    if (s.views.s3 && !(s.s3View.rotation == Rotation4<double>{})) {
        if (ImGui::Button("reset the 4D turn")) s.s3View.rotation = {};
        noteRect(ui, "reset s3");
    }
    bool band = !s.band.empty();
    if (ImGui::Checkbox("numbers band (N)", &band)) toggleBand(s);
    noteRect(ui, "numbers band");
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("The shown methods' numbers drawn large across the window, for the back row.");
    ImGui::Checkbox("teacher: show answers", &ui.teacherMode);
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 6.0f);
    ImGui::SliderInt("object strip", &s.strip, 0, kMaxStrip);
    noteRect(ui, "object strip");
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("Copies of the object below the sphere. 1: one per method, side by side,\n"
                          "each turned by its own method at h. N: N copies at equal h, a row a method.");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("The Homework tab's answer shown without 'show answer'.");
    if (ImGui::Button("reset view (R)")) ui.requestResetView = true;
    sameLineIfFits(ImGui::GetFontSize() * 5.0f + labelWidth("ticks"));
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 5.0f);
    ImGui::SliderInt("ticks", &s.ticks, 0, 40);
    sameLineIfFits(ImGui::GetFontSize() * 3.0f + labelWidth("traced axis"));
    int axis = s.traceAxis.x != 0.0 ? 0 : (s.traceAxis.y != 0.0 ? 1 : 2);
    const char* axes[] = {"x", "y", "z"};
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 3.0f);
    if (ImGui::Combo("traced axis", &axis, axes, 3)) {
        s.traceAxis = Vec3d(axis == 0 ? 1 : 0, axis == 1 ? 1 : 0, axis == 2 ? 1 : 0);
    }
}

// The panels' "save": never over a file the lesson reads; over an existing file other than the
// scene's own only when asked twice (ui.replacePending).
void saveScene(const SceneState& s, UiState& ui) {
    const std::string& path = ui.scenePath;
    if (path.empty()) return setStatus(ui, "save: type a file name first", true);
    for (const std::string& in : ui.readOnlyInputs)
        if (!in.empty() && sameFile(path, in))
            return setStatus(ui,
                             "save refused: " + shownPath(path) +
                                 " is a file this lesson reads; type another name",
                             true);
    struct stat st {};
    const bool other = !ui.filesLeaveAsDownloads && ::stat(path.c_str(), &st) == 0 &&
                       !(!ui.sceneOrigin.empty() && sameFile(path, ui.sceneOrigin));
    if (other && ui.replacePending != path) {
        ui.replacePending = path;
        return setStatus(ui,
                         shownPath(path) +
                             " already exists and is not this scene's file: press replace? to "
                             "write over it, or type another name",
                         true);
    }
    ui.replacePending.clear();
    if (const std::string err = saveSceneFile(path, s, ui.sceneRoom); !err.empty())
        return setStatus(ui, "save failed: " + err, true);
    if (ui.savedScene) ui.savedScene = s; // nothing unsaved any more
    if (ui.filesLeaveAsDownloads) {
        ui.downloads.push_back(path);
        return setStatus(ui, "scene downloaded as " + path, false);
    }
    ui.sceneOrigin = path;
    setStatus(ui, "saved scene to " + path, false);
}

void fileSection(SceneState& s, UiState& ui) {
    // The path field and its two buttons on one line, or the buttons below a full-width field.
    const float buttons = buttonWidth("save") + buttonWidth("load") + 2.0f * ImGui::GetStyle().ItemSpacing.x;
    const float avail = ImGui::GetContentRegionAvail().x;
    const bool oneLine = avail - buttons >= 8.0f * ImGui::GetFontSize();
    ImGui::SetNextItemWidth(oneLine ? avail - buttons : avail);
    ImGui::InputText("##scenepath", &ui.scenePath);
    noteRect(ui, "scene path");
    if (oneLine) ImGui::SameLine();
    const bool asking = !ui.replacePending.empty() && ui.replacePending == ui.scenePath;
    const bool save = ImGui::Button(asking ? "replace?###save" : "save###save");
    noteRect(ui, "save");
    if (save) saveScene(s, ui);
    ImGui::SameLine();
    const bool load = ImGui::Button("load");
    noteRect(ui, "load");
    if (load && ui.filesLeaveAsDownloads)
        ui.requestFilePicker = true;
    else if (load)
        openSceneFile(s, ui, ui.scenePath);
    csvExportRow(s, ui);
}

void presetsSection(SceneState& s, UiState& ui) {
    // "N  name" rows, the number the key that applies it: two columns when every name fits
    // half the width, else one.
    char lbl[kPresetCount][48];
    float widest = 0.0f;
    for (int i = 0; i < kPresetCount; ++i) {
        std::snprintf(lbl[i], sizeof lbl[i], "%d  %s", i + 1, presetName(i));
        widest = std::max(widest, ImGui::CalcTextSize(lbl[i]).x);
    }
    const float avail = ImGui::GetContentRegionAvail().x, gap = ImGui::GetStyle().ItemSpacing.x;
    const int cols = widest * 2.0f + gap <= avail ? 2 : 1;
    const float colW = cols == 2 ? (avail - gap) * 0.5f : avail;
    const float x0 = ImGui::GetCursorPosX();
    for (int i = 0; i < kPresetCount; ++i) {
        if (cols == 2 && i % 2 == 1) ImGui::SameLine(x0 + colW + gap);
        const bool pressed = ImGui::Selectable(lbl[i], ui.lastPreset == i, 0, ImVec2(colW, 0));
        noteRect(ui, std::string("preset ") + std::to_string(i + 1));
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s (key %d)\n%s", presetName(i), i + 1, presetHint(i));
        if (pressed) applyPreset(s, ui, i);
    }
    if (ui.lastPreset >= 0) {
        ImGui::PushTextWrapPos(0.0f);
        panelTextColored(warnColor(), "%s", presetHint(ui.lastPreset));
        ImGui::PopTextWrapPos();
    }
}

} // namespace

bool openSceneFile(SceneState& s, UiState& ui, const std::string& path, const std::string& shownAs) {
    SceneLoad loaded = loadSceneFile(path);
    if (!loaded.ok) {
        setStatus(ui, "load failed (scene kept): " + loaded.error, true);
        return false;
    }
    // The lesson, not the room: UI scale and theme change only where the file sets them.
    const SceneState before = s;
    loaded.state.selectedKey =
        std::clamp(s.selectedKey, 0, int(loaded.state.sequence.keys.size()) - 1);
    takeLesson(loaded, s);
    ui.sceneRoom = loaded.room;
    ui.sceneOrigin = path;
    ui.savedScene = s;
    ui.leftDeck = ui.deckActive;
    ui.fontRebuild = ui.fontRebuild || s.uiScale != before.uiScale || s.theme != before.theme;
    setStatus(ui, "loaded " + (shownAs.empty() ? path : shownAs), false);
    return true;
}

void applyPreset(SceneState& s, UiState& ui, int index) {
    if (index < 0 || index >= kPresetCount) return;
    SceneState next = presetScene(index);
    next.uiScale = s.uiScale;
    next.theme = s.theme;
    next.showUi = s.showUi;
    // The preset's own camera: each one faces what it is about (presets.cpp).
    next.durationSec = s.durationSec;
    next.playSpeed = s.playSpeed;
    next.playMode = s.playMode;
    next.playing = s.playing;
    s = next;
    ui.lastPreset = index;
    ui.leftDeck = ui.deckActive; // DeckPresenter says so, and the next deck key returns
    // The Homework tab's r follows the preset (r = p^-1 q of its keys: after the homework preset
    // another one's r, not the homework's left behind); the homework preset also opens the tab.
    const AxisAngle aa = toAxisAngle(inverseUnit(s.p()) * alignForPath(s.p(), s.q(), s.path));
    for (int i = 0; i < 3; ++i) ui.hwAxis[i] = aa.axis[i];
    ui.hwAngleDeg = aa.angleRad * kRadToDeg;
    ui.hwH = s.h;
    if (std::string_view(presetName(index)).rfind("homework", 0) == 0) ui.selectTab = 2;
    ui.status = std::string("preset ") + std::to_string(index + 1) + ": " + presetName(index);
    ui.statusIsError = false;
}

void advancePlayback(SceneState& s, UiState& ui, double dtSec) {
    if (!s.playing || !(dtSec > 0.0)) return;
    double lo, hi;
    hRange(s, lo, hi);
    if (!(hi > lo)) return;
    // Two keys: h over [0, 1] in durationSec (2 s when 0). Sequences: real time, or the whole
    // sequence in durationSec.
    const double unit = s.isTwoKey() ? 1.0 : (s.tMax() - s.tMin());
    const double secondsPerUnit = s.durationSec > 0.0 ? s.durationSec : (s.isTwoKey() ? 2.0 : unit);
    const double rate = unit / secondsPerUnit * std::max(s.playSpeed, 0.0);
    // Only ping-pong runs backwards; switching to once or loop mid-way goes forwards again.
    if (s.playMode != PlayMode::PingPong) ui.playDirection = 1.0;
    double h = s.h + ui.playDirection * rate * dtSec;
    switch (s.playMode) {
    case PlayMode::Once:
        if (h >= hi) {
            h = hi;
            s.playing = false;
        }
        if (h <= lo) h = lo;
        break;
    case PlayMode::Loop:
        if (h > hi) h = lo + std::fmod(h - lo, hi - lo);
        break;
    case PlayMode::PingPong:
        if (h > hi) {
            h = hi - std::fmod(h - hi, hi - lo);
            ui.playDirection = -1.0;
        } else if (h < lo) {
            h = lo + std::fmod(lo - h, hi - lo);
            ui.playDirection = 1.0;
        }
        break;
    }
    s.h = std::clamp(h, lo, hi);
}

bool hasUnsavedEdits(const SceneState& s, const UiState& ui) {
    if (!ui.savedScene) return false;
    // What moves by itself (h while playing) or is the room's is no edit of the lesson.
    auto lesson = [](SceneState x) {
        x.h = 0.0;
        x.playing = false;
        x.camera = CameraState{};
        x.s3View = S3ViewState{};
        x.uiScale = 1.0;
        x.theme = Theme::Dark;
        x.showUi = true;
        x.slide = SlideText{};
        x.selectedKey = 0;
        return sceneToJson(x);
    };
    return lesson(s) != lesson(*ui.savedScene);
}

void showToast(UiState& ui, std::string text, bool isError) {
    ui.toast = std::move(text);
    ui.toastIsError = isError;
    ui.toastSeconds = kToastSeconds;
}

namespace {

void drawToast(UiState& ui, const FrameLayout& lay) {
    if (ui.toastSeconds <= 0.0f || ui.toast.empty()) return;
    ui.toastSeconds -= ImGui::GetIO().DeltaTime;
    if (ui.requestScreenshot) return;
    // Top centre of the scene's room, below a slide's title band, at most 90 % of its width; its
    // size from the text's, so that it is in place on its first frame too.
    const RectPx& room = lay.scene;
    const ImVec2 pad = ImGui::GetStyle().WindowPadding;
    const float maxTextW = std::max(0.9f * room.width() - 2.0f * pad.x, 1.0f);
    const ImVec2 text = panelTextSize(ui.toast.c_str(), maxTextW);
    const ImVec2 size(text.x + 2.0f * pad.x, text.y + 2.0f * pad.y);
    const float top =
        std::max(room.y0, lay.slide.empty() ? room.y0 : lay.slide.y1) + 8.0f * lay.pxScale;
    ImGui::SetNextWindowPos(ImVec2(0.5f * (room.x0 + room.x1 - size.x), top));
    ImGui::SetNextWindowSize(size);
    ImGui::SetNextWindowBgAlpha(0.9f);
    const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoInputs |
                                   ImGuiWindowFlags_NoSavedSettings |
                                   ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav;
    if (ImGui::Begin("##toast", nullptr, flags)) {
        ImGui::PushTextWrapPos(pad.x + maxTextW);
        panelTextColored(ui.toastIsError ? errorColor() : ImGui::GetStyleColorVec4(ImGuiCol_Text),
                           "%s", ui.toast.c_str());
        ImGui::PopTextWrapPos();
        noteRect(ui, "toast");
    }
    ImGui::End();
}

} // namespace

void drawPanels(SceneState& s, UiState& ui) {
    setPanelTheme(s.theme);
    handleShortcuts(s, ui); // empties ui.pendingKeys, also with shortcuts off
    const ImGuiIO& io = ImGui::GetIO();
    const FrameLayout lay = frameLayout(s, int(io.DisplaySize.x), int(io.DisplaySize.y));
    if (s.sequence.keys.size() < 2) return; // not a valid scene: nothing to edit

    const ImGuiWindowFlags fixed = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                                   ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings;
    if (!lay.controls.empty()) {
        ImGui::SetNextWindowPos(ImVec2(lay.controls.x0, lay.controls.y0));
        ImGui::SetNextWindowSize(ImVec2(lay.controls.width(), lay.controls.height()));
        if (ImGui::Begin("SLERP vs LERP###controls", nullptr, fixed | ImGuiWindowFlags_NoScrollbar)) {
            // The status line (where a screenshot went, a load error) stays in view below the
            // sections, which scroll.
            const float wrapW = ImGui::GetContentRegionAvail().x;
            const ImGuiStyle& st = ImGui::GetStyle();
            const float statusH = ui.status.empty() ? 0.0f
                : panelTextSize(ui.status.c_str(), wrapW).y + 2.0f * st.ItemSpacing.y + 1.0f;
            if (ImGui::BeginChild("sections", ImVec2(0.0f, -statusH))) {
                ImGui::PushTextWrapPos(0.0f); // every text line wraps at the panel's edge
                auto header = [&](const char* title, const char* name, bool open) {
                    const bool shown = ImGui::CollapsingHeader(title, open ? ImGuiTreeNodeFlags_DefaultOpen : 0);
                    noteRect(ui, std::string("header ") + name);
                    return shown;
                };
                if (header("Presets (keys 1-9)", "presets", true)) presetsSection(s, ui);
                if (header("Keys", "keys", true)) keysSection(s, ui);
                if (header("h and playback", "h", true)) parameterSection(s, ui);
                if (header("Methods", "methods", true)) methodsSection(s, ui);
                if (header("Classroom", "classroom", false)) classroomSection(s, ui);
                if (header("Scene file", "file", false)) fileSection(s, ui);
                ImGui::PopTextWrapPos();
            }
            ImGui::EndChild();
            if (!ui.status.empty()) {
                ImGui::Separator();
                ImGui::PushTextWrapPos(0.0f);
                panelTextColored(ui.statusIsError ? errorColor() : ImGui::GetStyleColorVec4(ImGuiCol_Text),
                                   "%s", ui.status.c_str());
                ImGui::PopTextWrapPos();
                noteRect(ui, "status");
            }
        }
        ImGui::End();
    }
    drawReadoutsWindow(s, ui, lay.readouts);
    drawToast(ui, lay);
}

} // namespace slerpviz
