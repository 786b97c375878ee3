// The lesson deck: loading (inline and file scenes, paths against the deck's folder), one clear
// message per bad deck naming the step and the field, the clicker's moves over stages and steps,
// what is shown at each cursor, and the shipped lecture deck: in the lecture's order, and saying
// only what the core computes.
#include "test_support.hpp"

#include "core/measures.hpp"
#include "core/sequence.hpp"
#include "scene/deck.hpp"
#include "scene/scene_io.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <stdexcept>
#include <unistd.h>

namespace slerpviz::test {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

const std::string kLessons = std::string(SLERPVIZ_SOURCE_DIR) + "/assets/lessons";

// A fresh folder under the test temporary directory, removed with everything in it.
struct DeckFolder {
    fs::path path;
    DeckFolder() {
        path = fs::path(::testing::TempDir()) /
               ("slerpviz-deck-" + std::to_string(getpid()) + "-" + std::to_string(counter()++));
        fs::remove_all(path);
        fs::create_directories(path);
    }
    ~DeckFolder() { fs::remove_all(path); }
    std::string write(const std::string& name, const std::string& text) const {
        const fs::path f = path / name;
        fs::create_directories(f.parent_path());
        std::ofstream(f, std::ios::binary) << text;
        return f.string();
    }
    static int& counter() {
        static int n = 0;
        return n;
    }
};

json sceneDoc(double angleDeg) {
    return {{"format", "slerpviz-scene"},
            {"version", 1},
            {"keys",
             {{{"time", 0}, {"quat", {1, 0, 0, 0}}},
              {{"time", 1}, {"axis", {0, 0, 1}}, {"angle_deg", angleDeg}}}},
            {"methods", {"slerp"}}};
}

// Three steps: an inline scene with two stages, a scene file with none, an inline one with one.
json threeSteps() {
    json d = {{"format", "slerpviz-deck"}, {"version", 1}, {"title", "test deck"}};
    d["steps"] = json::array();
    d["steps"].push_back({{"title", "first"},
                          {"section", "A"},
                          {"caption", "look\nclosely"},
                          {"scene", sceneDoc(90)},
                          {"show", {"object"}},
                          {"reveal",
                           {{{"show", {"graph", "sphere"}}, {"caption", "now the graph"}},
                            {{"methods", {"form5", "slerp", "lerp"}},
                             {"tab", "equivalence"},
                             {"play", {{"playing", true}, {"mode", "loop"}}}}}}});
    d["steps"].push_back({{"title", "second"}, {"section", "B"}, {"scene", "scenes/s.json"}});
    d["steps"].push_back({{"title", "third"},
                          {"scene", sceneDoc(30)},
                          {"tab", "homework"},
                          {"reveal", {{{"homework_answer", true}}}}});
    return d;
}

// A deck written into a folder with the scene file its second step names.
struct WrittenDeck {
    DeckFolder dir;
    std::string path;
    explicit WrittenDeck(const json& deck, const std::string& name = "deck.json") {
        dir.write("scenes/s.json", sceneDoc(60).dump());
        path = dir.write(name, deck.dump(2));
    }
};

Deck loadedThreeSteps() {
    static WrittenDeck w(threeSteps());
    const DeckLoad l = loadDeckFile(w.path);
    EXPECT_TRUE(l.ok) << l.error;
    return l.deck;
}

double angleAboutZDeg(const Quatd& q) {
    return toAxisAngle(q).angleRad * 180.0 / M_PI;
}

TEST(Deck, LoadsInlineAndFileScenesWithPathsFromTheDecksFolder) {
    WrittenDeck w(threeSteps(), "sub/deck.json"); // the scene's path is relative to sub/
    w.dir.write("sub/scenes/s.json", sceneDoc(45).dump());
    const DeckLoad l = loadDeckFile(w.path);
    ASSERT_TRUE(l.ok) << l.error;
    EXPECT_EQ(l.exitCode, 0);
    const Deck& d = l.deck;
    EXPECT_EQ(d.title, "test deck");
    ASSERT_EQ(d.steps.size(), 3u);
    EXPECT_EQ(d.steps[0].title, "first");
    EXPECT_EQ(d.steps[0].section, "A");
    EXPECT_EQ(d.steps[0].caption, "look\nclosely");
    EXPECT_TRUE(d.steps[0].scenePath.empty());
    EXPECT_NEAR(angleAboutZDeg(d.steps[0].scene.q()), 90.0, 1e-9);
    EXPECT_EQ(d.steps[0].stageCount(), 3);
    // The file scene: sub/scenes/s.json (45 deg), not scenes/s.json beside the folder (60 deg).
    EXPECT_EQ(d.steps[1].scenePath, (w.dir.path / "sub/scenes/s.json").string());
    EXPECT_NEAR(angleAboutZDeg(d.steps[1].scene.q()), 45.0, 1e-9);
    EXPECT_EQ(d.steps[1].stageCount(), 1);
    EXPECT_NEAR(angleAboutZDeg(d.steps[2].scene.q()), 30.0, 1e-9);

    // parseDeck resolves against the folder it is given.
    const DeckLoad p = parseDeck(threeSteps().dump(), w.dir.path.string());
    ASSERT_TRUE(p.ok) << p.error;
    EXPECT_NEAR(angleAboutZDeg(p.deck.steps[1].scene.q()), 60.0, 1e-9);
}

TEST(Deck, ShowAndPlayDefaultToTheScenesOwn) {
    json d = threeSteps();
    json s = sceneDoc(90);
    s["play"] = {{"playing", true}, {"mode", "once"}, {"speed", 2}};
    d["steps"][2]["scene"] = s;
    d["steps"][2]["play"] = {{"mode", "loop"}}; // the step changes the mode only
    WrittenDeck w(d);
    const DeckLoad l = loadDeckFile(w.path);
    ASSERT_TRUE(l.ok) << l.error;
    EXPECT_EQ(l.deck.steps[1].scene.views, ViewSet{}); // no "show": the scene's (all on)
    EXPECT_EQ(l.deck.steps[0].scene.views, (ViewSet{true, false, false, false, false}));
    const SceneState& st = l.deck.steps[2].scene;
    EXPECT_TRUE(st.playing);
    EXPECT_EQ(st.playMode, PlayMode::Loop);
    EXPECT_EQ(st.playSpeed, 2.0);
}

// Each bad deck: its exit code, and the message's pieces (the step's number and title, the field).
struct BadDeck {
    std::string name;
    std::function<void(json&)> edit;
    int exitCode;
    std::vector<std::string> pieces;
};

TEST(Deck, EachBadDeckGetsItsOwnMessage) {
    const std::vector<BadDeck> cases = {
        {"no steps",
         [](json& d) { d["steps"] = json::array(); },
         65,
         {"deck.json: steps: a deck needs at least one step"}},
        {"steps missing", [](json& d) { d.erase("steps"); }, 65, {"deck.json: steps: missing"}},
        {"wrong format",
         [](json& d) { d["format"] = "slerpviz-scene"; },
         65,
         {"deck.json: format: expected \"slerpviz-deck\", got \"slerpviz-scene\""}},
        {"version 2",
         [](json& d) { d["version"] = 2; },
         65,
         {"version: unsupported version 2 (this build reads 1)"}},
        {"unknown deck field",
         [](json& d) { d["slides"] = 1; },
         65,
         {"deck.json: slides: unknown field"}},
        {"unknown view",
         [](json& d) { d["steps"][0]["reveal"][0]["show"] = {"grahp"}; },
         65,
         {"deck.json: step 1 (\"first\"): reveal[0].show: unknown view \"grahp\" (scene, object, "
          "sphere, s3, graph, components, controls, readouts)"}},
        {"unknown step view",
         [](json& d) {
             d["steps"][2]["show"] = {"sphere", "panel"};
         },
         65,
         {"step 3 (\"third\"): show: unknown view \"panel\""}},
        {"unknown reveal name",
         [](json& d) {
             d["steps"][2]["reveal"][0] = {{"answer", true}};
         },
         65,
         {"step 3 (\"third\"): reveal[0].answer: unknown reveal field (show, methods, tab, "
          "homework_answer, caption, play, numbers)"}},
        {"empty stage",
         [](json& d) { d["steps"][2]["reveal"][0] = json::object(); },
         65,
         {"step 3 (\"third\"): reveal[0]: an empty stage reveals nothing"}},
        {"unknown method",
         [](json& d) { d["steps"][0]["reveal"][1]["methods"][1] = "slurp"; },
         65,
         {"step 1 (\"first\"): reveal[1].methods[1]: unknown method \"slurp\""}},
        {"unknown tab",
         [](json& d) { d["steps"][1]["tab"] = "answers"; },
         65,
         {"step 2 (\"second\"): tab: expected \"live\", \"equivalence\" or \"homework\", got "
          "\"answers\""}},
        {"bad play mode",
         [](json& d) { d["steps"][0]["reveal"][1]["play"]["mode"] = "bounce"; },
         65,
         {"step 1 (\"first\"): reveal[1].play.mode: expected \"once\", \"loop\" or \"pingpong\""}},
        {"three-line caption",
         [](json& d) { d["steps"][1]["caption"] = "one\ntwo\nthree"; },
         65,
         {"step 2 (\"second\"): caption: at most 2 lines, got 3"}},
        {"three-line stage caption",
         [](json& d) { d["steps"][0]["reveal"][0]["caption"] = "a\nb\nc"; },
         65,
         {"step 1 (\"first\"): reveal[0].caption: at most 2 lines, got 3"}},
        {"two-line title",
         [](json& d) { d["steps"][1]["title"] = "a\nb"; },
         65,
         {"step 2: title: must be one line"}},
        {"no title", [](json& d) { d["steps"][2].erase("title"); }, 65, {"step 3: title: missing"}},
        {"no scene",
         [](json& d) { d["steps"][1].erase("scene"); },
         65,
         {"step 2 (\"second\"): scene: missing"}},
        {"scene a number",
         [](json& d) { d["steps"][1]["scene"] = 3; },
         65,
         {"step 2 (\"second\"): scene: expected a scene object or a scene file's path, got "
          "number"}},
        {"bad inline scene",
         [](json& d) {
             d["steps"][2]["scene"]["keys"][1]["quat"] = {0, 0, 0, 0};
         },
         65,
         {"step 3 (\"third\"): scene.keys[1]: give exactly one of"}},
        {"zero inline quaternion",
         [](json& d) {
             d["steps"][0]["scene"]["keys"][0]["quat"] = {0, 0, 0, 0};
         },
         65,
         {"step 1 (\"first\"): scene.keys[0].quat: zero-length quaternion"}},
        {"missing scene file",
         [](json& d) { d["steps"][1]["scene"] = "scenes/none.json"; },
         66,
         {"step 2 (\"second\"): scene: ", "scenes/none.json: cannot open"}},
        {"scene file is this deck",
         [](json& d) { d["steps"][1]["scene"] = "deck.json"; },
         65,
         {"step 2 (\"second\"): scene: \"deck.json\" is this deck itself, not a scene"}},
        {"scene file is another deck",
         [](json& d) { d["steps"][1]["scene"] = "other.json"; },
         65,
         {"step 2 (\"second\"): scene: \"other.json\" is a lesson deck, not a scene (decks do not "
          "nest)"}},
        {"unknown step field",
         [](json& d) { d["steps"][1]["methods"] = {"slerp"}; },
         65,
         {"step 2 (\"second\"): methods: unknown field"}},
        {"step not an object",
         [](json& d) { d["steps"][1] = 7; },
         65,
         {"step 2: expected an object, got number"}},
    };
    for (const BadDeck& c : cases) {
        SCOPED_TRACE(c.name);
        json d = threeSteps();
        c.edit(d);
        WrittenDeck w(d);
        w.dir.write("other.json", threeSteps().dump());
        const DeckLoad l = loadDeckFile(w.path);
        EXPECT_FALSE(l.ok);
        EXPECT_EQ(l.exitCode, c.exitCode) << l.error;
        for (const std::string& piece : c.pieces)
            EXPECT_NE(l.error.find(piece), std::string::npos) << l.error;
        EXPECT_EQ(l.error.find('\n'), std::string::npos) << l.error; // one line
    }
}

TEST(Deck, FileErrorsAndBrokenJson) {
    DeckFolder dir;
    DeckLoad l = loadDeckFile((dir.path / "none.json").string());
    EXPECT_EQ(l.exitCode, 66);
    EXPECT_NE(l.error.find("none.json: cannot open"), std::string::npos) << l.error;
    l = loadDeckFile(
        dir.write("broken.json", "{\"format\": \"slerpviz-deck\",\n \"version\": 1,,}"));
    EXPECT_EQ(l.exitCode, 65);
    EXPECT_NE(l.error.find("broken.json: invalid JSON: parse error at line 2"), std::string::npos)
        << l.error;
    l = parseDeck(R"({"format": "slerpviz-deck", "version": 1, "version": 1, "steps": []})", "");
    EXPECT_NE(l.error.find("version: duplicate key"), std::string::npos) << l.error;
    // Inside a step, named as the other messages name steps.
    l = parseDeck(
        R"({"format": "slerpviz-deck", "version": 1, "steps": [{"title": "a", "scene": "s.json"},
        {"title": "b", "scene": "s.json", "reveal": [{"caption": "x", "caption": "y"}]}]})",
        "");
    EXPECT_EQ(l.exitCode, 65);
    EXPECT_EQ(l.error, "step 2: reveal[0].caption: duplicate key (given twice)");
    // A scene file with a duplicate key is refused through the scene loader, naming both files.
    WrittenDeck w(threeSteps());
    w.dir.write("scenes/s.json", R"({"format": "slerpviz-scene", "version": 1, "h": 0.1, "h": 0.2,
        "keys": [{"time": 0, "quat": [1,0,0,0]}, {"time": 1, "quat": [0,0,0,1]}]})");
    l = loadDeckFile(w.path);
    EXPECT_EQ(l.exitCode, 65);
    EXPECT_NE(l.error.find("deck.json: step 2 (\"second\"): scene: "), std::string::npos)
        << l.error;
    EXPECT_NE(l.error.find("s.json: h: duplicate key"), std::string::npos) << l.error;
}

TEST(DeckCursor, NextAndBackWalkStagesThenSteps) {
    const Deck d = loadedThreeSteps();
    // Stages: step 1 has 3 (0, 1, 2), step 2 has 1, step 3 has 2.
    const std::vector<DeckCursor> order = {{0, 0}, {0, 1}, {0, 2}, {1, 0}, {2, 0}, {2, 1}};
    EXPECT_EQ(allCursors(d), order);
    DeckCursor c;
    for (size_t i = 1; i < order.size(); ++i) {
        EXPECT_TRUE(next(d, c));
        EXPECT_EQ(c, order[i]) << i;
    }
    EXPECT_FALSE(next(d, c)); // the end: stays
    EXPECT_EQ(c, order.back());
    for (size_t i = order.size() - 1; i-- > 0;) {
        EXPECT_TRUE(back(d, c));
        EXPECT_EQ(c, order[i]) << i; // back into step 1 lands on its last stage
    }
    EXPECT_FALSE(back(d, c)); // the start: stays
    EXPECT_EQ(c, (DeckCursor{0, 0}));
}

// Issue 24: the band's counter says the step's number and how many reveals the step has still
// to come, if any: the presenter sees whether the next click reveals more or goes on.
TEST(DeckCursor, TheCounterShowsTheStepAndTheRevealsLeft) {
    const Deck d = loadedThreeSteps(); // stages: 3, 1, 2
    const std::string dot = " \u00B7 ";
    const std::vector<std::string> want = {"1 / 3" + dot + "2 more", "1 / 3" + dot + "1 more", "1 / 3",
                                           "2 / 3", "3 / 3" + dot + "1 more", "3 / 3"};
    std::vector<std::string> got;
    for (const DeckCursor& c : allCursors(d)) got.push_back(slideText(deckViewAt(d, c)).counter);
    EXPECT_EQ(got, want);
    EXPECT_EQ(deckViewAt(d, {0, 1}).counter, "1 / 3") << "the view's counter (status lines) stays the number";
}

// What a walk's view and deckViewAt's must agree on (SceneState has no ==).
void expectSameView(const DeckView& a, const DeckView& b) {
    EXPECT_EQ(a.cursor, b.cursor);
    EXPECT_EQ(a.counter, b.counter);
    EXPECT_EQ(a.title, b.title);
    EXPECT_EQ(a.caption, b.caption);
    EXPECT_EQ(a.tab, b.tab);
    EXPECT_EQ(a.homeworkAnswer, b.homeworkAnswer);
    EXPECT_EQ(a.stageCount, b.stageCount);
    EXPECT_EQ(a.scene.views, b.scene.views);
    EXPECT_EQ(a.scene.methods, b.scene.methods);
    EXPECT_EQ(a.scene.playing, b.scene.playing);
    EXPECT_EQ(a.scene.sequence.keys.size(), b.scene.sequence.keys.size());
}

TEST(DeckWalk, EachViewIsDeckViewAtItsCursorInOrder) {
    const DeckLoad lecture = loadDeckFile(kLessons + "/lecture.json");
    ASSERT_TRUE(lecture.ok) << lecture.error;
    for (const Deck& d : {loadedThreeSteps(), lecture.deck, Deck{}}) {
        const std::vector<DeckCursor> order = allCursors(d);
        EXPECT_EQ(cursorCount(d), order.size());
        DeckWalk walk(d);
        size_t n = 0;
        for (const DeckView* v = walk.next(); v; v = walk.next(), ++n) {
            ASSERT_LT(n, order.size());
            EXPECT_EQ(v->cursor, order[n]);
            expectSameView(*v, deckViewAt(d, order[n]));
        }
        EXPECT_EQ(n, order.size());
        EXPECT_EQ(walk.next(), nullptr); // stays at the end
    }
}

// 10^5 steps naming one scene file (by two spellings): the file is read once, and a walk over
// every step and stage is linear (a step's stage k made from its stage k - 1). Measured in the
// Release build: ~0.4 s load, the walk ~0.1 s.
TEST(DeckWalk, AHundredThousandStepsNamingOneSceneLoadAndWalk) {
    DeckFolder dir;
    dir.write("s.json", sceneDoc(60).dump());
    constexpr int kSteps = 100000;
    std::string text = R"({"format": "slerpviz-deck", "version": 1, "steps": [)";
    for (int i = 0; i < kSteps; ++i) {
        if (i) text += ',';
        text += R"({"title": "t)" + std::to_string(i) + R"(", "scene": ")" +
                (i % 2 ? "./s.json" : "s.json") + '"';
        if (i % 1000 == 0) text += R"(, "reveal": [{"tab": "equivalence"}, {"show": ["graph"]}])";
        text += '}';
    }
    text += "]}";
    const DeckLoad l = loadDeckFile(dir.write("deck.json", text));
    ASSERT_TRUE(l.ok) << l.error;
    ASSERT_EQ(l.deck.steps.size(), size_t(kSteps));
    EXPECT_EQ(cursorCount(l.deck), size_t(kSteps + 2 * (kSteps / 1000)));
    DeckWalk walk(l.deck);
    size_t n = 0;
    for (const DeckView* v = walk.next(); v; v = walk.next(), ++n)
        if (n % 9973 == 0 || v->cursor.stage > 0) expectSameView(*v, deckViewAt(l.deck, v->cursor));
    EXPECT_EQ(n, cursorCount(l.deck));
}

// Each limit: at it loads, past it is refused (65) naming the step and the field. Steps and
// stages past their limits are refused as the JSON is parsed (the deck is never built); the keys
// of all the steps' scenes together as they are read: 11 steps naming one file of 10^5 keys
// would be 1.1 M keys held (the file is read once; the 11th step is refused).
TEST(Deck, StepsStagesAndKeysWithinTheirLimits) {
    auto deckOf = [](size_t steps, const std::string& step) {
        std::string t = R"({"format": "slerpviz-deck", "version": 1, "steps": [)";
        for (size_t i = 0; i < steps; ++i)
            t += (i ? "," : "") + step;
        return t + "]}";
    };
    const std::string inlineStep = R"({"title": "t", "scene": )" + sceneDoc(30).dump();
    // Counted before the items are read: zeros will do (10^5 steps load in DeckWalk's test).
    DeckLoad l = parseDeck(deckOf(kMaxDeckSteps + 1, "0"), "");
    EXPECT_EQ(l.exitCode, 65);
    EXPECT_EQ(l.error, "steps: more than 100000 steps (the most a deck may have)");

    std::string stages = R"(, "reveal": [)";
    for (size_t i = 0; i < kMaxRevealStages; ++i)
        stages += std::string(i ? "," : "") + R"({"tab": "live"})";
    l = parseDeck(deckOf(2, inlineStep + stages + "]}"), "");
    EXPECT_TRUE(l.ok) << l.error;
    l = parseDeck(deckOf(2, inlineStep + stages + R"(, {"tab": "live"}]})"), "");
    EXPECT_EQ(l.exitCode, 65);
    EXPECT_EQ(l.error, "step 1: reveal: more than 100 reveal stages (the most a step may have)");

    auto sceneOf = [](size_t keys) {
        std::string t = R"({"format": "slerpviz-scene", "version": 1, "keys": [)";
        for (size_t i = 0; i < keys; ++i)
            t += std::string(i ? "," : "") + R"({"time": )" + std::to_string(i) +
                 R"(, "quat": [1,0,0,0]})";
        return t + "]}";
    };
    l = parseDeck(deckOf(1, R"({"title": "t", "scene": {"format": "slerpviz-scene", "keys": )" +
                                json(std::vector<int>(kMaxKeys + 1, 0)).dump() + "}}"),
                  "");
    EXPECT_EQ(l.exitCode, 65);
    EXPECT_EQ(l.error, "step 1: scene.keys: more than 100000 keys (the most a scene may have)");

    DeckFolder dir;
    dir.write("big.json", sceneOf(kMaxKeys));
    const std::string named = R"({"title": "t", "scene": "big.json"})";
    l = loadDeckFile(dir.write("eleven.json", deckOf(kMaxDeckKeys / kMaxKeys + 1, named)));
    EXPECT_EQ(l.exitCode, 65);
    EXPECT_NE(l.error.find("eleven.json: step 11 (\"t\"): scene: the steps' scenes hold more than "
                           "1000000 keys in all (the most a deck may have)"),
              std::string::npos)
        << l.error;
}

// A caption line of kMaxCaptionLineChars characters (code points: é is two bytes) loads; one
// more is refused naming the step, the field and the line; so is a step's empty "show", as a
// scene's empty view.views is (it would be a blank slide).
TEST(Deck, CaptionLinesAreShortAndAStepShowsSomething) {
    auto deckWith = [](const json& stepFields) {
        json step = {{"title", "t"}, {"scene", sceneDoc(30)}};
        step.update(stepFields);
        return json{{"format", "slerpviz-deck"}, {"version", 1}, {"steps", {step}}}.dump();
    };
    std::string e100;
    for (size_t i = 0; i < kMaxCaptionLineChars; ++i)
        e100 += "\xC3\xA9";
    EXPECT_TRUE(parseDeck(deckWith({{"caption", "short\n" + e100}}), "").ok);
    DeckLoad l = parseDeck(deckWith({{"caption", "short\n" + e100 + "x"}}), "");
    EXPECT_EQ(l.exitCode, 65);
    EXPECT_EQ(l.error.rfind("step 1 (\"t\"): caption: line 2 has 101 characters, at most 100", 0),
              0u)
        << l.error;
    l = parseDeck(deckWith({{"reveal", {{{"caption", std::string(5 << 20, 'x')}}}}}), "");
    EXPECT_EQ(l.exitCode, 65);
    EXPECT_NE(l.error.find("reveal[0].caption: line 1 has 5242880 characters"), std::string::npos)
        << l.error.substr(0, 300);
    l = parseDeck(deckWith({{"show", json::array()}}), "");
    EXPECT_EQ(l.exitCode, 65);
    EXPECT_EQ(l.error.rfind("step 1 (\"t\"): show: no view named (expected a list of", 0), 0u)
        << l.error;
}

// A step's model must be readable when the deck is read (66 naming the step, whichever step it
// is: only the opening step's was read, when the window opened at it), not later.
TEST(Deck, AStepsMissingModelIsRefusedAtLoad) {
    DeckFolder dir;
    json scene = sceneDoc(30);
    json deck = {{"format", "slerpviz-deck"}, {"version", 1}, {"steps", json::array()}};
    deck["steps"].push_back({{"title", "one"}, {"scene", scene}});
    scene["model"] = (dir.path / "nope.obj").string();
    deck["steps"].push_back({{"title", "two"}, {"scene", scene}});
    const DeckLoad l = loadDeckFile(dir.write("deck.json", deck.dump()));
    EXPECT_EQ(l.exitCode, 66);
    EXPECT_NE(l.error.find("deck.json: step 2 (\"two\"): model: "), std::string::npos) << l.error;
    EXPECT_NE(l.error.find("nope.obj: cannot open"), std::string::npos) << l.error;
    dir.write("nope.obj", "v 0 0 0\n");
    EXPECT_TRUE(loadDeckFile(dir.write("deck.json", deck.dump())).ok);
}

TEST(DeckCursor, FirstLastAndJumpAreClamped) {
    const Deck d = loadedThreeSteps();
    DeckCursor c;
    EXPECT_FALSE(first(d, c));
    EXPECT_TRUE(last(d, c));
    EXPECT_EQ(c, (DeckCursor{2, 1}));
    EXPECT_FALSE(last(d, c));
    EXPECT_TRUE(first(d, c));
    EXPECT_EQ(c, (DeckCursor{0, 0}));
    EXPECT_TRUE(jumpTo(d, c, 2)); // 1-based, as the counter
    EXPECT_EQ(c, (DeckCursor{1, 0}));
    EXPECT_FALSE(jumpTo(d, c, 2));
    c = {0, 2};
    EXPECT_TRUE(jumpTo(d, c, 1)); // a jump lands on stage 0, even within the step
    EXPECT_EQ(c, (DeckCursor{0, 0}));
    EXPECT_TRUE(jumpTo(d, c, 99));
    EXPECT_EQ(c, (DeckCursor{2, 0}));
    EXPECT_TRUE(jumpTo(d, c, 0));
    EXPECT_EQ(c, (DeckCursor{0, 0}));
    EXPECT_FALSE(jumpTo(d, c, -5));
    // A cursor outside the deck is brought inside first.
    c = {7, 9};
    EXPECT_TRUE(next(d, c));
    EXPECT_EQ(c, (DeckCursor{2, 1}));
    c = {1, 5};
    EXPECT_TRUE(back(d, c));
    EXPECT_EQ(c, (DeckCursor{0, 2}));
    // An empty deck has nowhere to go.
    const Deck empty;
    c = {};
    EXPECT_FALSE(next(empty, c));
    EXPECT_FALSE(back(empty, c));
    EXPECT_FALSE(last(empty, c));
    EXPECT_TRUE(allCursors(empty).empty());
    EXPECT_EQ(deckViewAt(empty, c).counter, "0 / 0");
}

TEST(DeckView, StagesRevealViewsMethodsTabAndCaption) {
    const Deck d = loadedThreeSteps();
    DeckView v = deckViewAt(d, {0, 0});
    EXPECT_EQ(v.title, "first");
    EXPECT_EQ(v.section, "A");
    EXPECT_EQ(v.counter, "1 / 3");
    EXPECT_EQ(v.stageCount, 3);
    EXPECT_EQ(v.caption, "look\nclosely");
    EXPECT_EQ(v.scene.views, (ViewSet{true, false, false, false, false}));
    EXPECT_EQ(v.scene.methods, std::vector<Method>{Method::Slerp});
    EXPECT_EQ(v.tab, ReadoutsTab::Live);
    EXPECT_FALSE(v.scene.playing);

    v = deckViewAt(d, {0, 1}); // graph and sphere shown, caption replaced
    EXPECT_EQ(v.scene.views, (ViewSet{true, true, true, false, false}));
    EXPECT_EQ(v.caption, "now the graph");
    EXPECT_EQ(v.scene.methods, std::vector<Method>{Method::Slerp});

    v = deckViewAt(d, {0, 2}); // stage 1 kept; methods added after the shown one, slerp not twice
    EXPECT_EQ(v.scene.views, (ViewSet{true, true, true, false, false}));
    EXPECT_EQ(v.caption, "now the graph");
    EXPECT_EQ(v.scene.methods, (std::vector<Method>{Method::Slerp, Method::Form5, Method::Lerp}));
    EXPECT_EQ(v.tab, ReadoutsTab::Equivalence);
    EXPECT_TRUE(v.scene.playing);
    EXPECT_EQ(v.scene.playMode, PlayMode::Loop);

    // The next step starts from its own scene: nothing of step 1's stages carries over.
    v = deckViewAt(d, {1, 0});
    EXPECT_EQ(v.counter, "2 / 3");
    EXPECT_EQ(v.scene.views, ViewSet{});
    EXPECT_EQ(v.caption, "");
    EXPECT_EQ(v.tab, ReadoutsTab::Live);
    EXPECT_FALSE(v.scene.playing);
    EXPECT_NEAR(angleAboutZDeg(v.scene.q()), 60.0, 1e-9);

    v = deckViewAt(d, {2, 0});
    EXPECT_EQ(v.tab, ReadoutsTab::Homework);
    EXPECT_FALSE(v.homeworkAnswer);
    EXPECT_TRUE(deckViewAt(d, {2, 1}).homeworkAnswer);
    EXPECT_EQ(deckViewAt(d, {2, 1}).counter, "3 / 3");

    // Back from step 2 to step 1's last stage: the same view as reached going forwards.
    DeckCursor c{1, 0};
    back(d, c);
    const DeckView again = deckViewAt(d, c);
    EXPECT_EQ(again.scene.methods,
              (std::vector<Method>{Method::Slerp, Method::Form5, Method::Lerp}));
    EXPECT_EQ(again.caption, "now the graph");

    // applyStage on a caller's edited copy adds the stage and keeps the edits.
    DeckView edited = deckViewAt(d, {0, 1});
    edited.scene.h = 0.9;
    applyStage(d.steps[0].reveal[1], edited);
    EXPECT_EQ(edited.scene.h, 0.9);
    EXPECT_EQ(edited.scene.methods.size(), 3u);
}

// The shipped lecture deck.
Deck lecture() {
    const DeckLoad l = loadDeckFile(kLessons + "/lecture.json");
    EXPECT_TRUE(l.ok) << l.error;
    return l.deck;
}

// Every caption of every shipped deck against the views its step shows at that stage: a caption
// about S^3 (a great circle, the chord through the ball) needs the S^3 view (step 6 "Curvature 1"
// spoke of S^3 over the S^2 sphere, where raw LERP's trace is curved and SLERP's a small circle),
// one about the graph the graph, one naming a readouts tab that tab.
TEST(Deck, EachCaptionIsAboutAViewItsStepShows) {
    struct Rule {
        const char* word;
        bool ViewSet::*view;
        const char* name;
    };
    const std::vector<Rule> rules{{"S\xC2\xB3", &ViewSet::s3, "s3"},
                                  {"great circle", &ViewSet::s3, "s3"},
                                  {"chord", &ViewSet::s3, "s3"},
                                  {"graph", &ViewSet::graph, "graph"},
                                  {"tab", &ViewSet::readouts, "readouts"}};
    int decks = 0, checked = 0;
    for (const auto& entry : std::filesystem::directory_iterator(kLessons)) {
        if (entry.path().extension() != ".json") continue;
        std::ifstream in(entry.path());
        const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        if (text.find(kDeckFormat) == std::string::npos) continue; // a scene
        const DeckLoad l = loadDeckFile(entry.path().string());
        ASSERT_TRUE(l.ok) << l.error;
        ++decks;
        for (const DeckCursor& c : allCursors(l.deck)) {
            const DeckView v = deckViewAt(l.deck, c);
            for (const Rule& r : rules)
                if (v.caption.find(r.word) != std::string::npos) {
                    ++checked;
                    EXPECT_TRUE(v.scene.views.*r.view)
                        << entry.path().filename() << " step " << c.step + 1 << " stage " << c.stage << " ("
                        << v.title << "): the caption speaks of '" << r.word << "' without the " << r.name
                        << " view: " << v.caption;
                }
        }
    }
    EXPECT_GE(decks, 1);
    EXPECT_GE(checked, 5);
}

const DeckStep& stepTitled(const Deck& d, const std::string& title) {
    const auto it = std::find_if(d.steps.begin(), d.steps.end(),
                                 [&](const DeckStep& s) { return s.title == title; });
    if (it == d.steps.end()) throw std::runtime_error("no step titled " + title);
    return *it;
}

// Code points of a UTF-8 line: what the panel's width is counted in.
size_t codePoints(const std::string& s) {
    return size_t(std::count_if(
        s.begin(), s.end(), [](char c) { return (static_cast<unsigned char>(c) & 0xC0) != 0x80; }));
}

TEST(LectureDeck, FollowsTheLecturesSectionsInOrder) {
    const Deck d = lecture();
    ASSERT_GE(d.steps.size(), 10u);
    ASSERT_LE(d.steps.size(), 14u);
    std::vector<std::string> sections;
    for (const DeckStep& s : d.steps) {
        ASSERT_FALSE(s.section.empty()) << s.title;
        if (sections.empty() || sections.back() != s.section) sections.push_back(s.section);
    }
    const std::vector<std::string> lectureOrder = {"Motivation",    "Definition",    "Properties",
                                                   "Practical use", "Visualisation", "Homework",
                                                   "Keyframes"};
    EXPECT_EQ(sections, lectureOrder); // each section once, in the lecture's order
    // The shipped scenes the brief names are the ones used, where the lecture needs them.
    auto usesScene = [&](const std::string& section, const std::string& file) {
        return std::any_of(d.steps.begin(), d.steps.end(), [&](const DeckStep& s) {
            return s.section == section && fs::path(s.scenePath).filename() == file;
        });
    };
    EXPECT_TRUE(usesScene("Definition", "form5_departs.json"));
    EXPECT_TRUE(usesScene("Properties", "q_vs_minus_q.json"));
    EXPECT_TRUE(usesScene("Keyframes", "piecewise_slerp_jumps.json"));
    EXPECT_TRUE(usesScene("Keyframes", "squad_sequence.json"));
}

TEST(LectureDeck, CaptionsAreShortAndEveryStageChangesSomething) {
    const Deck d = lecture();
    for (const DeckCursor& c : allCursors(d)) {
        const DeckView v = deckViewAt(d, c);
        SCOPED_TRACE(v.title + " stage " + std::to_string(c.stage));
        EXPECT_FALSE(v.caption.empty());
        size_t start = 0;
        for (size_t end;
             (end = v.caption.find('\n', start)) != std::string::npos || start <= v.caption.size();
             start = end + 1) {
            if (end == std::string::npos) end = v.caption.size();
            EXPECT_LE(codePoints(v.caption.substr(start, end - start)), 70u);
        }
        if (c.stage > 0) {
            const DeckView before = deckViewAt(d, {c.step, c.stage - 1});
            EXPECT_TRUE(v.caption != before.caption || !(v.scene.views == before.scene.views) ||
                        v.scene.methods != before.scene.methods || v.tab != before.tab ||
                        v.homeworkAnswer != before.homeworkAnswer);
        }
    }
}

TEST(LectureDeck, RevealsWhatItPromises) {
    const Deck d = lecture();
    // Motivation: the object alone, turned by SLERP and LERP side by side, then the graph.
    const DeckStep& motivation = d.steps.front();
    const DeckView m0 = deckViewAt(d, {0, 0});
    EXPECT_EQ(m0.scene.views, (ViewSet{true, false, false, false, false}));
    EXPECT_EQ(m0.scene.strip, 1);
    EXPECT_EQ(m0.scene.methods, (std::vector<Method>{Method::Slerp, Method::Lerp}));
    EXPECT_TRUE(deckViewAt(d, {0, motivation.stageCount() - 1}).scene.views.graph);
    // Definition: forms 1 .. 4, then form 5 on its own step with the Equivalence tab.
    const DeckStep& forms = stepTitled(d, "Five ways to write SLERP");
    const DeckView all = deckViewAt(d, {int(&forms - d.steps.data()), forms.stageCount() - 1});
    for (Method f : {Method::Form1, Method::Form2, Method::Form3, Method::Form4})
        EXPECT_NE(std::find(all.scene.methods.begin(), all.scene.methods.end(), f),
                  all.scene.methods.end());
    const DeckStep& departs = stepTitled(d, "Form 5 departs");
    const DeckView dv = deckViewAt(d, {int(&departs - d.steps.data()), departs.stageCount() - 1});
    EXPECT_EQ(dv.tab, ReadoutsTab::Equivalence);
    EXPECT_TRUE(dv.scene.views.readouts);
    EXPECT_FALSE(deckViewAt(d, {int(&departs - d.steps.data()), 0}).scene.views.readouts);
    // Homework: the answer is shown only at the step's last stage, and at no other cursor.
    const DeckStep& hw = stepTitled(d, "Homework: r^h");
    const int hwIndex = int(&hw - d.steps.data());
    for (const DeckCursor& c : allCursors(d))
        EXPECT_EQ(deckViewAt(d, c).homeworkAnswer,
                  c.step == hwIndex && c.stage == hw.stageCount() - 1)
            << c.step << "." << c.stage;
    EXPECT_EQ(deckViewAt(d, {hwIndex, 0}).tab, ReadoutsTab::Homework);
}

// The numbers and claims of the captions, recomputed from the core.
TEST(LectureDeck, CaptionsSayWhatTheCoreComputes) {
    const Deck d = lecture();
    { // "LERP's [speed] peaks mid-way, 1.84 times its slowest at 170°"
        const SceneState& s = d.steps.front().scene;
        EXPECT_NEAR(angleAboutZDeg(glm::conjugate(s.p()) * s.q()), 170.0, 1e-9);
        double lo = 1e300, hi = 0.0;
        for (const Sample& x : sampleMethod(Method::Lerp, s.p(), s.q(), 64, s.interpOptions()))
            lo = std::min(lo, x.omega), hi = std::max(hi, x.omega);
        EXPECT_NEAR(hi / lo, 1.84, 0.005);
        EXPECT_NEAR(angularSpeed(Method::Lerp, s.p(), s.q(), 0.5, s.interpOptions()), hi,
                    1e-6 * hi);
    }
    { // forms 1-4 agree here; form 5 leaves the arc when the axes differ, curvature sqrt 2
        const SceneState& f = stepTitled(d, "Five ways to write SLERP").scene;
        const EquivalenceReport r = equivalenceReport(f.p(), f.q());
        for (int i = 0; i < 4; ++i)
            EXPECT_LT(r.formResidual[size_t(i)], kEquivalenceTolerance) << i + 1;
        const SceneState& s = stepTitled(d, "Form 5 departs").scene;
        const EquivalenceReport e = equivalenceReport(s.p(), s.q());
        EXPECT_EQ(e.form5.verdict, Form5Verdict::AxesDiffer);
        EXPECT_FALSE(e.pqCommute);
        EXPECT_NEAR(*e.form5CurvatureMid, std::sqrt(2.0), 0.005);
        // "Its ω graph is flat too": form 5's speed here is constant.
        const double w0 = angularSpeed(Method::Form5, s.p(), s.q(), 0.1, s.interpOptions());
        EXPECT_NEAR(angularSpeed(Method::Form5, s.p(), s.q(), 0.5, s.interpOptions()), w0,
                    1e-6 * w0);
    }
    { // one axis, p and q commute, and still form 5 departs: the principal branch
        const SceneState& s = stepTitled(d, "One axis is not enough").scene;
        const EquivalenceReport e = equivalenceReport(s.p(), s.q(), 100, s.path);
        EXPECT_TRUE(e.pqCommute);
        EXPECT_EQ(e.form5.verdict, Form5Verdict::PrincipalBranch);
        EXPECT_GT(e.formResidual[4], 1.0);
        EXPECT_LT(dot4(s.p(), s.q()), 0.0); // "the short arc uses -q"
    }
    { // symmetry holds (p.q > 0 here, so without the sign)
        const SceneState& s = stepTitled(d, "Symmetry").scene;
        EXPECT_GT(dot4(s.p(), s.q()), 0.0);
        EXPECT_LT(equivalenceReport(s.p(), s.q()).symmetryResidual, kEquivalenceTolerance);
    }
    { // q vs -q: as given, p.q < 0, a 330 degree turn; -q is 30 degrees
        const SceneState& s = stepTitled(d, "q and −q").scene;
        EXPECT_EQ(s.path, Path::AsGiven);
        EXPECT_LT(dot4(s.p(), s.q()), 0.0);
        EXPECT_NEAR(2.0 * quatAngle(s.p(), s.q()) * 180.0 / M_PI, 330.0, 1e-9);
        EXPECT_NEAR(2.0 * quatAngle(s.p(), -s.q()) * 180.0 / M_PI, 30.0, 1e-9);
    }
    { // the sin formula needs no normalising for unit keys; raw LERP dips to cos(Omega/2)
        const SceneState& s = stepTitled(d, "The sin formula").scene;
        EXPECT_LT(equivalenceReport(s.p(), s.q()).sinFormulaNormError, 1e-14);
        const double omega = quatAngle(s.p(), s.q());
        EXPECT_NEAR(norm4(interpolate(Method::Lerp, s.p(), s.q(), 0.5, s.interpOptions())),
                    std::cos(omega / 2), 1e-12);
        EXPECT_NEAR(slerpSpeedClosedForm(s.p(), s.q()), 2.0 * omega, 1e-12); // "SLERP's ω is 2Ω"
    }
    { // piecewise SLERP's speed jumps at the inner keys; SQUAD's does not
        const SceneState& pw = stepTitled(d, "More keys: piecewise SLERP").scene;
        const SceneState& sq = stepTitled(d, "SQUAD: smooth through the keys").scene;
        ASSERT_EQ(pw.sequence.keys.size(), 4u);
        for (double t : {1.0, 2.0}) {
            const SequenceOptions po = sequenceOptions(pw, Method::Slerp),
                                  so = sequenceOptions(sq, Method::Slerp);
            const double jump = std::abs(sequenceSpeed(pw.sequence, po, t, +1) -
                                         sequenceSpeed(pw.sequence, po, t, -1));
            const double smooth = std::abs(sequenceSpeed(sq.sequence, so, t, +1) -
                                           sequenceSpeed(sq.sequence, so, t, -1));
            EXPECT_GT(jump, 0.1) << t;    // rad/s: a step the graph shows
            EXPECT_LT(smooth, 1e-3) << t; // finite differences of 1e-6 s
        }
    }
}

} // namespace
} // namespace slerpviz::test
