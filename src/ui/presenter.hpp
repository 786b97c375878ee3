// A lesson deck in the window: the presenter's clicker (ui.presenterRequests, which the panels
// fill from PageDown, PageUp, Home, End and digits + Enter while ui.deckActive) moves a cursor
// through the deck's steps and reveal stages, and the scene and panels show that step. GL-free,
// GLFW-free: the window calls it each frame and the UI tests drive it with synthetic keys.
//
// What is kept: the room's settings (UI scale, theme) across steps; within a step the students'
// edits (a key dragged, a method ticked) survive the next reveal, while going back a stage or to
// another step shows that step as the deck has it. Panels brought out or put away with H go back
// to the deck's at every move (the deck's own panels follow the deck). A preset or scene opened
// mid-deck (ui.leftDeck) is said in the band ("off the deck"), and the next deck key returns to
// the step where the deck was.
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
    // revealed), playing, with its title large, for that many seconds, then the next, looping,
    // until the first key or click (PresenterAction::StopTour) hands the deck to the presenter.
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
    bool touring() const { return touring_; }
    bool offDeck() const { return offDeck_; }

private:
    void show(SceneState& s, UiState& ui, const DeckView& v);
    void showCursor(SceneState& s, UiState& ui);
    void stopTour(SceneState& s, UiState& ui);
    void leaveDeck(SceneState& s, UiState& ui);
    void move(SceneState& s, UiState& ui, const PresenterRequest& r);

    Deck deck_;
    DeckCursor cursor_;
    double secondsPerStep_ = 0.0;
    bool touring_ = false; // the unattended mode runs (secondsPerStep_ > 0, no key yet)
    bool offDeck_ = false; // a preset or another scene is shown in place of the step
    double elapsed_ = 0.0; // in the current step (unattended mode)
    std::vector<std::string> moves_;
};

} // namespace slerpviz
