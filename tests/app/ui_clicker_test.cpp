// Issue 24, "a clicker alone can drive it": the shipped lecture deck driven by keys through the
// panels into DeckPresenter as the window does (a press in ui.pendingKeys, the presenter's turn
// after the panels): H twice, a clicker key while a text field has the keyboard, the unattended
// mode giving way, the black-out, the keypad's digits, a preset clicked mid-deck, the quit key.
#include "panels_fixture.hpp"

#include "scene/deck.hpp"
#include "ui/presenter.hpp"
#include "ui/presenter_screen.hpp"

#include <gtest/gtest.h>

#include <optional>
#include <string>

namespace slerpviz {
namespace {

class ClickerTest : public PanelsTest {
protected:
    void SetUp() override {
        PanelsTest::SetUp();
        DeckLoad load = loadDeckFile(SLERPVIZ_SOURCE_DIR "/assets/lessons/lecture.json");
        ASSERT_TRUE(load.ok) << load.error;
        deck = load.deck;
        open(0.0);
    }
    void open(double autoSeconds) {
        presenter.emplace(deck, autoSeconds);
        presenter->start(scene, ui);
        frame();
    }
    // A press as the window gives it, then the presenter's turn, as in the window's frame.
    void press(int key, int mods = 0) {
        pressKey(key, mods);
        presenter->update(scene, ui, 1.0 / 60.0);
    }
    void goTo(int step) { // 1-based, as typed
        for (char c : std::to_string(step)) press(kKeyDigit0 + (c - '0'));
        press(kKeyEnter);
        ASSERT_EQ(presenter->cursor(), (DeckCursor{step - 1, 0}));
    }
    // The first step (1-based) whose stage 0 hides both panels and whose reveal shows the
    // readouts: the lecture's "Form 5 departs".
    int stepHidingPanels() {
        for (size_t i = 0; i < deck.steps.size(); ++i) {
            const ViewSet v0 = deck.steps[i].scene.views;
            if (!v0.controls && !v0.readouts && deck.steps[i].stageCount() >= 2 &&
                deckViewAt(deck, {int(i), 1}).scene.views.readouts)
                return int(i) + 1;
        }
        return -1;
    }
    void expectPanelsAsTheDeck() {
        const DeckView v = deckViewAt(deck, presenter->cursor());
        EXPECT_TRUE(scene.showUi) << v.title;
        EXPECT_EQ(scene.views.controls, v.scene.views.controls) << v.title;
        EXPECT_EQ(scene.views.readouts, v.scene.views.readouts) << v.title;
    }
    Deck deck;
    std::optional<DeckPresenter> presenter;
};

// One press brings out what the step hides, the next puts away just that; a reveal after H
// twice shows its panels (it used to show its caption with the panels hidden for good).
TEST_F(ClickerTest, HTwiceDoesNotHideTheDecksPanelsForTheRestOfTheLecture) {
    const int step = stepHidingPanels();
    ASSERT_GT(step, 0) << "the lecture has a step that hides its panels, then reveals the readouts";
    goTo(step);
    press(kKeyH);
    EXPECT_TRUE(scene.showUi && scene.views.controls && scene.views.readouts) << "brought out";
    press(kKeyH);
    expectPanelsAsTheDeck(); // put away: as the deck has them, not all hidden
    press(kKeyPageDown);     // the reveal of the readouts
    EXPECT_EQ(presenter->cursor(), (DeckCursor{step - 1, 1}));
    expectPanelsAsTheDeck();
    EXPECT_TRUE(scene.views.readouts);
    // Brought out and left out: the next move puts them back to the deck's.
    press(kKeyH);
    EXPECT_TRUE(scene.views.controls);
    while (presenter->cursor().step == step - 1) press(kKeyPageDown);
    expectPanelsAsTheDeck();
    // Where the step shows both panels, H puts them away, and the next step has its own.
    for (int i = 0; i < int(deck.steps.size()); ++i) {
        const ViewSet v = deck.steps[size_t(i)].scene.views;
        if (!(v.controls && v.readouts)) continue;
        goTo(i + 1);
        press(kKeyH);
        EXPECT_FALSE(scene.showUi);
        press(kKeyPageDown);
        expectPanelsAsTheDeck();
        break;
    }
    // Every step walked with H pressed twice in each shows each stage's panels.
    press(kKeyHome);
    for (size_t n = 0; n < cursorCount(deck); ++n) {
        press(kKeyH);
        press(kKeyH);
        expectPanelsAsTheDeck();
        press(kKeyPageDown);
    }
    EXPECT_EQ(presenter->cursor(), (DeckCursor{int(deck.steps.size()) - 1, deck.steps.back().stageCount() - 1}));
}

// Taps within one frame act in the order pressed: an H after the Enter of a step number brings
// out the panels of the step it goes to (the move used to put back the old step's, undoing it).
TEST_F(ClickerTest, KeysAfterAMoveInTheSameFrameActOnTheStepItShows) {
    const int step = stepHidingPanels();
    ASSERT_GT(step, 0);
    for (int key : {int(kKeyDigit0) + step, int(kKeyEnter), int(kKeyH)}) ui.pendingKeys.push_back({key, false, 0});
    for (int frames = 0; frames < 5; ++frames) {
        frame();
        presenter->update(scene, ui, 1.0 / 60.0);
    }
    EXPECT_EQ(presenter->cursor(), (DeckCursor{step - 1, 0}));
    EXPECT_TRUE(scene.showUi && scene.views.controls && scene.views.readouts);
}

// A text field left with the keyboard swallowed every clicker key: PageDown and PageUp reach the
// deck all the same, and the field lets go, so that the keys after them are the deck's again.
TEST_F(ClickerTest, ClickerKeysReachTheDeckWhileATextFieldHasTheKeyboard) {
    press(kKeyH); // the controls out, to type in
    clickWidget("header file");
    clickWidget("scene path");
    frame();
    ASSERT_TRUE(ImGui::GetIO().WantTextInput) << "the scene path field has the keyboard";
    press(kKeyDigit0 + 3); // typed into the field: no step number
    EXPECT_TRUE(ui.deckDigits.empty());
    press(kKeyPageDown);
    EXPECT_EQ(presenter->cursor(), (DeckCursor{0, 1}));
    frame();
    EXPECT_FALSE(ImGui::GetIO().WantTextInput) << "the field let go of the keyboard";
    press(kKeySpace);
    EXPECT_EQ(presenter->cursor(), (DeckCursor{1, 0}));
    press(kKeyPageUp);
    EXPECT_EQ(presenter->cursor(), (DeckCursor{0, 1}));
}

// --auto: the first key stops the tour and does nothing else (the step stays whole, its reveals
// shown), and says so; the keys after it drive the deck; Esc and a click stop it too.
TEST_F(ClickerTest, TheTourGivesWayToTheFirstKeyEscOrClick) {
    for (int how = 0; how < 3; ++how) {
        open(5.0);
        EXPECT_TRUE(presenter->update(scene, ui, 5.5)); // the tour goes on by itself
        const DeckCursor at{1, deck.steps[1].stageCount() - 1};
        ASSERT_EQ(presenter->cursor(), at);
        ASSERT_TRUE(scene.slide.large);
        if (how == 0) press(kKeyPageDown);
        if (how == 1) press(kKeyEscape);
        if (how == 2) {
            click(800, 450);
            presenter->update(scene, ui, 1.0 / 60.0);
        }
        SCOPED_TRACE(how);
        EXPECT_FALSE(presenter->touring());
        EXPECT_FALSE(ui.deckTour);
        EXPECT_EQ(presenter->cursor(), at) << "the key that stops the tour does not move";
        EXPECT_FALSE(scene.slide.large);
        EXPECT_EQ(ui.status.rfind("tour stopped at step 2 / ", 0), 0u) << ui.status;
        EXPECT_EQ(ui.toast, ui.status);
        EXPECT_FALSE(ui.requestFullscreenToggle) << "Esc stopped the tour and did nothing else";
        const std::vector<std::string> moves = presenter->takeMoves();
        ASSERT_FALSE(moves.empty());
        EXPECT_EQ(moves.back(), ui.status);
        EXPECT_FALSE(presenter->update(scene, ui, 60.0)) << "no more steps by themselves";
        press(kKeyPageDown);
        EXPECT_EQ(presenter->cursor(), (DeckCursor{2, 0}));
    }
}

// B and '.' (and the keypad's '.') blank the screen; a second press, Esc or any key brings the
// picture back and does nothing else, so no reveal happens unseen.
TEST_F(ClickerTest, BlackOutAndBack) {
    for (int key : {kKeyB, kKeyPeriod, kKeyKpDecimal}) {
        press(key);
        EXPECT_TRUE(ui.blackout) << key;
        press(key);
        EXPECT_FALSE(ui.blackout) << key;
    }
    press(kKeyB);
    press(kKeyEscape);
    EXPECT_FALSE(ui.blackout);
    EXPECT_FALSE(ui.requestFullscreenToggle);
    press(kKeyPeriod);
    press(kKeyPageDown);
    EXPECT_FALSE(ui.blackout);
    EXPECT_EQ(presenter->cursor(), (DeckCursor{0, 0})) << "the key that ends the black-out does not move";
    press(kKeyPageDown);
    EXPECT_EQ(presenter->cursor(), (DeckCursor{0, 1}));
}

// The keypad's digits and Enter are the digits and Enter; the number is shown while typed, Esc
// forgets it (and does not leave fullscreen).
TEST_F(ClickerTest, KeypadDigitsTypeAStepNumberShownWhileTyped) {
    press(kKeyKp0 + 1);
    press(kKeyKp0 + 0);
    EXPECT_EQ(ui.deckDigits, "10");
    EXPECT_EQ(ui.toast.rfind("go to step 10_", 0), 0u) << ui.toast;
    EXPECT_GT(ui.toastSeconds, 0.0f);
    ui.fullscreen = true;
    press(kKeyEscape);
    EXPECT_TRUE(ui.deckDigits.empty());
    EXPECT_LE(ui.toastSeconds, 0.0f) << "the number is no longer shown";
    EXPECT_FALSE(ui.requestFullscreenToggle) << "Esc forgot the number and did nothing else";
    press(kKeyKpEnter);
    EXPECT_EQ(presenter->cursor(), (DeckCursor{0, 0}));
    press(kKeyKp0 + 9);
    press(kKeyKpEnter);
    EXPECT_EQ(presenter->cursor(), (DeckCursor{8, 0}));
    press(kKeyDigit0 + 1);
    press(kKeyKp0 + 2);
    press(kKeyEnter);
    EXPECT_EQ(presenter->cursor(), (DeckCursor{11, 0}));
    EXPECT_LE(ui.toastSeconds, 0.0f);
}

// P plays and pauses inside a deck (space goes on there); Q and C show and hide the S^3 view and
// the component curves; none of them moves the deck.
TEST_F(ClickerTest, PlayPauseAndViewKeysInADeck) {
    const bool playing = scene.playing, s3 = scene.views.s3, components = scene.views.components;
    press(kKeyP);
    EXPECT_NE(scene.playing, playing);
    press(kKeyP);
    EXPECT_EQ(scene.playing, playing);
    press(kKeyQ);
    EXPECT_NE(scene.views.s3, s3);
    press(kKeyC);
    EXPECT_NE(scene.views.components, components);
    EXPECT_EQ(presenter->cursor(), (DeckCursor{0, 0}));
    press(kKeyPageDown); // a reveal keeps the students' view, as it keeps their edits
    EXPECT_NE(scene.views.s3, s3);
    press(kKeyPageDown); // the next step shows its own
    EXPECT_EQ(scene.views, deckViewAt(deck, presenter->cursor()).scene.views);
}

// A preset clicked mid-deck: the band says the deck was left and which step the next key brings
// back (no caption of the step over the preset's scene); the next key returns to that step.
TEST_F(ClickerTest, APresetMidDeckIsShownAndTheNextKeyReturns) {
    press(kKeyPageDown);
    const DeckCursor at = presenter->cursor();
    press(kKeyH); // the controls out, to click a preset
    clickWidget("preset 4");
    presenter->update(scene, ui, 1.0 / 60.0);
    EXPECT_EQ(ui.lastPreset, 3);
    EXPECT_TRUE(presenter->offDeck());
    EXPECT_EQ(scene.slide.counter, "off the deck");
    EXPECT_EQ(scene.slide.title.rfind("preset 4", 0), 0u) << scene.slide.title;
    EXPECT_NE(scene.slide.caption.find("step 1 / "), std::string::npos) << scene.slide.caption;
    EXPECT_NE(scene.slide.caption, deckViewAt(deck, at).caption);
    press(kKeyPageDown);
    EXPECT_FALSE(presenter->offDeck());
    EXPECT_EQ(presenter->cursor(), at) << "the first key returns, and does not go on";
    const DeckView v = deckViewAt(deck, at);
    EXPECT_EQ(scene.slide, slideText(v));
    EXPECT_EQ(scene.views, v.scene.views);
    EXPECT_EQ(scene.methods, v.scene.methods);
    press(kKeyPageDown);
    EXPECT_EQ(presenter->cursor(), (DeckCursor{1, 0}));
}

// The presenter screen's page: where the deck is, what the next click shows (a reveal, the next
// step, or nothing at the end), the step's notes, the time of day and the time elapsed.
TEST_F(ClickerTest, ThePresenterScreenSaysWhereTheDeckIsWhatComesNextAndTheNotes) {
    Deck d = deck;
    d.steps[0].notes = "Ask: which one is faster?";
    std::tm noon{};
    noon.tm_year = 126;
    noon.tm_mon = 11;
    noon.tm_mday = 22;
    noon.tm_hour = 14;
    noon.tm_min = 5;
    noon.tm_isdst = -1;
    const std::time_t at = std::mktime(&noon);
    PresenterPage p = presenterPage(d, {0, 0}, 727.0, at);
    EXPECT_EQ(p.now, "Step 1 / 12 \u00B7 stage 1 of 2: " + d.steps[0].title);
    EXPECT_EQ(p.caption, d.steps[0].caption);
    EXPECT_EQ(p.next.rfind("Next: the reveal \u00B7 stage 2 of 2", 0), 0u) << p.next;
    EXPECT_EQ(p.notes, "Ask: which one is faster?");
    EXPECT_EQ(p.clock, "14:05");
    EXPECT_EQ(p.elapsed, "12:07");
    p = presenterPage(d, {0, 1}, 3725.0, at);
    EXPECT_EQ(p.next, "Next: step 2 / 12: " + d.steps[1].title);
    EXPECT_EQ(p.elapsed, "1:02:05");
    p = presenterPage(d, {11, d.steps[11].stageCount() - 1}, 0.0, at);
    EXPECT_EQ(p.next, "Next: nothing, the end of the deck");
    EXPECT_EQ(p.notes, d.steps[11].notes);
    ImGui::NewFrame();
    drawPresenterScreen(presenterPage(d, {0, 0}, 1.0, at), ui);
    ImGui::Render();
    for (const char* part : {"presenter clock", "presenter now", "presenter next", "presenter notes"}) {
        const PanelsRect r = rect(part);
        EXPECT_GT(r.x1 - r.x0, 0.0f) << part;
    }
    EXPECT_LT(rect("presenter now").y0, rect("presenter notes").y0) << "where, then the notes";
}

// Ctrl+Q quits; with unsaved edits the first press asks, a second quits, any other key stays.
// A playing h, the camera or the room's settings are no edits.
TEST_F(PanelsTest, CtrlQQuitsAndAsksFirstWhenTheSceneHasUnsavedEdits) {
    ui.savedScene = scene;
    scene.h = 0.9;
    scene.playing = true;
    scene.camera.yawDeg += 30.0;
    scene.uiScale = 1.5;
    EXPECT_FALSE(hasUnsavedEdits(scene, ui));
    pressKey(kKeyQ, kModCtrl);
    EXPECT_TRUE(ui.requestQuit);
    ui.requestQuit = false;
    scene.uiScale = 0.8;

    scene.sequence.keys[1].q = -scene.sequence.keys[1].q; // an edit of the lesson
    ASSERT_TRUE(hasUnsavedEdits(scene, ui));
    pressKey(kKeyQ, kModCtrl);
    EXPECT_FALSE(ui.requestQuit);
    EXPECT_TRUE(ui.quitAsked);
    EXPECT_NE(ui.toast.find("unsaved"), std::string::npos) << ui.toast;
    pressKey(kKeyR); // stays
    EXPECT_FALSE(ui.quitAsked);
    pressKey(kKeyQ, kModCtrl);
    pressKey(kKeyQ, kModCtrl);
    EXPECT_TRUE(ui.requestQuit);
    EXPECT_FALSE(scene.views.s3) << "Ctrl+Q is not Q";
}

} // namespace
} // namespace slerpviz
