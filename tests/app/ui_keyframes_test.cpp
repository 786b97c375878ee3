// The keyframe list, the sequence controls, the timeline and the CSV export, driven headlessly as
// a user would (clicks on widgetRects, typed text), with assertions on SceneState; the CSV against
// SQUAD and piecewise SLERP computed here from Shoemake's formula and the closed form, and against
// `slerpviz sample --scene` byte for byte. Label "ui": no display, no GL.
#include "core/quat_functions.hpp"
#include "scene/csv_export.hpp"
#include "scene/keyframe_edit.hpp"
#include "scene/scene_io.hpp"

#include "panels_fixture.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace slerpviz {
namespace {

const std::string kLesson = std::string(SLERPVIZ_SOURCE_DIR) + "/assets/lessons/squad_sequence.json";

std::string slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

std::vector<std::vector<std::string>> csvRows(const std::string& text) {
    std::vector<std::vector<std::string>> rows;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) {
        std::vector<std::string> f;
        std::istringstream l(line);
        for (std::string x; std::getline(l, x, ',');) f.push_back(x);
        rows.push_back(f);
    }
    return rows;
}

// SLERP by the sine formula, as given (no flip): written here, not taken from the core.
Quatd slerpByHand(const Quatd& a, const Quatd& b, double h) {
    const double c = std::clamp(a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z, -1.0, 1.0);
    const double om = std::acos(c);
    if (om < 1e-9) return a;
    const double wa = std::sin((1 - h) * om) / std::sin(om), wb = std::sin(h * om) / std::sin(om);
    return Quatd(wa * a.w + wb * b.w, wa * a.x + wb * b.x, wa * a.y + wb * b.y, wa * a.z + wb * b.z);
}

// Shoemake's SQUAD through keys (already sign-aligned) at time t, from the core's exp and log.
Quatd squadByHand(const std::vector<Keyframe>& k, double t) {
    size_t i = 0;
    while (i + 2 < k.size() && t >= k[i + 1].time) ++i;
    const double h = (t - k[i].time) / (k[i + 1].time - k[i].time);
    auto control = [&](size_t j) {
        const Quatd& prev = j > 0 ? k[j - 1].q : k[j].q;
        const Quatd& next = j + 1 < k.size() ? k[j + 1].q : k[j].q;
        const Quatd inv = glm::conjugate(k[j].q);
        return k[j].q * quatExp((quatLog(inv * next) + quatLog(inv * prev)) * -0.25);
    };
    return slerpByHand(slerpByHand(k[i].q, k[i + 1].q, h), slerpByHand(control(i), control(i + 1), h),
                       2 * h * (1 - h));
}

// The panels on a taller display, so that every section of a sequence is on screen at once.
class KeyframesTest : public PanelsTest {
protected:
    void SetUp() override {
        PanelsTest::SetUp();
        ImGui::GetIO().DisplaySize = ImVec2(1600, 1380);
        frame();
    }
    // A folder of this process's own, empty: "save" asks before it replaces a file that is not
    // the scene's own, so a file left by an earlier run (or the other build's tests) must not be.
    static std::filesystem::path freshDir() {
        const std::filesystem::path d = std::filesystem::temp_directory_path() /
                                        ("slerpviz_ui_keyframes_" + std::to_string(::getpid()));
        std::filesystem::remove_all(d);
        std::filesystem::create_directories(d);
        return d;
    }
    void loadLesson() {
        SceneLoad l = loadSceneFile(kLesson);
        ASSERT_TRUE(l.ok) << l.error;
        scene = l.state;
        frame(2);
    }
    std::vector<double> times() const {
        std::vector<double> t;
        for (const Keyframe& k : scene.sequence.keys) t.push_back(k.time);
        return t;
    }
    // Click into a key's time field, type, then click on the empty 3D view to leave the field.
    void typeTime(int key1, const char* text) {
        clickWidget("key time " + std::to_string(key1));
        typeText(text);
        click(900.0f, 700.0f);
    }
    void expectValid() { EXPECT_EQ(validateSequence(scene.sequence), "") << "sequence left invalid"; }
};

TEST_F(KeyframesTest, AddFromTwoKeysInsertsTheShownOrientationAtH) {
    scene.h = 0.35;
    const Quatd shown = safeNormalize(orientationAt(scene, scene.methods.front(), 0.35)).value();
    clickWidget("add key");
    ASSERT_EQ(scene.sequence.keys.size(), 3u);
    EXPECT_EQ(times(), (std::vector<double>{0.0, 0.35, 1.0}));
    EXPECT_LT(diffNorm(scene.sequence.keys[1].q, shown), 1e-12);
    EXPECT_EQ(scene.selectedKey, 1);
    expectValid();
    frame();
    EXPECT_TRUE(ui.widgetRects.count("key row 3")) << "the list shows the new key";
    // At an existing key's time the new key goes halfway to the next one.
    scene.h = 0.35;
    clickWidget("add key");
    EXPECT_EQ(times(), (std::vector<double>{0.0, 0.35, 0.675, 1.0}));
    expectValid();
}

TEST_F(KeyframesTest, DeleteKeepsTwoKeysAndRetimesThemToPAndQ) {
    loadLesson();
    const Quatd last = scene.sequence.keys[3].q;
    clickWidget("key row 2");
    EXPECT_EQ(scene.selectedKey, 1);
    EXPECT_DOUBLE_EQ(scene.h, 1.0); // selecting a key shows it
    clickWidget("delete key");
    EXPECT_EQ(times(), (std::vector<double>{0.0, 2.0, 3.0}));
    expectValid();
    clickWidget("key row 1"); // selects key 1 and shows it: h = 0
    scene.h = 2.5; // then h moves on, halfway between the keys that will be left
    clickWidget("delete key");
    // Two keys left: p and q at times 0 and 1, h where it was relative to them (2.5 of 2..3).
    ASSERT_EQ(scene.sequence.keys.size(), 2u);
    EXPECT_EQ(times(), (std::vector<double>{0.0, 1.0}));
    EXPECT_DOUBLE_EQ(scene.h, 0.5);
    EXPECT_LT(diffNorm(scene.q(), last), 1e-15);
    EXPECT_FALSE(deleteKey(scene, 0).ok); // the rule: never fewer than 2
    EXPECT_EQ(scene.sequence.keys.size(), 2u);
}

TEST_F(KeyframesTest, DuplicatePutsACopyHalfwayToTheNextKey) {
    loadLesson();
    const Quatd k4 = scene.sequence.keys[3].q;
    clickWidget("key row 4");
    clickWidget("duplicate key");
    EXPECT_EQ(times(), (std::vector<double>{0, 1, 2, 3, 3.5})); // after the last: half its span
    EXPECT_LT(diffNorm(scene.sequence.keys[4].q, k4), 1e-15);
    EXPECT_EQ(scene.selectedKey, 4);
    clickWidget("key row 1");
    clickWidget("duplicate key");
    EXPECT_EQ(times(), (std::vector<double>{0, 0.5, 1, 2, 3, 3.5}));
    EXPECT_LT(diffNorm(scene.sequence.keys[1].q, scene.sequence.keys[0].q), 1e-15);
    expectValid();
}

TEST_F(KeyframesTest, UpAndDownSwapRotationsAndKeepTheTimes) {
    loadLesson();
    const Sequence before = scene.sequence;
    clickWidget("key row 2");
    clickWidget("key down");
    EXPECT_EQ(times(), (std::vector<double>{0, 1, 2, 3}));
    EXPECT_LT(diffNorm(scene.sequence.keys[1].q, before.keys[2].q), 1e-15);
    EXPECT_LT(diffNorm(scene.sequence.keys[2].q, before.keys[1].q), 1e-15);
    EXPECT_EQ(scene.selectedKey, 2); // the selection follows the key
    clickWidget("key up");
    clickWidget("key up");
    EXPECT_EQ(scene.selectedKey, 0);
    EXPECT_LT(diffNorm(scene.sequence.keys[0].q, before.keys[1].q), 1e-15);
    clickWidget("key up"); // disabled on the first key: nothing happens
    EXPECT_EQ(scene.selectedKey, 0);
    EXPECT_LT(diffNorm(scene.sequence.keys[0].q, before.keys[1].q), 1e-15);
    expectValid();
}

TEST_F(KeyframesTest, TimeFieldAppliesValidTimesAndRefusesUnsortedOnes) {
    loadLesson();
    typeTime(2, "1.5");
    EXPECT_EQ(times(), (std::vector<double>{0, 1.5, 2, 3}));
    EXPECT_FALSE(ui.keyframeMessageIsError) << ui.keyframeMessage;
    // Past the next key: refused with a message, nothing changed.
    typeTime(2, "2.5");
    EXPECT_EQ(times(), (std::vector<double>{0, 1.5, 2, 3}));
    EXPECT_TRUE(ui.keyframeMessageIsError);
    EXPECT_NE(ui.keyframeMessage.find("refused"), std::string::npos) << ui.keyframeMessage;
    // Equal to the previous key's time: refused too (strictly increasing).
    typeTime(3, "1.5");
    EXPECT_EQ(times(), (std::vector<double>{0, 1.5, 2, 3}));
    EXPECT_TRUE(ui.keyframeMessageIsError);
    // The ends move freely outwards.
    typeTime(1, "-1");
    typeTime(4, "4");
    EXPECT_EQ(times(), (std::vector<double>{-1, 1.5, 2, 4}));
    expectValid();
    // The rule by itself: a non-finite time is refused, and so is one the scene file would
    // refuse (beyond 1e6 s): whatever the editor accepts saves and loads again.
    EXPECT_FALSE(setKeyTime(scene, 1, std::nan("")).ok);
    const KeyEdit far = setKeyTime(scene, 3, 2e6);
    EXPECT_FALSE(far.ok);
    EXPECT_NE(far.message.find("must be in [-1e6, 1e6]"), std::string::npos) << far.message;
    EXPECT_TRUE(parseScene(sceneToJson(scene)).ok) << parseScene(sceneToJson(scene)).error;
}

TEST_F(KeyframesTest, SelectedKeyIsEditedWithTheKeyEditors) {
    loadLesson();
    clickWidget("key row 3");
    ui.editMode = KeyEditMode::Raw;
    frame();
    const PanelsRect r = rect("key raw");
    click(r.x0 + 6, 0.5f * (r.y0 + r.y1)); // the w field
    typeText("0");
    frame();
    // (0, sin 45, 0, 0) normalised: 180 degrees about x; the other keys unchanged.
    EXPECT_LT(diffNorm(scene.sequence.keys[2].q, Quatd(0, 1, 0, 0)), 1e-12);
    EXPECT_NEAR(rotationAngleBetween(scene.sequence.keys[1].q, fromAxisAngleDeg({0, 0, 1}, 90)), 0, 1e-12);
}

TEST_F(KeyframesTest, TimelineClickOnAMarkerSelectsTheKeyAndScrubs) {
    loadLesson();
    const PanelsRect r = rect("timeline");
    const float pad = ImGui::GetFontSize() * 0.6f;
    const float x0 = r.x0 + pad, x1 = r.x1 - pad, y = 0.5f * (r.y0 + r.y1);
    click(x0 + (x1 - x0) * 2.0f / 3.0f, y); // key 3 at t = 2 of [0, 3]
    EXPECT_EQ(scene.selectedKey, 2);
    EXPECT_NEAR(scene.h, 2.0, 1e-12);
    click(x0 + (x1 - x0) * 0.25f, y); // between keys: scrub to t = 0.75
    EXPECT_NEAR(scene.h, 0.75, 0.01);
    EXPECT_EQ(scene.selectedKey, 2);
}

TEST_F(KeyframesTest, SequenceKindAndSignAlignAreSetByTheirControls) {
    loadLesson();
    ASSERT_EQ(scene.sequenceKind, SequenceMethod::Squad);
    clickWidget("sequence piecewise");
    EXPECT_EQ(scene.sequenceKind, SequenceMethod::Piecewise);
    clickWidget("sequence squad");
    EXPECT_EQ(scene.sequenceKind, SequenceMethod::Squad);
    clickWidget("sign align");
    EXPECT_FALSE(scene.signAlign);
}

TEST_F(KeyframesTest, EditedSequenceRoundTripsThroughTheSceneFile) {
    loadLesson();
    clickWidget("key row 2");
    clickWidget("duplicate key");
    typeTime(3, "1.25");
    clickWidget("sequence piecewise");
    clickWidget("sign align");
    scene.sequence.keys[1].q = -scene.sequence.keys[1].q; // a key with dot < 0: kept as given
    const SceneLoad back = parseScene(sceneToJson(scene));
    ASSERT_TRUE(back.ok) << back.error;
    ASSERT_EQ(back.state.sequence.keys.size(), 5u);
    for (size_t i = 0; i < 5; ++i) {
        EXPECT_EQ(back.state.sequence.keys[i].time, scene.sequence.keys[i].time) << i;
        EXPECT_EQ(diffNorm(back.state.sequence.keys[i].q, scene.sequence.keys[i].q), 0.0) << i;
    }
    EXPECT_EQ(back.state.sequenceKind, SequenceMethod::Piecewise);
    EXPECT_FALSE(back.state.signAlign);
}

TEST_F(KeyframesTest, ExportedCsvIsSquadByShoemakesFormulaAndTheSampleCommandsBytes) {
    const std::filesystem::path dir = freshDir();
    loadLesson();
    ui.csvPath = (dir / "squad.csv").string();
    ui.scenePath = (dir / "squad.json").string();
    clickWidget("header file");
    clickWidget("export csv");
    ASSERT_FALSE(ui.statusIsError) << ui.status;
    const std::string csv = slurp(ui.csvPath);
    const auto rows = csvRows(csv);
    ASSERT_EQ(rows.size(), 102u); // header + 101 rows of the one SQUAD curve
    EXPECT_EQ(rows[0][0], "time");
    const std::vector<Keyframe> keys = alignedKeys(scene.sequence, true);
    for (int i : {0, 10, 33, 50, 67, 90, 100}) {
        const auto& f = rows[size_t(i) + 1];
        ASSERT_EQ(f.size(), 8u);
        EXPECT_EQ(f[1], "squad");
        const double t = std::stod(f[0]);
        EXPECT_NEAR(t, 0.03 * i, 1e-12);
        const Quatd want = squadByHand(keys, t);
        const Quatd got(std::stod(f[2]), std::stod(f[3]), std::stod(f[4]), std::stod(f[5]));
        EXPECT_LT(diffNorm(got, want), 1e-10) << "t = " << t;
    }
    // Byte for byte what the sample command writes for the saved scene.
    clickWidget("save");
    ASSERT_FALSE(ui.statusIsError) << ui.status;
    const std::string out = (dir / "cli.csv").string();
    const std::string cmd = std::string("'") + SLERPVIZ_EXE + "' sample --scene '" + ui.scenePath +
                            "' --steps 100 --out '" + out + "'";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
    EXPECT_EQ(slurp(out), csv);
}

// Keys edited in the window are unit to an ulp or two (here: turned by products, as the arcball
// does); the export must still be byte for byte `sample` of the saved scene, which reads the
// file's 17 digits back normalised (it differed in ~77 of 101 omegas by up to 6e-10), and saving
// twice must write one file.
TEST_F(KeyframesTest, ExportAfterEditingKeysIsTheSavedScenesSampleAndSavingTwiceOneFile) {
    const std::filesystem::path dir = freshDir();
    loadLesson();
    for (Keyframe& k : scene.sequence.keys)
        for (int i = 0; i < 7; ++i) k.q = k.q * fromAxisAngleDeg({0.3, 1.0, 0.2}, 13.7);
    const SceneLoad back = parseScene(sceneToJson(scene));
    ASSERT_TRUE(back.ok) << back.error;
    int changed = 0;
    for (size_t i = 0; i < scene.sequence.keys.size(); ++i)
        changed += back.state.sequence.keys[i].q != scene.sequence.keys[i].q;
    ASSERT_GT(changed, 0) << "no key off unit: the test would show nothing";
    frame(2);
    ui.csvPath = (dir / "edited.csv").string();
    ui.scenePath = (dir / "edited.json").string();
    clickWidget("header file");
    clickWidget("save");
    ASSERT_FALSE(ui.statusIsError) << ui.status;
    const std::string first = slurp(ui.scenePath);
    clickWidget("save");
    EXPECT_EQ(slurp(ui.scenePath), first);
    clickWidget("export csv");
    ASSERT_FALSE(ui.statusIsError) << ui.status;
    const std::string out = (dir / "cli.csv").string();
    const std::string cmd = std::string("'") + SLERPVIZ_EXE + "' sample --scene '" + ui.scenePath +
                            "' --steps 100 --out '" + out + "'";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
    EXPECT_EQ(slurp(out), slurp(ui.csvPath));
}

// A SQUAD sequence is one curve whatever the methods listed: the CSV holds it once (a CSV that
// wrote it once a method passed the test above, whose lesson lists one method).
TEST_F(KeyframesTest, ASquadCsvHoldsTheCurveOnceWhateverTheMethods) {
    loadLesson();
    ASSERT_EQ(scene.sequenceKind, SequenceMethod::Squad);
    const std::string one = sceneCsv(scene, 20);
    scene.methods = {Method::Slerp, Method::Nlerp, Method::Lerp};
    const std::string three = sceneCsv(scene, 20);
    EXPECT_EQ(three, one);
    EXPECT_EQ(csvRows(three).size(), 22u); // header + 21 samples
}

TEST_F(KeyframesTest, ExportedPiecewiseSlerpJumpsInOmegaAtTheKeys) {
    const std::filesystem::path dir = freshDir();
    loadLesson();
    clickWidget("sequence piecewise");
    ui.csvPath = (dir / "piecewise.csv").string();
    ui.csvSteps = 6; // samples at t = 0, 0.5, ..., 3: the keys and the segments' middles
    clickWidget("header file");
    clickWidget("export csv");
    const auto rows = csvRows(slurp(ui.csvPath));
    ASSERT_EQ(rows.size(), 8u);
    const auto& k = scene.sequence.keys;
    // Closed form: inside segment i, SLERP turns at angle(q_i, q_i+1) / (t_i+1 - t_i) rad/s, and
    // the orientation at the middle is the half-way slerp. Omega is one-sided: at key i it is the
    // next segment's (the last key: the previous one's), so the jump is in the data.
    auto segAngle = [&](size_t i) {
        const double d = std::abs(k[i].q.w * k[i + 1].q.w + k[i].q.x * k[i + 1].q.x +
                                  k[i].q.y * k[i + 1].q.y + k[i].q.z * k[i + 1].q.z);
        return 2.0 * std::acos(std::min(d, 1.0));
    };
    for (size_t r = 0; r < 7; ++r) {
        const auto& f = rows[r + 1];
        EXPECT_EQ(f[1], "slerp");
        const size_t seg = std::min<size_t>(r / 2, 2);
        EXPECT_NEAR(std::stod(f[7]), segAngle(seg), 1e-5) << "row " << r; // 1e-6 s differences
        if (r % 2 == 1) {
            const Quatd got(std::stod(f[2]), std::stod(f[3]), std::stod(f[4]), std::stod(f[5]));
            EXPECT_LT(diffNorm(got, slerpByHand(k[seg].q, k[seg + 1].q, 0.5)), 1e-10) << r;
        }
    }
    // The jump at key 2 (t = 1): 90 deg/s before, 120 deg/s after.
    EXPECT_NEAR(segAngle(0) * 180 / M_PI, 90.0, 1e-9);
    EXPECT_NEAR(segAngle(1) * 180 / M_PI, 120.0, 1e-9);
}

TEST_F(KeyframesTest, ExportToAMissingFolderIsAnError) {
    loadLesson();
    ui.csvPath = "/nonexistent-dir/x.csv";
    clickWidget("header file");
    clickWidget("export csv");
    EXPECT_TRUE(ui.statusIsError);
    EXPECT_NE(ui.status.find("CSV export failed"), std::string::npos) << ui.status;
}

TEST(SequencePlayback, LoopPingPongAndOnceRunOverTheWholeSequence) {
    SceneLoad l = loadSceneFile(kLesson);
    ASSERT_TRUE(l.ok) << l.error;
    SceneState s = l.state; // keys at 0..3 s, duration 3 s: 1 s of sequence per second
    UiState ui;
    s.playing = true;
    s.playMode = PlayMode::Loop;
    s.h = 2.9;
    advancePlayback(s, ui, 0.2);
    EXPECT_NEAR(s.h, 0.1, 1e-12);
    s.playMode = PlayMode::PingPong;
    s.h = 2.9;
    advancePlayback(s, ui, 0.2);
    EXPECT_NEAR(s.h, 2.9, 1e-12);
    EXPECT_EQ(ui.playDirection, -1.0);
    s.h = 0.1;
    advancePlayback(s, ui, 0.3);
    EXPECT_NEAR(s.h, 0.2, 1e-12);
    EXPECT_EQ(ui.playDirection, 1.0);
    s.playMode = PlayMode::Once;
    s.durationSec = 6.0; // the whole sequence in 6 s: half speed
    s.h = 2.5;
    advancePlayback(s, ui, 0.5);
    EXPECT_NEAR(s.h, 2.75, 1e-12);
    advancePlayback(s, ui, 1.0);
    EXPECT_DOUBLE_EQ(s.h, 3.0);
    EXPECT_FALSE(s.playing);
}

} // namespace
} // namespace slerpviz
