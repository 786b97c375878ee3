// DeckPresenter (see presenter.hpp).
#include "presenter.hpp"

#include <algorithm>
#include <cstdio>
#include <string>
#include <utility>

namespace slerpviz {

DeckPresenter::DeckPresenter(Deck deck, double secondsPerStep)
    : deck_(std::move(deck)), secondsPerStep_(std::max(secondsPerStep, 0.0)) {}

void DeckPresenter::start(SceneState& s, UiState& ui, int step) {
    ui.deckActive = true;
    jumpTo(deck_, cursor_, step);
    if (secondsPerStep_ > 0.0) cursor_.stage = deck_.steps[size_t(cursor_.step)].stageCount() - 1;
    showCursor(s, ui);
}

void DeckPresenter::show(SceneState& s, UiState& ui, const DeckView& v) {
    SceneState next = v.scene;
    // The room's settings stay the room's (README: Room settings).
    next.uiScale = s.uiScale;
    next.theme = s.theme;
    next.showUi = s.showUi;
    next.slide = slideText(v);
    next.slide.large = secondsPerStep_ > 0.0;
    if (secondsPerStep_ > 0.0) next.playing = true; // the unattended mode plays every step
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

bool DeckPresenter::update(SceneState& s, UiState& ui, double dtSec) {
    bool moved = false;
    for (const PresenterRequest& r : ui.presenterRequests) {
        const DeckCursor before = cursor_;
        switch (r.action) {
        case PresenterAction::Next: next(deck_, cursor_); break;
        case PresenterAction::Back: back(deck_, cursor_); break;
        case PresenterAction::First: first(deck_, cursor_); break;
        case PresenterAction::Last: last(deck_, cursor_); break;
        case PresenterAction::JumpTo: jumpTo(deck_, cursor_, r.slide); break;
        }
        if (cursor_ == before) continue;
        moved = true;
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
    ui.presenterRequests.clear();
    if (secondsPerStep_ > 0.0 && dtSec > 0.0) {
        elapsed_ += dtSec;
        if (elapsed_ >= secondsPerStep_) {
            elapsed_ = 0.0;
            if (cursor_.step + 1 < int(deck_.steps.size()))
                jumpTo(deck_, cursor_, cursor_.step + 2);
            else
                first(deck_, cursor_);
            cursor_.stage = deck_.steps[size_t(cursor_.step)].stageCount() - 1;
            showCursor(s, ui);
            moved = true;
        }
    }
    return moved;
}

} // namespace slerpviz
