// Helpers the panel files share: the status line and the widget rectangles for the tests.
#include "ui_common.hpp"

#include <algorithm>
#include <cstdio>

namespace slerpviz::uidetail {

namespace {
Theme gPanelTheme = Theme::Dark; // one ImGui context a process, one theme: as ImGui's own style
} // namespace

Theme panelTheme() { return gPanelTheme; }
void setPanelTheme(Theme t) { gPanelTheme = t; }

void setStatus(UiState& ui, std::string text, bool isError) {
    std::fprintf(isError ? stderr : stdout, "slerpviz: %s\n", text.c_str());
    ui.status = std::move(text);
    ui.statusIsError = isError;
}

// Remembers where the last item was drawn (see UiState::widgetRects).
void noteRect(UiState& ui, const std::string& name) {
    const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
    ui.widgetRects[name] = PanelsRect{a.x, a.y, b.x, b.y};
}

float labelWidth(const char* label) {
    const ImVec2 t = ImGui::CalcTextSize(label, nullptr, true); // up to "##"
    return t.x > 0.0f ? t.x + ImGui::GetStyle().ItemInnerSpacing.x : 0.0f;
}

float buttonWidth(const char* label) {
    return ImGui::CalcTextSize(label, nullptr, true).x + 2.0f * ImGui::GetStyle().FramePadding.x;
}

float checkboxWidth(const char* label) { return ImGui::GetFrameHeight() + labelWidth(label); }

void sameLineIfFits(float itemWidth) {
    const float right = ImGui::GetWindowPos().x + ImGui::GetContentRegionMax().x;
    if (ImGui::GetItemRectMax().x + ImGui::GetStyle().ItemSpacing.x + itemWidth <= right + 0.5f) ImGui::SameLine();
}

void fitField(const char* label, float minEm) {
    const float avail = ImGui::GetContentRegionAvail().x;
    ImGui::SetNextItemWidth(std::max(avail - labelWidth(label), minEm * ImGui::GetFontSize()));
}

} // namespace slerpviz::uidetail
