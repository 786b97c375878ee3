// A lesson deck in the window: the presenter's clicker (ui.presenterRequests, which the panels
// fill from PageDown, PageUp, Home, End and digits + Enter while ui.deckActive) moves a cursor
// through the deck's steps and reveal stages, and the scene and panels show that step. GL-free,
// GLFW-free: the window calls it each frame and the UI tests drive it with synthetic keys.
//
// What is kept: the room's settings (UI scale, theme, panels shown or hidden with H) across steps;
// within a step the students' edits (a key dragged, a method ticked) survive the next reveal,
// while going back a stage or to another step shows that step as the deck has it.
#pragma once

#include "panels.hpp"
#include "scene/deck.hpp"

#include <string>
#include <utility>
#include <vector>

namespace slerpviz {

class DeckPresenter {
public:
    // secondsPerStep > 0: the unattended mode (--auto): each step shown whole (every stage
    // revealed), playing, with its title large, for that many seconds, then the next, looping.
    explicit DeckPresenter(Deck deck, double secondsPerStep = 0.0);

    // Shows the step at `step` (1-based, clamped), stage 0 (in the unattended mode, its last):
    // the window's start. Sets ui.deckActive.
    void start(SceneState& s, UiState& ui, int step = 1);
    // Consumes ui.presenterRequests in order; then, in the unattended mode, advances by dtSec.
    // Returns true when the step or stage shown changed.
    bool update(SceneState& s, UiState& ui, double dtSec);

    // The status line of every step or stage shown since the last call ("step 3 / 12: Form 5
    // departs (stage 1 of 2)"), oldest first: the window prints them, one a move, so a script
    // sees each tap even when several fall within one frame.
    std::vector<std::string> takeMoves() { return std::exchange(moves_, {}); }

    const DeckCursor& cursor() const { return cursor_; }
    const Deck& deck() const { return deck_; }

private:
    void show(SceneState& s, UiState& ui, const DeckView& v);
    void showCursor(SceneState& s, UiState& ui);

    Deck deck_;
    DeckCursor cursor_;
    double secondsPerStep_ = 0.0;
    double elapsed_ = 0.0; // in the current step (unattended mode)
    std::vector<std::string> moves_;
};

} // namespace slerpviz
