// The keyframe list (add, delete, duplicate, reorder, retime, select), the sequence method
// (piecewise by the methods, or SQUAD) with sign alignment, the timeline scrubber with key markers
// and the CSV export button. The rules of every edit are in scene/keyframe_edit.hpp; this file
// only draws widgets and calls them.
#include "ui_common.hpp"

#include "scene/csv_export.hpp"
#include "scene/keyframe_edit.hpp"
#include "scene/scene_io.hpp"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace slerpviz::uidetail {

namespace {

void report(UiState& ui, const KeyEdit& e) {
    ui.keyframeMessage = e.message;
    ui.keyframeMessageIsError = !e.ok;
    setStatus(ui, e.message, !e.ok);
}

// A button that notes its rect and can be greyed out.
bool button(UiState& ui, const char* label, const char* name, bool enabled, const char* tip) {
    if (!enabled) ImGui::BeginDisabled();
    const bool pressed = ImGui::Button(label);
    noteRect(ui, name);
    if (!enabled) ImGui::EndDisabled();
    if (tip && ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) ImGui::SetTooltip("%s", tip);
    return pressed && enabled;
}

} // namespace

void keyframeList(SceneState& s, UiState& ui) {
    auto& keys = s.sequence.keys;
    const int n = int(keys.size());
    s.selectedKey = std::clamp(s.selectedKey, 0, n - 1);
    const float font = ImGui::GetFontSize();
    if (s.isTwoKey()) {
        // p and q have their editors below; the list would only repeat them.
        const bool add = button(ui, "add key at h", "add key", true,
                                "A third key with the orientation shown now, at time h\n"
                                "(p and q are the keys at times 0 and 1): a sequence.");
        if (add) report(ui, addKeyAtCurrentTime(s));
        sameLineIfFits(buttonWidth("duplicate p"));
        const bool dup = button(ui, s.selectedKey == 0 ? "duplicate p" : "duplicate q", "duplicate key",
                                true, "A copy of the key chosen under 'drag object rotates'.");
        if (dup) report(ui, duplicateKey(s, s.selectedKey));
        if (!ui.keyframeMessage.empty() && ui.keyframeMessageIsError)
            panelTextColored(errorColor(), "%s", ui.keyframeMessage.c_str());
        return;
    }
    // A long list scrolls after 7 rows.
    const ImGuiTableFlags flags = ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerH |
                                  ImGuiTableFlags_SizingFixedFit |
                                  (n > 7 ? ImGuiTableFlags_ScrollY : ImGuiTableFlags_None);
    const float height = n > 7 ? ImGui::GetFrameHeightWithSpacing() * 7.0f : 0.0f;
    if (ImGui::BeginTable("keyframes", 3, flags, ImVec2(0.0f, height))) {
        ImGui::TableSetupColumn("key", ImGuiTableColumnFlags_WidthFixed, font * 1.4f);
        ImGui::TableSetupColumn("time", ImGuiTableColumnFlags_WidthFixed, font * 4.5f);
        ImGui::TableSetupColumn("rotation", ImGuiTableColumnFlags_WidthStretch);
        for (int i = 0; i < n; ++i) {
            const size_t k = size_t(i);
            ImGui::PushID(i);
            ImGui::TableNextRow();
            ImGui::TableSetColumnIndex(0);
            const std::string name = std::to_string(i + 1);
            if (ImGui::Selectable(name.c_str(), s.selectedKey == i, ImGuiSelectableFlags_SpanAllColumns |
                                                                        ImGuiSelectableFlags_AllowItemOverlap)) {
                s.selectedKey = i;
                s.h = keys[k].time; // show the key being edited
                s.playing = false;
            }
            noteRect(ui, "key row " + std::to_string(i + 1));
            ImGui::TableSetColumnIndex(1);
            // Edited in a copy; applied (or refused) when the field is left, so that typing "2.5"
            // never passes through an unsorted "2." state.
            double t = keys[k].time;
            ImGui::SetNextItemWidth(-1.0f);
            if (ImGui::InputDouble("##time", &t, 0.0, 0.0, "%.3f")) {
                ui.timeEditKey = i;
                ui.timeEditValue = t;
            }
            noteRect(ui, "key time " + std::to_string(i + 1));
            if (ImGui::IsItemDeactivatedAfterEdit() && ui.timeEditKey == i) {
                ui.timeEditKey = -1;
                if (ui.timeEditValue != keys[k].time) report(ui, setKeyTime(s, i, ui.timeEditValue));
            }
            ImGui::TableSetColumnIndex(2);
            const AxisAngle aa = toAxisAngle(keys[k].q);
            panelText("%.1f\xC2\xB0 about (%.2f, %.2f, %.2f)", aa.angleRad * kRadToDeg, aa.axis.x,
                        aa.axis.y, aa.axis.z);
            if (k > 0 && dot4(keys[k - 1].q, keys[k].q) < 0.0) {
                ImGui::SameLine();
                panelTextColored(warnColor(), "\xC2\xB7<0");
                if (ImGui::IsItemHovered())
                    ImGui::SetTooltip("dot with the previous key < 0: the same rotation as its "
                                      "negative,\non the far side of S^3 (see sign align)");
            }
            ImGui::PopID();
        }
        ImGui::EndTable();
    }

    const int sel = s.selectedKey;
    if (button(ui, "add at t", "add key", true,
               "A key with the orientation shown now, at the current time\n"
               "(halfway to the next key if one is already there)."))
        report(ui, addKeyAtCurrentTime(s));
    sameLineIfFits(buttonWidth("duplicate"));
    if (button(ui, "duplicate", "duplicate key", true,
               "A copy of the selected key halfway to the next one (a hold)."))
        report(ui, duplicateKey(s, sel));
    sameLineIfFits(buttonWidth("delete"));
    if (button(ui, "delete", "delete key", n > 2, "Remove the selected key (at least 2 stay)."))
        report(ui, deleteKey(s, sel));
    sameLineIfFits(buttonWidth("up"));
    if (button(ui, "up", "key up", sel > 0,
               "Swap the selected key's rotation with the previous key's;\n"
               "the times stay in their slots, so they stay increasing."))
        report(ui, moveKey(s, sel, -1));
    sameLineIfFits(buttonWidth("down"));
    if (button(ui, "down", "key down", sel + 1 < int(keys.size()),
               "Swap the selected key's rotation with the next key's (times kept)."))
        report(ui, moveKey(s, sel, +1));
    if (!ui.keyframeMessage.empty()) {
        ImGui::PushTextWrapPos(0.0f);
        panelTextColored(ui.keyframeMessageIsError ? errorColor() : okColor(), "%s",
                           ui.keyframeMessage.c_str());
        ImGui::PopTextWrapPos();
    }
}

void sequenceControls(SceneState& s, UiState& ui) {
    if (s.isTwoKey()) return; // p and q: the methods alone
    int kind = int(s.sequenceKind);
    panelTextUnformatted("across the keys:");
    sameLineIfFits(checkboxWidth("piecewise"));
    ImGui::RadioButton("piecewise", &kind, int(SequenceMethod::Piecewise));
    noteRect(ui, "sequence piecewise");
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("Each segment by the methods ticked below (raw LERP, NLERP, SLERP...):\n"
                          "SLERP is constant speed inside a segment, but omega jumps at each key.");
    sameLineIfFits(checkboxWidth("SQUAD"));
    ImGui::RadioButton("SQUAD", &kind, int(SequenceMethod::Squad));
    noteRect(ui, "sequence squad");
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("Shoemake's SQUAD: slerp(slerp(q_i, q_i+1, h), slerp(s_i, s_i+1, h), 2h(1-h)),\n"
                          "a C1 curve through the keys: omega has no jumps.");
    s.sequenceKind = SequenceMethod(kind);

    ImGui::Checkbox("sign align", &s.signAlign);
    noteRect(ui, "sign align");
    int negative = 0;
    for (size_t i = 1; i < s.sequence.keys.size(); ++i)
        negative += dot4(s.sequence.keys[i - 1].q, s.sequence.keys[i].q) < 0.0 ? 1 : 0;
    sameLineIfFits(ImGui::CalcTextSize("(no key has dot < 0)").x);
    if (negative > 0)
        panelTextColored(s.signAlign ? okColor() : warnColor(), "%d key%s with dot < 0 %s", negative,
                           negative == 1 ? "" : "s", s.signAlign ? "negated" : "as given");
    else
        panelTextDisabled("(no key has dot < 0)");
    ImGui::PushTextWrapPos(0.0f);
    panelTextDisabled(s.signAlign
                            ? "On: a key is negated when its dot with the previous one is < 0 (the "
                              "same rotation), so every segment takes the short arc."
                            : "Off: keys are used as given. A key with dot < 0 sends SQUAD, and "
                              "piecewise methods with 'shortest arc' off, the long way round "
                              "through the other side of S^3.");
    ImGui::PopTextWrapPos();
}

void timeline(SceneState& s, UiState& ui) {
    const auto& keys = s.sequence.keys;
    if (s.isTwoKey()) return; // the h slider is the timeline of p and q
    const double t0 = s.tMin(), t1 = s.tMax();
    if (!(t1 > t0)) return;
    const float font = ImGui::GetFontSize();
    const ImVec2 size(std::max(ImGui::GetContentRegionAvail().x, 40.0f), font * 1.9f);
    const ImVec2 a = ImGui::GetCursorScreenPos();
    ImGui::InvisibleButton("##timeline", size);
    noteRect(ui, "timeline");
    const float pad = font * 0.6f;
    const float x0 = a.x + pad, x1 = a.x + size.x - pad;
    auto toX = [&](double t) { return x0 + float((t - t0) / (t1 - t0)) * (x1 - x0); };
    auto toT = [&](float x) { return std::clamp(t0 + double((x - x0) / (x1 - x0)) * (t1 - t0), t0, t1); };

    if (ImGui::IsItemActivated()) {
        // A press on a key marker selects that key and jumps to it; elsewhere it scrubs.
        const float mx = ImGui::GetIO().MousePos.x;
        for (size_t i = 0; i < keys.size(); ++i) {
            const double kt = keys[i].time;
            if (std::abs(toX(kt) - mx) <= font * 0.45f) {
                s.selectedKey = int(i);
                break;
            }
        }
        s.playing = false;
    }
    if (ImGui::IsItemActive()) s.h = toT(ImGui::GetIO().MousePos.x);
    if (ImGui::IsItemDeactivated()) {
        // Released on the selected key's marker: land exactly on it.
        const size_t k = size_t(std::clamp(s.selectedKey, 0, int(keys.size()) - 1));
        const double kt = keys[k].time;
        if (std::abs(toX(kt) - toX(s.h)) <= font * 0.45f) s.h = kt;
    }

    ImDrawList* dl = ImGui::GetWindowDrawList();
    const float yMid = a.y + size.y * 0.55f;
    const ImU32 track = ImGui::GetColorU32(ImGuiCol_FrameBg);
    const ImU32 text = ImGui::GetColorU32(ImGuiCol_Text);
    dl->AddRectFilled(ImVec2(x0, yMid - font * 0.12f), ImVec2(x1, yMid + font * 0.12f), track, 2.0f);
    const ImU32 keyCol = ImGui::GetColorU32(ImVec4(0.95f, 0.95f, 0.97f, 1.0f));
    const ImU32 selCol = ImGui::GetColorU32(warnColor());
    for (size_t i = 0; i < keys.size(); ++i) {
        const double kt = keys[i].time;
        const float x = toX(kt), r = font * 0.32f;
        const bool selected = int(i) == s.selectedKey;
        dl->AddQuadFilled(ImVec2(x, yMid - r), ImVec2(x + r, yMid), ImVec2(x, yMid + r),
                          ImVec2(x - r, yMid), selected ? selCol : keyCol);
        const std::string name = std::to_string(i + 1);
        dl->AddText(ImVec2(x - ImGui::CalcTextSize(name.c_str()).x * 0.5f, a.y - font * 0.15f), text,
                    name.c_str());
    }
    const float cx = toX(std::clamp(s.h, t0, t1));
    dl->AddLine(ImVec2(cx, yMid - font * 0.55f), ImVec2(cx, yMid + font * 0.55f),
                ImGui::GetColorU32(ImGuiCol_SliderGrabActive), std::max(2.0f, font * 0.14f));
}

void csvExportRow(SceneState& s, UiState& ui) {
    // Path, steps and the button on one line when the path keeps 8 em, else the path alone above.
    const float stepsW = ImGui::GetFontSize() * 4.0f;
    const float rest = stepsW + labelWidth("steps") + buttonWidth("export CSV") + 2.0f * ImGui::GetStyle().ItemSpacing.x;
    const float avail = ImGui::GetContentRegionAvail().x;
    const bool oneLine = avail - rest >= 8.0f * ImGui::GetFontSize();
    ImGui::SetNextItemWidth(oneLine ? avail - rest : avail);
    ImGui::InputText("##csvpath", &ui.csvPath);
    noteRect(ui, "csv path");
    if (oneLine) ImGui::SameLine();
    ImGui::SetNextItemWidth(stepsW);
    ImGui::InputInt("steps", &ui.csvSteps, 0, 0);
    ui.csvSteps = std::clamp(ui.csvSteps, 1, 1000000); // the sample command's range
    sameLineIfFits(buttonWidth("export CSV"));
    const bool pressed = ImGui::Button("export CSV");
    noteRect(ui, "export csv");
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("The same CSV as: slerpviz sample --scene <this scene> --steps %d",
                          ui.csvSteps);
    if (!pressed) return;
    OutputFile file(ui.csvPath);
    writeSavedSceneCsv([&](std::string_view piece) { return file.write(piece); }, s, ui.csvSteps);
    const std::string err = file.commit();
    if (!err.empty()) {
        setStatus(ui, "CSV export failed: " + err, true);
    } else if (ui.filesLeaveAsDownloads) {
        ui.downloads.push_back(ui.csvPath);
        setStatus(ui, "CSV downloaded as " + ui.csvPath, false);
    } else {
        setStatus(ui, "exported CSV to " + ui.csvPath, false);
    }
}

} // namespace slerpviz::uidetail
