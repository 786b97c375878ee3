// Helpers the panel files share: the status line and the widget rectangles for the tests.
#include "ui_common.hpp"

#include <imgui_internal.h> // the window's text wrap position: ImGui keeps it internal

#include <algorithm>
#include <cstdarg>
#include <cstdio>

namespace slerpviz::uidetail {

namespace {
Theme gPanelTheme = Theme::Dark; // one ImGui context a process, one theme: as ImGui's own style
} // namespace

Theme panelTheme() {
    return gPanelTheme;
}
void setPanelTheme(Theme t) {
    gPanelTheme = t;
}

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

float checkboxWidth(const char* label) {
    return ImGui::GetFrameHeight() + labelWidth(label);
}

void sameLineIfFits(float itemWidth) {
    const float right = ImGui::GetWindowPos().x + ImGui::GetContentRegionMax().x;
    if (ImGui::GetItemRectMax().x + ImGui::GetStyle().ItemSpacing.x + itemWidth <= right + 0.5f)
        ImGui::SameLine();
}

void fitField(const char* label, float minEm) {
    const float avail = ImGui::GetContentRegionAvail().x;
    ImGui::SetNextItemWidth(std::max(avail - labelWidth(label), minEm * ImGui::GetFontSize()));
}

namespace {

// Where a word [begin, end) wider than the line is split: after the last '/', '.', ',', ';', '-'
// or '_' before which the line fits (a path at a folder), else after the last character that
// fits, at least one character (as ImGui does); never inside a UTF-8 character.
size_t splitPoint(const std::string& s, size_t begin, size_t end,
                  const std::function<bool(size_t)>& fits) {
    const auto isContinuation = [&](size_t i) {
        return (static_cast<unsigned char>(s[i]) & 0xC0) == 0x80;
    };
    size_t lastFit = 0, lastMark = 0;
    for (size_t p = begin + 1; p < end; ++p) {
        if (isContinuation(p)) continue;
        if (!fits(p)) break;
        lastFit = p;
        if (std::string_view("/.,;-_").find(s[p - 1]) != std::string_view::npos) lastMark = p;
    }
    if (lastMark > 0) return lastMark;
    if (lastFit > 0) return lastFit;
    size_t p = begin + 1;
    while (p < end && isContinuation(p))
        ++p;
    return p;
}

} // namespace

std::string breakAtBlanks(std::string_view text, float width,
                          const std::function<float(std::string_view)>& widthOf) {
    std::string out(text);
    size_t lineStart = 0;
    while (lineStart < out.size()) {
        const size_t lineEnd = std::min(out.find('\n', lineStart), out.size()); // a '\n' or the end
        const auto fits = [&](size_t end) {
            return widthOf(std::string_view(out).substr(lineStart, end - lineStart)) <= width;
        };
        if (fits(lineEnd)) {
            lineStart = lineEnd + 1;
            continue;
        }
        // Blanks that start the line (an indent) are no place to break.
        const size_t firstWord = std::min(out.find_first_not_of(' ', lineStart), lineEnd);
        const size_t firstWordEnd = std::min(out.find(' ', firstWord), lineEnd);
        if (!fits(firstWordEnd)) { // a word wider than the line (a path): it has to be split
            const size_t cut = splitPoint(out, firstWord, firstWordEnd, fits);
            if (cut < firstWordEnd) {
                out.insert(cut, 1, '\n');
                lineStart = cut + 1;
                continue;
            }
            if (firstWordEnd == lineEnd) { // one character wider than the line: as it is
                lineStart = lineEnd + 1;
                continue;
            }
        }
        size_t breakAt = firstWordEnd; // the last blank before which the line fits
        for (size_t b = out.find(' ', firstWordEnd + 1); b < lineEnd && fits(b);
             b = out.find(' ', b + 1))
            breakAt = b;
        while (breakAt > firstWord && out[breakAt - 1] == ' ')
            --breakAt; // a run's first blank
        out[breakAt] = '\n';
        const size_t next =
            out.find_first_not_of(' ', breakAt + 1); // the next line starts at a word
        out.erase(breakAt + 1, std::min(next, out.size()) - breakAt - 1);
        lineStart = breakAt + 1;
    }
    return out;
}

namespace {

float imguiTextWidth(std::string_view t) {
    return ImGui::CalcTextSize(t.data(), t.data() + t.size()).x;
}

// Draws text as one item (one rectangle for IsItemHovered and the tooltips), its lines broken at
// blanks where the window wraps text.
void drawPanelText(std::string_view text) {
    const ImGuiWindow* window = ImGui::GetCurrentWindow();
    const float wrapPosX = window->DC.TextWrapPos;
    if (wrapPosX < 0.0f) { // no wrapping
        ImGui::TextUnformatted(text.data(), text.data() + text.size());
        return;
    }
    const float width = ImGui::CalcWrapWidthForPos(window->DC.CursorPos, wrapPosX);
    const std::string lines = breakAtBlanks(text, width, imguiTextWidth);
    ImGui::PushTextWrapPos(-1.0f); // the breaks are made: ImGui must not add its own
    ImGui::TextUnformatted(lines.data(), lines.data() + lines.size());
    ImGui::PopTextWrapPos();
}

std::string formatted(const char* fmt, va_list args) {
    va_list copy;
    va_copy(copy, args);
    const int n = std::vsnprintf(nullptr, 0, fmt, copy);
    va_end(copy);
    std::string s(size_t(std::max(n, 0)), '\0');
    if (n > 0) std::vsnprintf(s.data(), s.size() + 1, fmt, args);
    return s;
}

} // namespace

ImVec2 panelTextSize(const char* text, float wrapWidth) {
    return ImGui::CalcTextSize(breakAtBlanks(text, wrapWidth, imguiTextWidth).c_str());
}

void panelTextUnformatted(const char* text) {
    drawPanelText(text);
}

void panelText(const char* fmt, ...) {
    va_list args;
    va_start(args, fmt);
    drawPanelText(formatted(fmt, args));
    va_end(args);
}

void panelTextColored(const ImVec4& color, const char* fmt, ...) {
    va_list args;
    va_start(args, fmt);
    const std::string text = formatted(fmt, args);
    va_end(args);
    ImGui::PushStyleColor(ImGuiCol_Text, color);
    drawPanelText(text);
    ImGui::PopStyleColor();
}

void panelTextDisabled(const char* fmt, ...) {
    va_list args;
    va_start(args, fmt);
    const std::string text = formatted(fmt, args);
    va_end(args);
    panelTextColored(ImGui::GetStyle().Colors[ImGuiCol_TextDisabled], "%s", text.c_str());
}

void panelTextWrapped(const char* fmt, ...) {
    va_list args;
    va_start(args, fmt);
    // As ImGui::TextWrapped: at the window's edge unless a wrap position is set.
    const bool atEdge = ImGui::GetCurrentWindow()->DC.TextWrapPos < 0.0f;
    if (atEdge) ImGui::PushTextWrapPos(0.0f);
    drawPanelText(formatted(fmt, args));
    if (atEdge) ImGui::PopTextWrapPos();
    va_end(args);
}

double hStep(const SceneState& s) {
    double lo, hi;
    hRange(s, lo, hi);
    const double unit = s.isTwoKey() ? 1.0 : (s.tMax() - s.tMin());
    return unit / double(s.ticks > 0 ? s.ticks : 20) * (hi > lo ? 1.0 : 0.0);
}

void clampH(SceneState& s) {
    double lo, hi;
    hRange(s, lo, hi);
    s.h = std::clamp(s.h, lo, hi);
}

} // namespace slerpviz::uidetail
