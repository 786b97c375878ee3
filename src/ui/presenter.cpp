// DeckPresenter (see presenter.hpp).
#include "presenter.hpp"

#include <algorithm>
#include <cstdio>
#include <string>
#include <utility>

namespace slerpviz {

DeckPresenter::DeckPresenter(Deck deck, double secondsPerStep)
    : deck_(std::move(deck)), secondsPerStep_(std::max(secondsPerStep, 0.0)),
      touring_(secondsPerStep_ > 0.0) {}

void DeckPresenter::start(SceneState& s, UiState& ui, int step) {
    ui.deckActive = true;
    ui.deckTour = touring_;
    jumpTo(deck_, cursor_, step);
    if (touring_) cursor_.stage = deck_.steps[size_t(cursor_.step)].stageCount() - 1;
    showCursor(s, ui);
}

void DeckPresenter::show(SceneState& s, UiState& ui, const DeckView& v) {
    SceneState next = v.scene;
    // The room's settings stay the room's (README: Room settings).
    next.uiScale = s.uiScale;
    next.theme = s.theme;
    next.showUi = s.showUi;
    next.slide = slideText(v);
    next.slide.large = touring_;
    if (touring_) next.playing = true; // the unattended mode plays every step
    s = std::move(next);
    ui.selectTab = int(v.tab);
    ui.homeworkAnswerShown = v.homeworkAnswer;
    ui.playDirection = 1.0;
    char status[160];
    std::snprintf(status, sizeof status, "step %s: %s (stage %d of %d)", v.counter.c_str(), v.title.c_str(),
                  v.cursor.stage + 1, v.stageCount);
    ui.status = status;
    ui.statusIsError = false;
    moves_.push_back(status);
}

void DeckPresenter::showCursor(SceneState& s, UiState& ui) { show(s, ui, deckViewAt(deck_, cursor_)); }

// The step stays as the tour showed it (whole, playing); only its title comes down to the
// presenting size. Said over the scene and to scripts.
void DeckPresenter::stopTour(SceneState& s, UiState& ui) {
    if (!touring_) return;
    touring_ = false;
    ui.deckTour = false;
    s.slide.large = false;
    const std::string said = "tour stopped at step " + deckViewAt(deck_, cursor_).counter +
                             ": the keys drive the deck";
    showToast(ui, said, false);
    ui.status = said;
    ui.statusIsError = false;
    moves_.push_back(said);
}

// A preset or a scene file replaced the step's scene: the band says so, and which step the next
// key brings back, so that no later caption speaks of a scene that is not the one shown.
void DeckPresenter::leaveDeck(SceneState& s, UiState& ui) {
    offDeck_ = true;
    ui.deckPanelsBeforeH.reset(); // the panels H changed were the step's
    const DeckView v = deckViewAt(deck_, cursor_);
    s.slide = SlideText{ui.status, "off the deck",
                        "The next key returns to step " + v.counter + ": " + v.title + ".", false};
    moves_.push_back("off the deck: " + ui.status);
}

void DeckPresenter::move(SceneState& s, UiState& ui, const PresenterRequest& r) {
    if (r.action == PresenterAction::StopTour) return stopTour(s, ui);
    stopTour(s, ui); // any deck key ends the tour too
    const DeckCursor before = cursor_;
    // Panels H brought out or put away go back to the deck's: first, so that a reveal adds to
    // the step's own panels.
    if (const auto h = ui.deckPanelsBeforeH) {
        s.showUi = h->showUi;
        s.views.controls = h->controls;
        s.views.readouts = h->readouts;
        ui.deckPanelsBeforeH.reset();
    }
    if (offDeck_) {
        // Back to the deck: the step where it was (a number typed goes there instead).
        offDeck_ = false;
        if (r.action == PresenterAction::JumpTo) jumpTo(deck_, cursor_, r.slide);
        elapsed_ = 0.0;
        return showCursor(s, ui);
    }
    switch (r.action) {
    case PresenterAction::Next: next(deck_, cursor_); break;
    case PresenterAction::Back: back(deck_, cursor_); break;
    case PresenterAction::First: first(deck_, cursor_); break;
    case PresenterAction::Last: last(deck_, cursor_); break;
    case PresenterAction::JumpTo: jumpTo(deck_, cursor_, r.slide); break;
    case PresenterAction::StopTour: break;
    }
    if (cursor_ == before) return;
    elapsed_ = 0.0;
    if (cursor_.step == before.step && cursor_.stage == before.stage + 1) {
        // One more reveal in the same step: on top of what the students did in it.
        DeckView mine = deckViewAt(deck_, cursor_); // its tab, caption and counter
        mine.scene = s;
        applyStage(deck_.steps[size_t(cursor_.step)].reveal[size_t(before.stage)], mine);
        show(s, ui, mine);
    } else {
        showCursor(s, ui);
    }
}

bool DeckPresenter::update(SceneState& s, UiState& ui, double dtSec) {
    const size_t movesBefore = moves_.size();
    if (ui.leftDeck) {
        ui.leftDeck = false;
        stopTour(s, ui);
        leaveDeck(s, ui);
    }
    for (const PresenterRequest& r : ui.presenterRequests) move(s, ui, r);
    ui.presenterRequests.clear();
    if (touring_ && dtSec > 0.0) {
        elapsed_ += dtSec;
        if (elapsed_ >= secondsPerStep_) {
            elapsed_ = 0.0;
            if (cursor_.step + 1 < int(deck_.steps.size()))
                jumpTo(deck_, cursor_, cursor_.step + 2);
            else
                first(deck_, cursor_);
            cursor_.stage = deck_.steps[size_t(cursor_.step)].stageCount() - 1;
            showCursor(s, ui);
        }
    }
    return moves_.size() != movesBefore;
}

} // namespace slerpviz
