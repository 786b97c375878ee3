// Helpers the panel files share: the status line and the widget rectangles for the tests.
#include "ui_common.hpp"

#include <cstdio>

namespace slerpviz::uidetail {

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

} // namespace slerpviz::uidetail
