// The presenter screen (presenter_screen.hpp).
#include "presenter_screen.hpp"
#include "ui_common.hpp"

#include <imgui.h>

#include <cstdio>

namespace slerpviz {

using namespace uidetail;

namespace {

std::string stageText(const DeckView& v) {
    if (v.stageCount < 2) return "";
    return " \u00B7 stage " + std::to_string(v.cursor.stage + 1) + " of " + std::to_string(v.stageCount);
}

std::string duration(double seconds) {
    const long s = seconds > 0.0 ? long(seconds) : 0;
    char text[32];
    if (s >= 3600)
        std::snprintf(text, sizeof text, "%ld:%02ld:%02ld", s / 3600, s / 60 % 60, s % 60);
    else
        std::snprintf(text, sizeof text, "%ld:%02ld", s / 60, s % 60);
    return text;
}

} // namespace

PresenterPage presenterPage(const Deck& d, DeckCursor at, double secondsElapsed, std::time_t now) {
    PresenterPage p;
    const DeckView v = deckViewAt(d, at);
    p.now = "Step " + v.counter + stageText(v) + ": " + v.title;
    p.caption = v.caption;
    if (!d.steps.empty()) p.notes = d.steps[size_t(v.cursor.step)].notes;
    DeckCursor after = v.cursor;
    if (!next(d, after)) {
        p.next = "Next: nothing, the end of the deck";
    } else if (after.step == v.cursor.step) {
        const DeckView n = deckViewAt(d, after);
        p.next = "Next: the reveal" + stageText(n) + (n.caption != v.caption ? ": " + n.caption : "");
    } else {
        const DeckView n = deckViewAt(d, after);
        p.next = "Next: step " + n.counter + ": " + n.title;
    }
    std::tm local{};
    localtime_r(&now, &local);
    char clock[16];
    std::strftime(clock, sizeof clock, "%H:%M", &local);
    p.clock = clock;
    p.elapsed = duration(secondsElapsed);
    return p;
}

void drawPresenterScreen(const PresenterPage& page, UiState& ui) {
    const ImGuiIO& io = ImGui::GetIO();
    ImGui::SetNextWindowPos(ImVec2(0, 0));
    ImGui::SetNextWindowSize(io.DisplaySize);
    const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove |
                                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoNav;
    if (ImGui::Begin("##presenter", nullptr, flags)) {
        ImGui::PushTextWrapPos(0.0f);
        // The clocks first, where a glance finds them; then where the deck is and what comes.
        panelTextColored(okColor(), "%s    elapsed %s", page.clock.c_str(), page.elapsed.c_str());
        noteRect(ui, "presenter clock");
        ImGui::Separator();
        panelTextUnformatted(page.now.c_str());
        noteRect(ui, "presenter now");
        if (!page.caption.empty()) panelTextDisabled("%s", page.caption.c_str());
        ImGui::Spacing();
        panelTextColored(warnColor(), "%s", page.next.c_str());
        noteRect(ui, "presenter next");
        ImGui::Separator();
        panelTextWrapped("%s", page.notes.empty() ? "(no notes for this step)" : page.notes.c_str());
        noteRect(ui, "presenter notes");
        ImGui::PopTextWrapPos();
    }
    ImGui::End();
}

} // namespace slerpviz
