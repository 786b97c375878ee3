// The presenter screen (window --presenter): a second window for the teacher, beside the
// projector's, with where the deck is, what the next click shows, the step's notes (the deck's
// `notes`, never projected), the time of day and the time since the lecture began. What it says
// is a pure function of the deck, the cursor and the clocks (presenterPage); drawPresenterScreen
// lays that out with ImGui over the whole display of the current ImGui context (the second
// window's own). GL-free, GLFW-free, as the panels.
#pragma once

#include "panels.hpp"
#include "scene/deck.hpp"

#include <ctime>
#include <string>

namespace slerpviz {

struct PresenterPage {
    std::string now;     // "Step 3 / 12 · stage 1 of 2: Form 5 departs"
    std::string caption; // the caption shown now
    std::string next;    // "Next: the reveal: <its caption>", "Next: step 4 / 12: <title>", "End of the deck"
    std::string notes;   // the step's notes ("" when it has none)
    std::string clock;   // the time of day, "14:05"
    std::string elapsed; // since the lecture began, "12:07" (h:mm:ss past an hour)
};

// secondsElapsed: since the window opened; now: the time of day (local time).
PresenterPage presenterPage(const Deck& d, DeckCursor at, double secondsElapsed, std::time_t now);

// The page over the whole display (ImGui's io.DisplaySize), in the context's fonts and style;
// between ImGui::NewFrame() and ImGui::Render(). Notes where each part went in
// ui.widgetRects ("presenter now", "presenter next", "presenter notes", "presenter clock").
void drawPresenterScreen(const PresenterPage& page, UiState& ui);

} // namespace slerpviz
