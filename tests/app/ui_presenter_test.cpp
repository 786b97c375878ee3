// A lesson deck driven as the window drives it: key presses through the panels (the clicker's
// PageDown, PageUp, Home, End, digits + Enter) into DeckPresenter, and what the scene shows.
#include "panels_fixture.hpp"

#include "scene/deck.hpp"
#include "ui/presenter.hpp"

#include <gtest/gtest.h>

#include <optional>
#include <string>

namespace slerpviz {
namespace {

class PresenterTest : public PanelsTest {
protected:
    void SetUp() override {
        PanelsTest::SetUp();
        DeckLoad load = loadDeckFile(SLERPVIZ_SOURCE_DIR "/assets/lessons/lecture.json");
        ASSERT_TRUE(load.ok) << load.error;
        deck = load.deck;
        presenter.emplace(load.deck);
        scene.uiScale = 0.8; // the room's (the fixture's) scale: a deck must not change it
        presenter->start(scene, ui);
    }
    // A press as the window gives it, then the presenter's turn, as in the window's frame.
    void press(int key) {
        pressKey(key);
        presenter->update(scene, ui, 1.0 / 60.0);
    }
    // What the deck model shows at c, as the scene must show it.
    void expectShows(DeckCursor c) {
        const DeckView v = deckViewAt(deck, c);
        EXPECT_EQ(presenter->cursor(), c);
        EXPECT_EQ(scene.slide.counter, slideText(v).counter);
        EXPECT_EQ(scene.slide.title, v.title);
        EXPECT_EQ(scene.slide.caption, v.caption);
        EXPECT_EQ(scene.views, v.scene.views) << v.title << " stage " << c.stage;
        EXPECT_EQ(scene.methods, v.scene.methods) << v.title << " stage " << c.stage;
        EXPECT_DOUBLE_EQ(scene.uiScale, 0.8);
    }
    Deck deck;
    std::optional<DeckPresenter> presenter;
};

TEST_F(PresenterTest, ClickerKeysRevealGoOnGoBackAndJump) {
    ASSERT_TRUE(ui.deckActive);
    ASSERT_GE(deck.steps[0].stageCount(), 2) << "the lecture's first step reveals its graph";
    expectShows({0, 0});
    press(kKeyPageDown); // the reveal
    expectShows({0, 1});
    press(kKeyPageDown); // the next step
    expectShows({1, 0});
    press(kKeySpace);
    press(kKeyRight);
    const DeckCursor two = presenter->cursor();
    press(kKeyPageUp);
    DeckCursor c = two;
    back(deck, c);
    expectShows(c);
    press(kKeyDigit0 + 1);
    press(kKeyDigit0);
    EXPECT_EQ(presenter->cursor(), c) << "digits alone do not move";
    press(kKeyEnter);
    expectShows({9, 0});
    press(kKeyEnd);
    expectShows({int(deck.steps.size()) - 1, deck.steps.back().stageCount() - 1});
    press(kKeyPageDown); // past the end: stays
    expectShows({int(deck.steps.size()) - 1, deck.steps.back().stageCount() - 1});
    press(kKeyHome);
    expectShows({0, 0});
    EXPECT_TRUE(ui.presenterRequests.empty());
}

// Students' edits in a step survive its next reveal; the next step starts from its own scene.
TEST_F(PresenterTest, EditsStayWithinAStepAndTheNextStepStartsAfresh) {
    int multi = -1;
    for (size_t i = 0; i < deck.steps.size() && multi < 0; ++i)
        if (deck.steps[i].stageCount() >= 3) multi = int(i);
    ASSERT_GE(multi, 0) << "the lecture has a step with two reveals";
    presenter->update(scene, ui, 0.0);
    ui.presenterRequests.push_back({PresenterAction::JumpTo, multi + 1});
    presenter->update(scene, ui, 0.0);
    ASSERT_EQ(presenter->cursor(), (DeckCursor{multi, 0}));
    double lo = 0, hi = 1;
    hRange(scene, lo, hi);
    scene.h = lo + 0.123 * (hi - lo); // a student moves h
    const double edited = scene.h;
    press(kKeyPageDown);
    EXPECT_EQ(presenter->cursor(), (DeckCursor{multi, 1}));
    EXPECT_DOUBLE_EQ(scene.h, edited) << "a reveal must not undo the student's h";
    EXPECT_EQ(scene.views, deckViewAt(deck, {multi, 1}).scene.views);
    press(kKeyPageDown);
    press(kKeyPageDown);
    while (presenter->cursor().step == multi) press(kKeyPageDown);
    EXPECT_DOUBLE_EQ(scene.h, deckViewAt(deck, presenter->cursor()).scene.h) << "the next step starts from its own scene";
}

// The unattended mode: each step whole (every stage), playing, the title large, for its seconds;
// after the last the first again.
TEST(PresenterAuto, AdvancesAStepEverySoManySecondsAndLoops) {
    DeckLoad load = loadDeckFile(SLERPVIZ_SOURCE_DIR "/assets/lessons/lecture.json");
    ASSERT_TRUE(load.ok) << load.error;
    const Deck deck = load.deck;
    DeckPresenter p(load.deck, 5.0);
    SceneState s;
    UiState ui;
    p.start(s, ui);
    EXPECT_EQ(p.cursor(), (DeckCursor{0, deck.steps[0].stageCount() - 1}));
    EXPECT_TRUE(s.playing);
    EXPECT_TRUE(s.slide.large);
    EXPECT_FALSE(p.update(s, ui, 4.9));
    EXPECT_TRUE(p.update(s, ui, 0.2));
    EXPECT_EQ(p.cursor(), (DeckCursor{1, deck.steps[1].stageCount() - 1}));
    for (size_t i = 2; i < deck.steps.size(); ++i) EXPECT_TRUE(p.update(s, ui, 5.0));
    EXPECT_EQ(p.cursor().step, int(deck.steps.size()) - 1);
    EXPECT_TRUE(p.update(s, ui, 5.0));
    EXPECT_EQ(p.cursor().step, 0) << "loops";
    EXPECT_TRUE(s.playing);
}

} // namespace
} // namespace slerpviz
