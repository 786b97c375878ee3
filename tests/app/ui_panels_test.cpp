// The panels driven headlessly, as a user would: an ImGui context with no backend (fonts built,
// nothing rendered), mouse and key input through io, and assertions on SceneState / UiState.
// Label "ui": needs no display and no GL.
#include "core/measures.hpp"
#include "render/camera.hpp"
#include "render/frame.hpp"
#include "render/layout.hpp"
#include "scene/presets.hpp"
#include "scene/scene_io.hpp"
#include "ui/arcball.hpp"
#include "ui/panels.hpp"

#include "panels_fixture.hpp"

#include <imgui.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <string>
#include <tuple>
#include <vector>

namespace slerpviz {
namespace {

TEST_F(PanelsTest, DraggingTheHSliderSetsH) {
    const PanelsRect r = rect("h slider");
    ASSERT_GT(r.x1 - r.x0, 100.0f);
    ImGuiIO& io = ImGui::GetIO();
    io.MousePos = ImVec2(r.x0 + 5, 0.5f * (r.y0 + r.y1));
    frame();
    io.MouseDown[0] = true;
    frame();
    EXPECT_TRUE(io.WantCaptureMouse); // the window must not orbit while the slider is dragged
    // The item's rect includes the label "h" on the right; the grab's centre runs over the frame
    // less the grab's width, so at 80 % of the frame h is 0.8 within grab/frame (~0.05).
    const ImGuiStyle& st = ImGui::GetStyle();
    const float frameW = r.x1 - r.x0 - ImGui::CalcTextSize("h").x - st.ItemInnerSpacing.x;
    io.MousePos = ImVec2(r.x0 + 0.8f * frameW, 0.5f * (r.y0 + r.y1));
    frame(2);
    EXPECT_NEAR(scene.h, 0.8, 0.05);
    io.MousePos = ImVec2(r.x0 - 200.0f, 0.5f * (r.y0 + r.y1)); // past the left end: h = 0
    frame(2);
    EXPECT_DOUBLE_EQ(scene.h, 0.0);
    io.MouseDown[0] = false;
    frame();
    io.MousePos = ImVec2(800.0f, 450.0f); // after release, moving does not change h
    frame();
    EXPECT_DOUBLE_EQ(scene.h, 0.0);
}

TEST_F(PanelsTest, NumberKeyAppliesPreset) {
    pressKey(kKeyDigit1 + 1); // key '2': LERP vs SLERP 170 deg
    const SceneState want = presetScene(1);
    EXPECT_EQ(ui.lastPreset, 1);
    ASSERT_EQ(scene.sequence.keys.size(), 2u);
    EXPECT_NEAR(rotationAngleBetween(scene.p(), scene.q()), 170.0 * M_PI / 180.0, 1e-9);
    EXPECT_EQ(scene.methods, want.methods);
    pressKey(kKeyDigit1 + 3); // key '4': q vs -q, as given
    EXPECT_EQ(scene.path, Path::AsGiven);
    EXPECT_LT(dot4(scene.p(), scene.q()), 0.0);
}

TEST_F(PanelsTest, ClickingAPresetRowAppliesIt) {
    clickWidget("preset 6");
    EXPECT_EQ(ui.lastPreset, 5);
    EXPECT_EQ(scene.methods, presetScene(5).methods);
}

TEST_F(PanelsTest, ArrowKeysStepHByOneTick) {
    scene.h = 0.5;
    scene.ticks = 20;
    pressKey(kKeyRight);
    EXPECT_NEAR(scene.h, 0.55, 1e-12);
    pressKey(kKeyLeft);
    pressKey(kKeyLeft);
    EXPECT_NEAR(scene.h, 0.45, 1e-12);
    scene.h = 1.0;
    pressKey(kKeyRight); // clamped at the end of [0, 1]
    EXPECT_DOUBLE_EQ(scene.h, 1.0);
}

TEST_F(PanelsTest, HHidesAndShowsThePanels) {
    const int withPanels = ImGui::GetDrawData()->TotalVtxCount;
    pressKey(kKeyH);
    EXPECT_FALSE(scene.showUi);
    EXPECT_LT(ImGui::GetDrawData()->TotalVtxCount, withPanels / 10);
    pressKey(kKeyH);
    EXPECT_TRUE(scene.showUi);
}

TEST_F(PanelsTest, ShortcutKeysRaiseRequests) {
    pressKey(kKeyS);
    EXPECT_TRUE(ui.requestScreenshot);
    pressKey(kKeyR);
    EXPECT_TRUE(ui.requestResetView);
    pressKey(kKeyF11);
    EXPECT_TRUE(ui.requestFullscreenToggle);
}

// All of these presses in one frame: a clicker's taps, each pressed and released within a frame.
void queueKeys(UiState& ui, std::initializer_list<int> keys, bool repeat = false) {
    for (int k : keys) ui.pendingKeys.push_back({k, repeat, 0});
}

// io.KeysDown sees at most one press of a key a frame; the queue sees each (issue 12: ten
// taps moved h six steps).
TEST_F(PanelsTest, EveryPressInOneFrameStepsH) {
    scene.h = 0.2;
    scene.ticks = 20;
    for (int i = 0; i < 10; ++i) queueKeys(ui, {kKeyPageDown});
    frame();
    EXPECT_NEAR(scene.h, 0.7, 1e-12);
    EXPECT_TRUE(ui.pendingKeys.empty());
    frame(); // handled once: nothing left for the next frame
    EXPECT_NEAR(scene.h, 0.7, 1e-12);
    queueKeys(ui, {kKeyPageUp, kKeyLeft, kKeyDown, kKeyPageUp});
    queueKeys(ui, {kKeyLeft}, true); // a held key's auto-repeat steps too
    queueKeys(ui, {kKeyRight, kKeyUp});
    frame();
    EXPECT_NEAR(scene.h, 0.55, 1e-12);
}

TEST_F(PanelsTest, HomeAndEndGoToTheFirstAndLastKey) {
    scene.extrapolate = true; // the ends of h's range are then -0.5 and 1.5, the keys' still 0, 1
    scene.h = 0.3;
    pressKey(kKeyEnd);
    EXPECT_DOUBLE_EQ(scene.h, 1.0);
    pressKey(kKeyHome);
    EXPECT_DOUBLE_EQ(scene.h, 0.0);
    scene.sequence.keys.push_back({2.5, fromAxisAngleDeg({1, 0, 0}, 40.0)});
    scene.h = 1.2;
    pressKey(kKeyEnd);
    EXPECT_DOUBLE_EQ(scene.h, 2.5);
}

TEST_F(PanelsTest, EscLeavesFullscreenOnlyWhenFullscreen) {
    ui.fullscreen = false;
    pressKey(kKeyEscape);
    EXPECT_FALSE(ui.requestFullscreenToggle);
    ui.fullscreen = true;
    pressKey(kKeyEscape);
    EXPECT_TRUE(ui.requestFullscreenToggle);
    // Windowed, F11 then Esc in one frame: in and out again, so nothing to do; F11 alone toggles.
    ui.requestFullscreenToggle = ui.fullscreen = false;
    queueKeys(ui, {kKeyF11, kKeyEscape});
    frame();
    EXPECT_FALSE(ui.requestFullscreenToggle);
    queueKeys(ui, {kKeyF11, kKeyEscape, kKeyF11});
    frame();
    EXPECT_TRUE(ui.requestFullscreenToggle);
}

// A text field being edited gets the digits (ImGui's characters); no preset is applied, and the
// press is not kept for after the field is left. Ctrl, Alt and Super combinations are no shortcuts.
TEST_F(PanelsTest, TextFieldTakesDigitsAndNoShortcutFires) {
    scene.sequence.keys.push_back({2.0, fromAxisAngleDeg({1, 0, 0}, 40.0)});
    const auto methods = scene.methods;
    // Without a deck the digits would be presets 2 and 5 (two keys again); with one, slide numbers.
    for (const auto& [deck, typed, want] : {std::tuple{false, "2.5", 2.5}, std::tuple{true, "2.75", 2.75}}) {
        ui.deckActive = deck;
        clickWidget("key time 3");
        ASSERT_TRUE(ImGui::GetIO().WantTextInput) << "the key's time field did not take the keyboard";
        // As the window gives them: each key a press in the queue and a character for ImGui.
        for (const char* c = typed; *c; ++c) {
            if (*c != '.') ui.pendingKeys.push_back({kKeyDigit0 + (*c - '0'), false, 0});
            const char one[2] = {*c, 0};
            ImGui::GetIO().AddInputCharactersUTF8(one);
            frame();
        }
        click(900.0f, 700.0f); // leave the field: the time is applied
        frame();
        EXPECT_FALSE(ImGui::GetIO().WantTextInput);
        ASSERT_EQ(scene.sequence.keys.size(), 3u) << "a preset was applied";
        EXPECT_DOUBLE_EQ(scene.sequence.keys[2].time, want);
        EXPECT_EQ(ui.lastPreset, -1);
        EXPECT_EQ(scene.methods, methods);
        EXPECT_TRUE(ui.deckDigits.empty());
        EXPECT_TRUE(ui.presenterRequests.empty());
    }
    ui.deckActive = false;

    pressKey(kKeyDigit1 + 1, kModCtrl);
    pressKey(kKeyH, kModAlt);
    pressKey(kKeyS, kModSuper);
    EXPECT_EQ(ui.lastPreset, -1);
    EXPECT_TRUE(scene.showUi);
    EXPECT_FALSE(ui.requestScreenshot);
    pressKey(kKeyDigit1 + 1, kModShift); // Shift is no combination
    EXPECT_EQ(ui.lastPreset, 1);
}

// With a deck open the presenter's keys become requests for the window, h and the presets stay.
TEST_F(PanelsTest, DeckTurnsPresenterKeysIntoRequests) {
    using A = PresenterAction;
    scene.h = 0.5;
    scene.ticks = 20;
    queueKeys(ui, {kKeyPageDown, kKeySpace});
    frame();
    EXPECT_TRUE(ui.presenterRequests.empty()) << "requests without a deck";
    EXPECT_NEAR(scene.h, 0.55, 1e-12);
    EXPECT_TRUE(scene.playing);
    scene.playing = false;

    ui.deckActive = true;
    queueKeys(ui, {kKeyPageDown, kKeySpace, kKeyRight, kKeyPageUp, kKeyLeft, kKeyHome, kKeyEnd});
    queueKeys(ui, {kKeyPageDown}, true); // a held button is one slide, not many
    queueKeys(ui, {kKeyDigit1, kKeyDigit0 + 2, kKeyEnter});
    queueKeys(ui, {kKeyDigit0 + 3, kKeyKpEnter, kKeyEnter}); // Enter with no digits: nothing
    queueKeys(ui, {kKeyDigit0 + 4, kKeyEscape, kKeyEnter});  // Esc forgets the digits
    queueKeys(ui, {kKeyDigit0 + 5, kKeyUp, kKeyEnter});      // so does an h step
    // A frame's keys end at a deck move (the keys after it act on the step it shows): the
    // window's presenter takes each frame's request, as here.
    std::vector<PresenterRequest> got;
    for (int frames = 0; frames < 20 && !ui.pendingKeys.empty(); ++frames) {
        frame();
        EXPECT_LE(ui.presenterRequests.size(), 1u);
        got.insert(got.end(), ui.presenterRequests.begin(), ui.presenterRequests.end());
        ui.presenterRequests.clear();
    }
    EXPECT_TRUE(ui.pendingKeys.empty());
    const std::vector<PresenterRequest> want = {
        {A::Next, 0}, {A::Next, 0}, {A::Next, 0}, {A::Back, 0}, {A::Back, 0},
        {A::First, 0}, {A::Last, 0}, {A::JumpTo, 12}, {A::JumpTo, 3}};
    EXPECT_EQ(got, want);
    EXPECT_NEAR(scene.h, 0.6, 1e-12); // only Up moved it
    EXPECT_FALSE(scene.playing);
    EXPECT_EQ(ui.lastPreset, -1) << "a slide number's digits picked a preset";
    EXPECT_TRUE(ui.deckDigits.empty());
}

TEST_F(PanelsTest, NegateQButtonFlipsTheSignOfPDotQ) {
    const Quatd q0 = scene.q();
    const double d0 = dot4(scene.p(), q0);
    clickWidget("negate q");
    EXPECT_DOUBLE_EQ(dot4(scene.p(), scene.q()), -d0);
    EXPECT_DOUBLE_EQ(scene.q().w, -q0.w);
}

// Symmetry: swapping p and q with h mirrored shows the same orientation (the same path run
// backwards), for keys on either side of p.q = 0.
TEST_F(PanelsTest, SwapPAndQKeepsTheObjectWhereItIs) {
    for (const Quatd& q : {fromAxisAngleDeg({0.3, 0.2, 1.0}, 170.0), fromAxisAngleDeg({1, 0, 0}, 300.0)}) {
        scene.sequence.keys.back().q = q;
        scene.h = 0.3;
        const Quatd p0 = scene.p(), q0 = scene.q();
        const Quatd before = orientationAt(scene, Method::Slerp, scene.h);
        clickWidget("swap p q");
        EXPECT_EQ(scene.p(), q0);
        EXPECT_EQ(scene.q(), p0);
        EXPECT_DOUBLE_EQ(scene.h, 0.7);
        EXPECT_LT(rotationAngleBetween(orientationAt(scene, Method::Slerp, scene.h), before), 1e-12);
    }
}

// The homework's answer is hidden until asked for; the teacher switch shows it throughout.
TEST_F(PanelsTest, HomeworkAnswerIsHiddenUntilAskedFor) {
    ui.selectTab = 2;
    frame(2);
    EXPECT_FALSE(ui.homeworkAnswerShown);
    clickWidget("show answer");
    EXPECT_TRUE(ui.homeworkAnswerShown);
    clickWidget("show answer"); // now "hide answer", in the same place
    EXPECT_FALSE(ui.homeworkAnswerShown);
    ui.teacherMode = true;
    frame(2);
    clickWidget("show answer"); // where the button was: in teacher mode there is none to press
    EXPECT_FALSE(ui.homeworkAnswerShown) << "teacher mode still drew the button";
}

// The homework preset opens the Homework tab with r = p^-1 q and the scene's h filled in.
TEST_F(PanelsTest, HomeworkPresetFillsRWithPInverseQ) {
    int index = -1;
    for (int i = 0; i < kPresetCount; ++i)
        if (std::string(presetName(i)).rfind("homework", 0) == 0) index = i;
    ASSERT_GE(index, 0);
    pressKey(kKeyDigit1 + index);
    EXPECT_EQ(ui.selectTab, -1) << "the tab request was applied";
    const Quatd r = inverseUnit(scene.p()) * alignForPath(scene.p(), scene.q(), scene.path);
    const Quatd typed = fromAxisAngleDeg({ui.hwAxis[0], ui.hwAxis[1], ui.hwAxis[2]}, ui.hwAngleDeg);
    EXPECT_LT(rotationAngleBetween(typed, r), 1e-12);
    EXPECT_DOUBLE_EQ(ui.hwH, scene.h);
}

// After the homework preset, another preset's r: the tab follows the keys shown (it kept preset
// 8's r after key 9).
TEST_F(PanelsTest, HomeworkRFollowsTheCurrentPreset) {
    for (int index : {7, 8, 0}) {
        pressKey(kKeyDigit1 + index);
        frame(1);
        const Quatd r = inverseUnit(scene.p()) * alignForPath(scene.p(), scene.q(), scene.path);
        const Quatd typed = fromAxisAngleDeg({ui.hwAxis[0], ui.hwAxis[1], ui.hwAxis[2]}, ui.hwAngleDeg);
        EXPECT_LT(rotationAngleBetween(typed, r), 1e-12) << "preset " << index + 1;
    }
}

// Rounding noise in a key (here -1e-17 in y and z) is shown as 0, not "-0.000".
TEST_F(PanelsTest, KeyEditorsShowNoNegativeZero) {
    scene.sequence.keys.back().q = Quatd(std::sqrt(0.5), std::sqrt(0.5), -1e-17, -1e-17);
    frame(2);
    for (int i = 1; i < 3; ++i) {
        EXPECT_EQ(ui.edit[1].axis[i], 0.0);
        EXPECT_FALSE(std::signbit(ui.edit[1].axis[i])) << "axis " << i;
        EXPECT_FALSE(std::signbit(ui.edit[1].raw[i + 1])) << "raw " << i + 1;
    }
    // Real values are kept exactly (editing one field applies the others as they stand).
    EXPECT_EQ(ui.edit[1].raw[0], std::sqrt(0.5));
}

TEST_F(PanelsTest, MethodCheckboxTogglesTheMethod) {
    ASSERT_EQ(std::count(scene.methods.begin(), scene.methods.end(), Method::Lerp), 0);
    clickWidget("method lerp");
    EXPECT_EQ(scene.methods.back(), Method::Lerp);
    clickWidget("method slerp");
    EXPECT_EQ(std::count(scene.methods.begin(), scene.methods.end(), Method::Slerp), 0);
}

TEST_F(PanelsTest, ZeroRawQuaternionIsAnErrorNotANaN) {
    applyPreset(scene, ui, 0); // p = identity: typing w = 0 makes it (0, 0, 0, 0)
    ui.editMode = KeyEditMode::Raw;
    frame();
    const PanelsRect r = rect("p raw");
    // The first of the four fields is w; scalar inputs select all on a click, so typing replaces.
    click(r.x0 + 6, 0.5f * (r.y0 + r.y1));
    typeText("0");
    frame();
    EXPECT_TRUE(isFinite(scene.p()));
    EXPECT_DOUBLE_EQ(scene.p().w, 1.0); // unchanged
    EXPECT_NE(ui.edit[0].error.find("zero-length"), std::string::npos) << ui.edit[0].error;
    // Typing a non-unit value applies it normalised.
    typeText("1"); // field text is now "01"
    frame();
    EXPECT_TRUE(ui.edit[0].error.empty());
    EXPECT_DOUBLE_EQ(scene.p().w, 1.0);
}

// The text mode takes the command line's forms: typed, applied on Enter, a bad one refused with
// the parser's message and the key unchanged.
TEST_F(PanelsTest, TextEntryTakesTheCommandLinesForms) {
    applyPreset(scene, ui, 0);
    ui.editMode = KeyEditMode::Text;
    frame();
    EXPECT_STREQ(ui.edit[1].text, "0,0,1@90"); // the key shown in a form the field takes
    auto enter = [&](const char* text) {
        ui.edit[1].text[0] = '\0';
        clickWidget("q text");
        typeText(text);
        pressKey(257);
        frame();
    };
    enter("euler:ZYX:0,0,90");
    EXPECT_TRUE(ui.edit[1].error.empty()) << ui.edit[1].error;
    EXPECT_LT(rotationAngleBetween(scene.q(), Quatd(std::sqrt(0.5), std::sqrt(0.5), 0, 0)), 1e-15);
    const Quatd before = scene.q();
    enter("w@90");
    EXPECT_NE(ui.edit[1].error.find("unknown axis 'w' in 'w@90'"), std::string::npos) << ui.edit[1].error;
    EXPECT_EQ(scene.q(), before);
    enter("xyzw:0,1,0,1"); // scalar last, not unit: used normalised
    EXPECT_TRUE(ui.edit[1].error.empty()) << ui.edit[1].error;
    EXPECT_LT(rotationAngleBetween(scene.q(), Quatd(std::sqrt(0.5), 0, std::sqrt(0.5), 0)), 1e-15);
    // Typed but not entered: nothing applied yet.
    ui.edit[1].text[0] = '\0';
    clickWidget("q text");
    typeText("z@45");
    EXPECT_LT(rotationAngleBetween(scene.q(), Quatd(std::sqrt(0.5), 0, std::sqrt(0.5), 0)), 1e-15);
}

TEST_F(PanelsTest, RawNonUnitEntryIsNormalisedByTheButton) {
    applyPreset(scene, ui, 0);
    ui.editMode = KeyEditMode::Raw;
    frame();
    const PanelsRect r = rect("q raw");
    click(r.x0 + 6, 0.5f * (r.y0 + r.y1));
    typeText("3");
    frame();
    // q was (cos 45, 0, 0, sin 45): with w = 3 it is used normalised, and stays unit.
    EXPECT_NEAR(norm4(scene.q()), 1.0, 1e-12);
    EXPECT_NEAR(scene.q().w, 3.0 / std::sqrt(9.0 + 0.5), 1e-12);
    EXPECT_DOUBLE_EQ(ui.edit[1].raw[0], 3.0);
    clickWidget("q normalise");
    EXPECT_NEAR(ui.edit[1].raw[0], scene.q().w, 1e-15);
}

TEST_F(PanelsTest, SaveAndLoadButtonsRoundTripAndKeepStateOnError) {
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() / ("slerpviz_ui_test_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    ui.scenePath = (dir / "saved.json").string();
    applyPreset(scene, ui, 5);
    clickWidget("header file");
    ASSERT_TRUE(ui.widgetRects.count("save")) << "Scene file section did not open";
    clickWidget("save");
    ASSERT_FALSE(ui.statusIsError) << ui.status;
    const SceneState saved = scene;
    applyPreset(scene, ui, 0);
    clickWidget("load");
    ASSERT_FALSE(ui.statusIsError) << ui.status;
    EXPECT_EQ(scene.methods, saved.methods);
    EXPECT_DOUBLE_EQ(scene.q().x, saved.q().x);
    // A broken file: the error is shown and the scene is kept.
    std::ofstream(dir / "broken.json") << "{\"format\": \"slerpviz-scene\", \"version\": 1, \"keys\": [";
    ui.scenePath = (dir / "broken.json").string();
    const SceneState before = scene;
    clickWidget("load");
    EXPECT_TRUE(ui.statusIsError);
    EXPECT_NE(ui.status.find("load failed"), std::string::npos);
    EXPECT_EQ(scene.methods, before.methods);
    EXPECT_DOUBLE_EQ(scene.q().x, before.q().x);
}

// "save" writes over the scene's own file at once, over any other existing file only when
// pressed a second time (it wrote ./scene.json over anything of that name), and never over a
// file the lesson reads (a deck, its steps' scenes).
TEST_F(PanelsTest, SaveAsksBeforeReplacingAnotherFileAndNeverWritesTheLessonsInputs) {
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / ("slerpviz_ui_save_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    auto text = [](const fs::path& p) {
        std::ifstream in(p);
        return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    };
    clickWidget("header file");
    ASSERT_TRUE(ui.widgetRects.count("save")) << "Scene file section did not open";

    std::ofstream(dir / "other.json") << "precious";
    ui.scenePath = (dir / "other.json").string();
    clickWidget("save");
    EXPECT_TRUE(ui.statusIsError);
    EXPECT_NE(ui.status.find("already exists"), std::string::npos) << ui.status;
    EXPECT_EQ(text(dir / "other.json"), "precious");
    clickWidget("save"); // asked, and pressed again: replaced
    EXPECT_FALSE(ui.statusIsError) << ui.status;
    EXPECT_EQ(text(dir / "other.json").rfind("{", 0), 0u);
    EXPECT_EQ(ui.sceneOrigin, ui.scenePath);

    // Loaded from a file: saved back into it without a question.
    std::ofstream(dir / "lesson.json") << text(dir / "other.json");
    ui.scenePath = (dir / "lesson.json").string();
    clickWidget("load");
    ASSERT_FALSE(ui.statusIsError) << ui.status;
    scene.h = 0.125;
    clickWidget("save");
    EXPECT_FALSE(ui.statusIsError) << ui.status;
    EXPECT_NE(text(dir / "lesson.json").find("0.125"), std::string::npos);

    // A new name asks nothing; a changed name cancels a pending question.
    std::ofstream(dir / "third.json") << "precious";
    ui.scenePath = (dir / "third.json").string();
    clickWidget("save");
    ui.scenePath = (dir / "new.json").string();
    clickWidget("save");
    EXPECT_FALSE(ui.statusIsError) << ui.status;
    EXPECT_TRUE(fs::exists(dir / "new.json"));
    ui.scenePath = (dir / "third.json").string();
    clickWidget("save");
    EXPECT_EQ(text(dir / "third.json"), "precious") << "one press after the name changed back";

    // A file the lesson reads: refused however often save is pressed.
    std::ofstream(dir / "deck.json") << "the deck";
    ui.readOnlyInputs = {(dir / "deck.json").string()};
    ui.scenePath = (dir / "deck.json").string();
    clickWidget("save");
    clickWidget("save");
    EXPECT_TRUE(ui.statusIsError);
    EXPECT_NE(ui.status.find("a file this lesson reads"), std::string::npos) << ui.status;
    EXPECT_EQ(text(dir / "deck.json"), "the deck");
    fs::remove_all(dir);
}

TEST_F(PanelsTest, FontsAreRasterisedAtTheScaledSize) {
    ASSERT_TRUE(loadFonts(2.0f));
    unsigned char* px = nullptr;
    int w = 0, h = 0;
    ImGui::GetIO().Fonts->GetTexDataAsRGBA32(&px, &w, &h);
    EXPECT_FLOAT_EQ(ImGui::GetIO().Fonts->Fonts[0]->FontSize, 32.0f);
    // Greek letters of the readouts are baked (Omega, theta, omega).
    for (ImWchar c : {ImWchar(0x03A9), ImWchar(0x03B8), ImWchar(0x03C9)})
        EXPECT_NE(ImGui::GetIO().Fonts->Fonts[0]->FindGlyphNoFallback(c), nullptr) << int(c);
}

TEST(Presets, EveryPresetRoundTripsThroughTheSceneFile) {
    for (int i = 0; i < kPresetCount; ++i) {
        const SceneState s = presetScene(i);
        EXPECT_STRNE(presetName(i), "");
        const SceneLoad back = parseScene(sceneToJson(s));
        ASSERT_TRUE(back.ok) << i << ": " << back.error;
        ASSERT_EQ(back.state.sequence.keys.size(), s.sequence.keys.size());
        for (size_t k = 0; k < s.sequence.keys.size(); ++k)
            EXPECT_LT(diffNorm(back.state.sequence.keys[k].q, s.sequence.keys[k].q), 1e-12) << i;
        EXPECT_EQ(back.state.methods, s.methods) << i;
        EXPECT_EQ(back.state.path, s.path) << i;
    }
}

TEST(Presets, ShowWhatTheirNamesSay) {
    auto angleDeg = [](const SceneState& s) { return rotationAngleBetween(s.p(), s.q()) * 180.0 / M_PI; };
    EXPECT_NEAR(angleDeg(presetScene(0)), 90.0, 1e-9);
    EXPECT_NEAR(angleDeg(presetScene(1)), 170.0, 1e-9);
    EXPECT_NEAR(angleDeg(presetScene(2)), 1.0, 1e-9);
    EXPECT_NEAR(dot4(presetScene(4).p(), presetScene(4).q()), 0.0, 1e-15);
    const EquivalenceReport differ = equivalenceReport(presetScene(5).p(), presetScene(5).q());
    EXPECT_GT(differ.formResidual[4], 1e-3);
    const EquivalenceReport same = equivalenceReport(presetScene(6).p(), presetScene(6).q());
    EXPECT_LT(same.formResidual[4], kEquivalenceTolerance);
}

TEST(Playback, PingPongTurnsAtTheEndsAndOnceStops) {
    SceneState s;
    UiState ui;
    s.playing = true;
    s.playMode = PlayMode::PingPong;
    s.durationSec = 2.0; // 0.5 h per second
    s.h = 0.9;
    advancePlayback(s, ui, 0.4); // +0.2 -> 1.1 -> reflected to 0.9, going back
    EXPECT_NEAR(s.h, 0.9, 1e-12);
    EXPECT_EQ(ui.playDirection, -1.0);
    advancePlayback(s, ui, 0.2);
    EXPECT_NEAR(s.h, 0.8, 1e-12);
    s.playMode = PlayMode::Once;
    s.h = 0.9;
    advancePlayback(s, ui, 1.0);
    EXPECT_DOUBLE_EQ(s.h, 1.0);
    EXPECT_FALSE(s.playing);
}

TEST(Arcball, DragAcrossTheDiscTurnsTheFrontPointTowardsTheMouse) {
    const SceneState s;
    const CameraState& cam = s.camera;
    const ObjectDisc d = objectDisc(s, 1600, 900);
    ASSERT_GT(d.radiusPx, 100.0f);
    const Quatd q = arcballDelta(cam, d, d.centerPx, d.centerPx + glm::vec2(0.5f * d.radiusPx, 0.0f));
    // The point under the centre (towards the eye) moves to the right of the screen by
    // asin(0.5) = 30 degrees about the camera's up axis.
    EXPECT_NEAR(rotationAngleBetween(q, Quatd(1, 0, 0, 0)) * 180.0 / M_PI, 30.0, 1e-3);
    const glm::dvec3 back = glm::normalize(glm::dvec3(cameraEye(cam)));
    const glm::dvec3 right = glm::normalize(glm::cross(glm::dvec3(0, 0, 1), back));
    const Vec3d moved = rotateVector(q, back);
    EXPECT_NEAR(glm::dot(moved, right), 0.5, 1e-6);
    // A drag up the screen (pixel y falls) turns it up, about the camera's right axis, as far.
    const glm::dvec3 up = glm::cross(back, right);
    const Quatd v = arcballDelta(cam, d, d.centerPx, d.centerPx - glm::vec2(0.0f, 0.5f * d.radiusPx));
    EXPECT_NEAR(rotationAngleBetween(v, Quatd(1, 0, 0, 0)) * 180.0 / M_PI, 30.0, 1e-3);
    EXPECT_NEAR(glm::dot(rotateVector(v, back), up), 0.5, 1e-6);
    EXPECT_NEAR(glm::dot(rotateVector(v, back), right), 0.0, 1e-6);
}

// A drag in the S^3 view turns it in 4D: what is drawn at the centre (the image of -pole) moves
// with the mouse, right for a drag right and up for a drag up; q and -q stay inverse points.
TEST(S3Drag, TheCentreMovesWithTheMouse) {
    SceneState s;
    s.views.s3 = true;
    const FrameLayout lay = frameLayout(s, 1600, 900);
    ASSERT_FALSE(lay.s3.empty());
    std::vector<Quatd> keys{s.p(), s.q()};
    const S3Frame<double> home = s3FrameFor(keys);
    const CameraMatrices cam = s3Camera(s, 1600, 900);
    const glm::vec3 centre = projectToPixel(cam, glm::vec3(0.0f));
    for (auto [dx, dy] : {std::pair{60.0f, 0.0f}, std::pair{0.0f, -60.0f}, std::pair{-40.0f, 25.0f}}) {
        const Rotation4<double> r = s3DragRotation(s, 1600, 900, dx, dy);
        const Vec3d y = stereographic(rotatedFrame(home, r), Quatd(-home.pole));
        const glm::vec3 px = projectToPixel(cam, glm::vec3(float(y.x), float(y.y), float(y.z)));
        EXPECT_GT(glm::dot(glm::vec2(px - centre), glm::vec2(dx, dy)), 0.0f) << dx << ", " << dy;
        // It follows the mouse: as far as the drag, to first order (tan(phi/2) ~ phi/2 and the
        // perspective: within 10 % for these).
        const float moved = glm::length(glm::vec2(px - centre)), asked = glm::length(glm::vec2(dx, dy));
        EXPECT_NEAR(moved / asked, 1.0f, 0.1f) << dx << ", " << dy;
        const Vec3d a = stereographic(rotatedFrame(home, r), s.q()), b = stereographic(rotatedFrame(home, r), Quatd(-s.q()));
        EXPECT_NEAR(glm::length(a) * glm::length(b), 1.0, 1e-9);
    }
}

// The arcball's disc is the drawn sphere's, whatever the layout (panels or not, a strip or not):
// the unit sphere's silhouette projected with the frame's own camera, within 1 px.
TEST(Arcball, TheDiscIsTheDrawnSphere) {
    for (bool ui : {true, false})
        for (int strip : {0, 1, 5}) {
            SceneState s;
            s.showUi = ui;
            s.strip = strip;
            s.methods = {Method::Slerp, Method::Nlerp};
            const ObjectDisc d = objectDisc(s, 1600, 900);
            const CameraMatrices m = sceneCamera(s, 1600, 900);
            const glm::vec3 c = projectToPixel(m, glm::vec3(0.0f));
            EXPECT_NEAR(d.centerPx.x, c.x, 1.0f);
            EXPECT_NEAR(d.centerPx.y, c.y, 1.0f);
            // The silhouette's radius in pixels: the projected points of the sphere's rim seen from
            // the eye (at angle asin(1 / distance) off the view axis).
            const glm::vec3 eye = m.eye, back = glm::normalize(eye);
            const glm::vec3 right = glm::normalize(glm::cross(glm::vec3(0, 0, 1), back));
            const float dist = glm::length(eye);
            const glm::vec3 rim = back * (1.0f / dist) + right * std::sqrt(1.0f - 1.0f / (dist * dist));
            EXPECT_NEAR(d.radiusPx, std::abs(projectToPixel(m, rim).x - c.x), 0.05f * d.radiusPx + 1.0f)
                << "ui " << ui << " strip " << strip;
        }
}

// The toast: over the scene's room, top centre, where the eyes are when S is pressed; with the
// panels hidden too; never in the frame a screenshot is taken of; gone after kToastSeconds.
TEST_F(PanelsTest, TheToastShowsOverTheScene) {
    showToast(ui, "screenshot saved: /home/teacher/Pictures/slerpviz/slerpviz-20261214-162049.png",
              false);
    frame();
    const FrameLayout lay = frameLayout(scene, 1600, 900);
    const PanelsRect t = rect("toast");
    EXPECT_GE(t.x0, lay.scene.x0);
    EXPECT_LE(t.x1, lay.scene.x1);
    EXPECT_GE(t.y0, lay.scene.y0);
    EXPECT_LT(t.y1, lay.scene.y0 + 0.25f * lay.scene.height()) << "not at the top of the scene";
    EXPECT_NEAR(0.5f * (t.x0 + t.x1), 0.5f * (lay.scene.x0 + lay.scene.x1), 2.0f);
    scene.showUi = false;
    ui.widgetRects.clear();
    frame();
    EXPECT_TRUE(ui.widgetRects.count("toast")) << "hidden with the panels";
    scene.showUi = true;
    ui.widgetRects.clear();
    ui.pendingKeys.push_back({kKeyS, false, 0});
    frame();
    EXPECT_TRUE(ui.requestScreenshot);
    EXPECT_FALSE(ui.widgetRects.count("toast")) << "drawn into the screenshot";
    ui.requestScreenshot = false;
    frame(int(kToastSeconds * 60.0f) - 8); // 1/60 s a frame; 3 frames drawn so far
    EXPECT_TRUE(ui.widgetRects.count("toast"));
    frame(8);
    ui.widgetRects.clear();
    frame();
    EXPECT_FALSE(ui.widgetRects.count("toast")) << "still there after " << kToastSeconds << " s";
}

} // namespace
} // namespace slerpviz
