// The scene file: round trip, one clear message per bad document (naming the field), and the atomic
// writer that never leaves a temporary file or clobbers the target on failure.
#include "test_support.hpp"

#include "io/files.hpp" // processUmask
#include "scene/scene_io.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdlib>
#include <dirent.h>
#include <functional>
#include <set>
#include <fstream>
#include <sys/stat.h>

namespace slerpviz::test {
namespace {

using nlohmann::json;

json validDoc() {
    return json::parse(R"({"format": "slerpviz-scene", "version": 1,
        "keys": [{"time": 0, "quat": [1, 0, 0, 0]}, {"time": 1, "axis": [0, 0, 1], "angle_deg": 90}]})");
}

TEST(SceneFile, RoundTripKeepsEveryField) {
    SceneState s;
    s.sequence.keys = {{0.0, fromAxisAngleDeg({1, 0, 0}, 10)},
                       {0.5, fromAxisAngleDeg({0, 1, 0}, 200)},
                       {2.0, *safeNormalize(Quatd(0.1, 0.2, -0.3, 0.9))}};
    s.methods = {Method::Form5, Method::Lerp, Method::EulerLerp};
    s.sequenceKind = SequenceMethod::Squad;
    s.signAlign = false;
    s.path = Path::AsGiven;
    s.eulerOrder = EulerOrder::ZYX;
    s.h = 2.4;
    s.extrapolate = true;
    s.ticks = 7;
    s.traceAxis = glm::normalize(Vec3d(0, 1, 1));
    s.durationSec = 3.25;
    s.playing = true;
    s.playMode = PlayMode::Loop;
    s.playSpeed = 0.5;
    s.showUi = false;
    s.uiScale = 1.5;
    s.theme = Theme::Light;
    s.camera = {-120.0, 45.0, 9.5, 60.0};
    s.modelPath = "assets/teapot.obj";
    const std::string text = sceneToJson(s, {s.uiScale, s.theme}); // the room settings included
    const SceneLoad l = parseScene(text);
    ASSERT_TRUE(l.ok) << l.error;
    EXPECT_EQ(l.exitCode, 0);
    const SceneState& r = l.state;
    ASSERT_EQ(r.sequence.keys.size(), 3u);
    for (size_t i = 0; i < 3; ++i) {
        EXPECT_EQ(r.sequence.keys[i].time, s.sequence.keys[i].time);
        EXPECT_LE(maxComponentDiff(r.sequence.keys[i].q, s.sequence.keys[i].q), 2.3e-16); // renormalised
    }
    EXPECT_EQ(r.methods, s.methods);
    EXPECT_EQ(r.sequenceKind, s.sequenceKind);
    EXPECT_EQ(r.signAlign, s.signAlign);
    EXPECT_EQ(r.path, s.path);
    EXPECT_EQ(r.eulerOrder, s.eulerOrder);
    EXPECT_EQ(r.h, s.h);
    EXPECT_EQ(r.extrapolate, s.extrapolate);
    EXPECT_EQ(r.ticks, s.ticks);
    EXPECT_LE(glm::length(r.traceAxis - s.traceAxis), 2.3e-16);
    EXPECT_EQ(r.durationSec, s.durationSec);
    EXPECT_EQ(r.playing, s.playing);
    EXPECT_EQ(r.playMode, s.playMode);
    EXPECT_EQ(r.playSpeed, s.playSpeed);
    EXPECT_EQ(r.showUi, s.showUi);
    EXPECT_EQ(r.uiScale, s.uiScale);
    EXPECT_EQ(r.theme, s.theme);
    EXPECT_EQ(l.room.uiScale, s.uiScale); // reported as set by the file
    EXPECT_EQ(l.room.theme, s.theme);
    EXPECT_EQ(r.camera.yawDeg, s.camera.yawDeg);
    EXPECT_EQ(r.camera.pitchDeg, s.camera.pitchDeg);
    EXPECT_EQ(r.camera.distance, s.camera.distance);
    EXPECT_EQ(r.camera.fovYDeg, s.camera.fovYDeg);
    EXPECT_EQ(r.modelPath, s.modelPath);
    EXPECT_EQ(sceneToJson(r), sceneToJson(parseScene(sceneToJson(r)).state)); // a fixed point
    // The default state round trips too.
    EXPECT_TRUE(parseScene(sceneToJson(SceneState{})).ok);
}

// The room settings (UI scale, theme) belong to the room: a file reports which it sets, a saved
// scene leaves them out unless asked, and takeLesson changes them only where the file set them.
TEST(SceneFile, ThemeAndUiScaleAreRoomSettings) {
    for (const auto& [name, theme] : kThemeNames) {
        json d = validDoc();
        d["view"] = {{"theme", name}};
        const SceneLoad l = parseScene(d.dump());
        ASSERT_TRUE(l.ok) << l.error;
        EXPECT_EQ(l.state.theme, theme) << name;
        EXPECT_EQ(l.room.theme, theme) << name;
        EXPECT_FALSE(l.room.uiScale) << name;
        // Round trip with the theme written.
        const SceneLoad again = parseScene(sceneToJson(l.state, l.room));
        ASSERT_TRUE(again.ok) << again.error;
        EXPECT_EQ(again.state.theme, theme) << name;
        EXPECT_EQ(again.room.theme, theme) << name;
    }
    // Saved without room fields: none in the file, none reported.
    SceneState s;
    s.theme = Theme::Light;
    s.uiScale = 2.0;
    const std::string plain = sceneToJson(s);
    EXPECT_EQ(plain.find("theme"), std::string::npos) << plain;
    EXPECT_EQ(plain.find("ui_scale"), std::string::npos) << plain;
    const SceneLoad l = parseScene(plain);
    ASSERT_TRUE(l.ok) << l.error;
    EXPECT_FALSE(l.room.theme);
    EXPECT_FALSE(l.room.uiScale);
    // takeLesson keeps the room's settings where the file is silent, takes the file's where not.
    SceneState room;
    room.theme = Theme::HighContrast;
    room.uiScale = 1.5;
    takeLesson(l, room);
    EXPECT_EQ(room.theme, Theme::HighContrast);
    EXPECT_EQ(room.uiScale, 1.5);
    json d = validDoc();
    d["view"] = {{"theme", "light"}, {"ui_scale", 2.5}};
    takeLesson(parseScene(d.dump()), room);
    EXPECT_EQ(room.theme, Theme::Light);
    EXPECT_EQ(room.uiScale, 2.5);
}

// Scenes saved before themes have view.high_contrast: true is the high-contrast theme, set by
// the file; false (which they all wrote) sets nothing. "theme" after it wins.
TEST(SceneFile, OldHighContrastFieldStillReads) {
    json d = validDoc();
    d["view"] = {{"high_contrast", true}};
    SceneLoad l = parseScene(d.dump());
    ASSERT_TRUE(l.ok) << l.error;
    EXPECT_EQ(l.state.theme, Theme::HighContrast);
    EXPECT_EQ(l.room.theme, Theme::HighContrast);
    d["view"] = {{"high_contrast", false}, {"ui_scale", 1}};
    l = parseScene(d.dump());
    ASSERT_TRUE(l.ok) << l.error;
    EXPECT_EQ(l.state.theme, Theme::Dark);
    EXPECT_FALSE(l.room.theme);
    EXPECT_EQ(l.room.uiScale, 1.0);
    d["view"] = {{"high_contrast", true}, {"theme", "light"}};
    EXPECT_EQ(parseScene(d.dump()).state.theme, Theme::Light);
    d["view"] = {{"high_contrast", "yes"}};
    EXPECT_NE(parseScene(d.dump()).error.find("view.high_contrast: expected true or false"), std::string::npos);
}

TEST(SceneFile, MinimalDocumentGetsDefaults) {
    const SceneLoad l = parseScene(validDoc().dump());
    ASSERT_TRUE(l.ok) << l.error;
    EXPECT_LE(maxComponentDiff(l.state.q(), fromAxisAngleDeg({0, 0, 1}, 90)), 0.0);
    EXPECT_EQ(l.state.methods, SceneState{}.methods);
    EXPECT_EQ(l.state.h, 0.35);
    // A non-unit quat in a file is normalised.
    json d = validDoc();
    d["keys"][0]["quat"] = {2, 0, 0, 0};
    EXPECT_EQ(parseScene(d.dump()).state.p(), Quatd(1, 0, 0, 0));
    // The other rotation forms.
    d = validDoc();
    d["keys"][1] = {{"time", 1}, {"axis", {0, 0, 2}}, {"angle_rad", M_PI / 2}};
    EXPECT_LE(maxComponentDiff(parseScene(d.dump()).state.q(), fromAxisAngleDeg({0, 0, 1}, 90)), 2.3e-16);
}

struct BadDoc {
    const char* name;
    std::function<void(json&)> edit;
    std::vector<const char*> message; // substrings of the error
};

TEST(SceneFile, EachBadDocumentGetsItsOwnMessage) {
    const std::vector<BadDoc> bad = {
        {"not an object", [](json& d) { d = json::array({1, 2}); }, {"(document)", "expected an object, got array"}},
        {"unknown field", [](json& d) { d["colour"] = "red"; }, {"colour: unknown field"}},
        {"missing format", [](json& d) { d.erase("format"); }, {"format: missing"}},
        {"wrong format", [](json& d) { d["format"] = "slerpviz"; }, {"format: expected \"slerpviz-scene\", got \"slerpviz\""}},
        {"format type", [](json& d) { d["format"] = 3; }, {"format: expected a string, got number"}},
        {"missing version", [](json& d) { d.erase("version"); }, {"version: missing"}},
        {"bad version", [](json& d) { d["version"] = 2; }, {"version: unsupported version 2"}},
        {"version as string", [](json& d) { d["version"] = "1"; }, {"version: unsupported version \"1\""}},
        {"missing keys", [](json& d) { d.erase("keys"); }, {"keys: missing"}},
        {"keys type", [](json& d) { d["keys"] = json::object(); }, {"keys: expected an array, got object"}},
        {"one key", [](json& d) { d["keys"].erase(1); }, {"keys: needs at least 2 keys, got 1"}},
        {"key type", [](json& d) { d["keys"][1] = 5; }, {"keys[1]: expected an object, got number"}},
        {"missing time", [](json& d) { d["keys"][0].erase("time"); }, {"keys[0].time: missing"}},
        {"time type", [](json& d) { d["keys"][0]["time"] = "0"; }, {"keys[0].time: expected a number, got string"}},
        {"times out of order", [](json& d) { d["keys"][1]["time"] = -1; }, {"keys[1].time: times out of order", "-1", "0"}},
        {"equal times", [](json& d) { d["keys"][1]["time"] = 0; }, {"keys[1].time: times out of order"}},
        {"quat size", [](json& d) { d["keys"][0]["quat"] = {1, 0, 0}; }, {"keys[0].quat: expected an array of 4 numbers"}},
        {"quat element", [](json& d) { d["keys"][0]["quat"][2] = "x"; }, {"keys[0].quat[2]: expected a number, got string"}},
        {"zero quaternion", [](json& d) { d["keys"][0]["quat"] = {0, 0, 0, 0}; }, {"keys[0].quat: zero-length quaternion"}},
        {"quat and axis", [](json& d) { d["keys"][0]["axis"] = {1, 0, 0}; }, {"keys[0]: give exactly one of"}},
        {"no rotation", [](json& d) { d["keys"][0].erase("quat"); }, {"keys[0]: give exactly one of"}},
        {"angle beside quat", [](json& d) { d["keys"][0]["angle_deg"] = 5; }, {"keys[0].angle_deg: goes with \"axis\", not with \"quat\""}},
        {"zero axis", [](json& d) { d["keys"][1]["axis"] = {0, 0, 0}; }, {"keys[1].axis: zero-length axis"}},
        {"axis without angle", [](json& d) { d["keys"][1].erase("angle_deg"); }, {"keys[1]: axis needs exactly one of"}},
        {"two angles", [](json& d) { d["keys"][1]["angle_rad"] = 1; }, {"keys[1]: axis needs exactly one of"}},
        {"angle type", [](json& d) { d["keys"][1]["angle_deg"] = true; }, {"keys[1].angle_deg: expected a number, got boolean"}},
        {"unknown key field", [](json& d) { d["keys"][0]["weight"] = 1; }, {"keys[0].weight: unknown field"}},
        {"angle without its unit", [](json& d) { d["keys"][1].erase("angle_deg"); d["keys"][1]["angle"] = 90; },
         {"keys[1].angle: unknown field (did you mean \"angle_deg\" or \"angle_rad\"?)"}},
        {"views type", [](json& d) { d["view"]["views"] = "s3"; }, {"view.views: expected an array of view names (scene, object"}},
        {"unknown view", [](json& d) { d["view"]["views"] = {"scene", "s4"}; }, {"view.views: unknown view 's4' (expected scene"}},
        {"a panel as a view", [](json& d) { d["view"]["views"] = {"controls"}; }, {"view.views: unknown view 'controls'"}},
        {"no views", [](json& d) { d["view"]["views"] = json::array(); }, {"view.views: no view named"}},
        {"s3 zero left", [](json& d) { d["s3"] = {{"left", {0, 0, 0, 0}}}; }, {"s3.left: zero-length quaternion"}},
        {"s3 right size", [](json& d) { d["s3"] = {{"right", {1, 0, 0}}}; }, {"s3.right: expected an array of 4 numbers"}},
        {"s3 unknown field", [](json& d) { d["s3"] = {{"pole", {1, 0, 0, 0}}}; }, {"s3.pole: unknown field"}},
        {"s3 camera distance", [](json& d) { d["s3"] = {{"camera", {{"distance", 0}}}}; }, {"s3.camera.distance"}},
        {"unknown method", [](json& d) { d["methods"] = {"slerp", "squad"}; }, {"methods[1]: unknown method \"squad\""}},
        {"empty methods", [](json& d) { d["methods"] = json::array(); }, {"methods: expected a non-empty array"}},
        {"method type", [](json& d) { d["methods"] = {1}; }, {"methods[0]: expected a string, got number"}},
        {"sequence kind", [](json& d) { d["sequence"] = "spline"; }, {"sequence: expected \"piecewise\" or \"squad\", got \"spline\""}},
        {"sign_align type", [](json& d) { d["sign_align"] = "yes"; }, {"sign_align: expected true or false, got string"}},
        {"path", [](json& d) { d["path"] = "long"; }, {"path: expected \"shortest\" or \"as-given\", got \"long\""}},
        {"euler order", [](json& d) { d["euler_order"] = "XYX"; }, {"euler_order: expected one of XYZ", "\"XYX\""}},
        {"h out of range", [](json& d) { d["h"] = 5; }, {"h: out of range [-0.5, 1.5]"}},
        {"h below range", [](json& d) { d["h"] = -0.6; }, {"h: out of range [-0.5, 1.5]"}},
        {"ticks above 1000", [](json& d) { d["ticks"] = 1001; }, {"ticks: must be an integer from 0 to 1000 (got 1001)"}},
        {"distance above 100", [](json& d) { d["camera"] = {{"distance", 100.5}}; }, {"camera.distance: must be in [1.5, 100] (got 100.5)"}},
        {"fov below 5", [](json& d) { d["camera"] = {{"fov_y_deg", 4.5}}; }, {"camera.fov_y_deg: must be in [5, 120] (got 4.5)"}},
        {"play speed above 100", [](json& d) { d["play"] = {{"speed", 100.5}}; }, {"play.speed: must be in (0, 100] (got 100.5)"}},
        {"ui scale below 0.5", [](json& d) { d["view"] = {{"ui_scale", 0.45}}; }, {"view.ui_scale: must be in [0.5, 4] (got 0.45)"}},
        {"ticks", [](json& d) { d["ticks"] = 1.5; }, {"ticks: expected an integer from 0 to 1000"}},
        {"negative ticks", [](json& d) { d["ticks"] = -1; }, {"ticks: must be an integer from 0 to 1000"}},
        {"trace axis zero", [](json& d) { d["trace_axis"] = {0, 0, 0}; }, {"trace_axis: zero-length axis"}},
        {"trace axis size", [](json& d) { d["trace_axis"] = {1, 0}; }, {"trace_axis: expected an array of 3 numbers"}},
        {"duration", [](json& d) { d["duration_s"] = -1; }, {"duration_s: must be in [0.001, 1e6] s"}},
        {"play type", [](json& d) { d["play"] = json::array(); }, {"play: expected an object, got array"}},
        {"play mode", [](json& d) { d["play"] = {{"mode", "bounce"}}; }, {"play.mode: expected \"once\", \"loop\" or \"pingpong\", got \"bounce\""}},
        {"play speed", [](json& d) { d["play"] = {{"speed", 0}}; }, {"play.speed: must be in (0, 100]"}},
        {"play unknown", [](json& d) { d["play"] = {{"rate", 1}}; }, {"play.rate: unknown field"}},
        {"ui scale", [](json& d) { d["view"] = {{"ui_scale", 10}}; }, {"view.ui_scale: must be in [0.5, 4]"}},
        {"show_ui type", [](json& d) { d["view"] = {{"show_ui", 1}}; }, {"view.show_ui: expected true or false, got number"}},
        {"theme", [](json& d) { d["view"] = {{"theme", "purple"}}; }, {"view.theme: expected \"dark\", \"light\" or \"high-contrast\", got \"purple\""}},
        {"theme type", [](json& d) { d["view"] = {{"theme", true}}; }, {"view.theme: expected a string, got boolean"}},
        {"graph mode", [](json& d) { d["view"] = {{"graph", "speed"}}; }, {"view.graph: expected \"omega\", \"progress\" or \"both\", got \"speed\""}},
        {"pitch", [](json& d) { d["camera"] = {{"pitch_deg", 90}}; }, {"camera.pitch_deg: must be in [-89, 89]"}},
        {"distance", [](json& d) { d["camera"] = {{"distance", 0.1}}; }, {"camera.distance: must be in [1.5, 100]"}},
        {"fov", [](json& d) { d["camera"] = {{"fov_y_deg", 200}}; }, {"camera.fov_y_deg: must be in [5, 120]"}},
        {"camera unknown", [](json& d) { d["camera"] = {{"roll_deg", 0}}; }, {"camera.roll_deg: unknown field"}},
        {"model type", [](json& d) { d["model"] = 3; }, {"model: expected a string, got number"}},
        // Numbers that made the graph's label loop run forever or omega NaN: refused.
        {"key time huge", [](json& d) { d["keys"][1]["time"] = 1e308; }, {"keys[1].time: must be in [-1e6, 1e6] s"}},
        {"key times denormal", [](json& d) { d["keys"][1]["time"] = 5e-324; }, {"keys[1].time: too close to the previous key"}},
        {"key times far out", [](json& d) { d["keys"][0]["time"] = 1e15; d["keys"][1]["time"] = 1e15 + 0.25; }, {"keys[0].time: must be in [-1e6, 1e6] s"}},
        {"duration denormal", [](json& d) { d["duration_s"] = 5e-324; }, {"duration_s: must be in [0.001, 1e6] s"}},
        {"yaw huge", [](json& d) { d["camera"] = {{"yaw_deg", 1e300}}; }, {"camera.yaw_deg: must be in [-1e6, 1e6]"}},
    };
    std::set<std::string> seen;
    for (const BadDoc& b : bad) {
        json d = validDoc();
        b.edit(d);
        const SceneLoad l = parseScene(d.dump(2));
        EXPECT_FALSE(l.ok) << b.name;
        EXPECT_EQ(l.exitCode, 65) << b.name;
        for (const char* m : b.message)
            EXPECT_NE(l.error.find(m), std::string::npos)
                << b.name << ": \"" << l.error << "\" lacks \"" << m << "\"";
        seen.insert(l.error);
    }
    EXPECT_GE(seen.size(), bad.size() - 4) << "messages must tell the documents apart";
}

// The ends of each range are accepted and kept (a bound moved inwards is caught here, one moved
// outwards or removed by the bad documents above).
TEST(SceneFile, TheEndsOfEachRangeAreAccepted) {
    for (const bool low : {true, false}) {
        json d = validDoc();
        d["h"] = low ? -0.5 : 1.5;
        d["ticks"] = low ? 0 : 1000;
        d["camera"] = {{"distance", low ? 1.5 : 100.0}, {"fov_y_deg", low ? 5.0 : 120.0}};
        d["play"] = {{"speed", low ? 1e-9 : 100.0}};
        d["view"] = {{"ui_scale", low ? 0.5 : 4.0}};
        const SceneLoad l = parseScene(d.dump());
        ASSERT_TRUE(l.ok) << l.error;
        EXPECT_EQ(l.state.h, low ? -0.5 : 1.5);
        EXPECT_EQ(l.state.ticks, low ? 0 : 1000);
        EXPECT_EQ(l.state.camera.distance, low ? 1.5 : 100.0);
        EXPECT_EQ(l.state.camera.fovYDeg, low ? 5.0 : 120.0);
        EXPECT_EQ(l.state.uiScale, low ? 0.5 : 4.0);
        EXPECT_EQ(l.state.playSpeed, low ? 1e-9 : 100.0);
    }
}

TEST(SceneFile, InvalidJsonGivesLineAndColumn) {
    const std::string truncated = "{\"format\": \"slerpviz-scene\",\n\"version\": 1,\n\"keys\": [{\"time\": 0";
    SceneLoad l = parseScene(truncated);
    EXPECT_FALSE(l.ok);
    EXPECT_EQ(l.exitCode, 65);
    EXPECT_NE(l.error.find("invalid JSON"), std::string::npos) << l.error;
    EXPECT_NE(l.error.find("line 3, column 20"), std::string::npos) << l.error;
    l = parseScene("");
    EXPECT_NE(l.error.find("invalid JSON"), std::string::npos) << l.error;
    l = parseScene("{\"format\": \"slerpviz-scene\",, }");
    EXPECT_NE(l.error.find("line 1, column 29"), std::string::npos) << l.error;
}

TEST(SceneFile, NumberOverflowIsAnErrorNotACrash) {
    // nlohmann::json throws out_of_range (not parse_error) for a literal beyond double.
    const SceneLoad l = parseScene(R"({"format": "slerpviz-scene", "version": 1,
        "keys": [{"time": 1e999, "quat": [1, 0, 0, 0]}, {"time": 1, "quat": [1, 0, 0, 0]}]})");
    EXPECT_FALSE(l.ok);
    EXPECT_EQ(l.exitCode, 65);
    EXPECT_NE(l.error.find("1e999"), std::string::npos) << l.error;
}

TEST(SceneFile, TinyAxisIsADirectionNotANaN) {
    // |axis|^2 underflows to 0 for 1e-200: normalising must scale first (as parseRotation does).
    json d = validDoc();
    d["keys"][1]["axis"] = {0, 0, 1e-200};
    d["trace_axis"] = {1e-200, 0, 0};
    const SceneLoad l = parseScene(d.dump());
    ASSERT_TRUE(l.ok) << l.error;
    EXPECT_TRUE(isFinite(l.state.q()));
    EXPECT_LE(maxComponentDiff(l.state.q(), fromAxisAngleDeg({0, 0, 1}, 90)), 2.3e-16);
    EXPECT_EQ(l.state.traceAxis, Vec3d(1, 0, 0));
}

// A fresh directory under the test temp dir, removed with its files at the end.
struct TempDir {
    std::string path;
    TempDir() {
        std::string t = ::testing::TempDir() + "slerpviz-scene-XXXXXX";
        path = mkdtemp(t.data());
    }
    ~TempDir() { std::system(("rm -rf '" + path + "'").c_str()); }
    std::vector<std::string> entries() const {
        std::vector<std::string> out;
        if (DIR* d = opendir(path.c_str())) {
            while (dirent* e = readdir(d))
                if (std::string(e->d_name) != "." && std::string(e->d_name) != "..") out.push_back(e->d_name);
            closedir(d);
        }
        std::sort(out.begin(), out.end());
        return out;
    }
};

std::string readAll(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(WriteFileAtomic, WritesReplacesAndLeavesNoTemporary) {
    TempDir dir;
    const std::string file = dir.path + "/scene.json";
    ASSERT_EQ(writeFileAtomic(file, "first"), "");
    EXPECT_EQ(readAll(file), "first");
    ASSERT_EQ(writeFileAtomic(file, "second"), "");
    EXPECT_EQ(readAll(file), "second");
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"scene.json"});
    // A new file gets 0666 less the umask, whatever the umask of whoever runs the tests; a
    // replaced one keeps its own mode (0640 is neither 0666 less 022 nor less 002).
    struct stat st {};
    ASSERT_EQ(stat(file.c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 0777, 0666u & ~processUmask());
    ASSERT_EQ(chmod(file.c_str(), 0640), 0);
    ASSERT_EQ(writeFileAtomic(file, "third"), "");
    ASSERT_EQ(stat(file.c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 0777, 0640u);
    // saveSceneFile + loadSceneFile
    ASSERT_EQ(saveSceneFile(file, SceneState{}), "");
    EXPECT_TRUE(loadSceneFile(file).ok) << loadSceneFile(file).error;
}

// "motion": kept through a round trip, its file read relative to the scene file's folder (an
// absolute one as it is), the window's own fields untouched.
TEST(SceneFile, MotionRoundTripsAndIsRelativeToTheSceneFile) {
    json doc = validDoc();
    doc["motion"] = {{"file", "walks/walk.bvh"}, {"joint", "mixamorig:Hips"}, {"every", 4}};
    const SceneLoad l = parseScene(doc.dump());
    ASSERT_TRUE(l.ok) << l.error;
    ASSERT_TRUE(l.state.motion.has_value());
    EXPECT_EQ(l.state.motion->file, "walks/walk.bvh");
    EXPECT_EQ(l.state.motion->joint, "mixamorig:Hips");
    EXPECT_EQ(l.state.motion->every, 4);
    const json back = json::parse(sceneToJson(l.state));
    EXPECT_EQ(back["motion"], doc["motion"]);
    doc["motion"] = {{"file", "walk.bvh"}, {"tolerance_deg", 0.25}};
    const json back2 = json::parse(sceneToJson(parseScene(doc.dump()).state));
    EXPECT_EQ(back2["motion"], doc["motion"]);
    EXPECT_FALSE(json::parse(sceneToJson(parseScene(validDoc().dump()).state)).contains("motion"));

    TempDir dir;
    std::ofstream(dir.path + "/s.json") << doc.dump();
    EXPECT_EQ(loadSceneFile(dir.path + "/s.json").state.motion->path, dir.path + "/walk.bvh");
    doc["motion"]["file"] = "/abs/walk.bvh";
    std::ofstream(dir.path + "/s.json") << doc.dump();
    EXPECT_EQ(loadSceneFile(dir.path + "/s.json").state.motion->path, "/abs/walk.bvh");
}

TEST(WriteFileAtomic, FailsCleanlyWithoutClobbering) {
    TempDir dir;
    // A missing directory and a path under a regular file (root ignores permissions, so these are
    // the honest "cannot write" cases).
    for (const std::string& bad : {dir.path + "/missing/x.json", std::string("/dev/null/x.json")}) {
        const std::string err = writeFileAtomic(bad, "text");
        EXPECT_NE(err.find(bad), std::string::npos) << err;
        EXPECT_NE(err.find("cannot create a temporary file"), std::string::npos) << err;
    }
    EXPECT_TRUE(dir.entries().empty());
    // The target is a directory with a file inside: the temporary is made, rename fails, the
    // temporary is removed and the directory is untouched.
    const std::string target = dir.path + "/taken";
    ASSERT_EQ(mkdir(target.c_str(), 0755), 0);
    ASSERT_EQ(writeFileAtomic(target + "/keep.txt", "kept"), "");
    const std::string err = writeFileAtomic(target, "text");
    EXPECT_NE(err.find("is a directory"), std::string::npos) << err;
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"taken"});
    EXPECT_EQ(readAll(target + "/keep.txt"), "kept");
}

TEST(SceneFile, LoadErrorsHaveExitCodes) {
    TempDir dir;
    SceneLoad l = loadSceneFile(dir.path + "/none.json");
    EXPECT_FALSE(l.ok);
    EXPECT_EQ(l.exitCode, 66);
    EXPECT_NE(l.error.find("none.json: cannot open"), std::string::npos) << l.error;
    const std::string bad = dir.path + "/bad.json";
    ASSERT_EQ(writeFileAtomic(bad, "{\"format\": 1}"), "");
    l = loadSceneFile(bad);
    EXPECT_EQ(l.exitCode, 65);
    EXPECT_NE(l.error.find("bad.json: format: expected a string"), std::string::npos) << l.error;
}

// The parser keeps the last of two equal keys; a strict loader refuses the document and names
// where the key was given twice, at any depth and inside arrays.
TEST(SceneFile, DuplicateKeysAreRefusedWithTheirPath) {
    const std::pair<const char*, const char*> docs[] = {
        {R"({"format": "slerpviz-scene", "version": 1, "h": 0.2, "h": 0.3,
             "keys": [{"time": 0, "quat": [1,0,0,0]}, {"time": 1, "quat": [0,0,0,1]}]})", "h: duplicate key"},
        {R"({"format": "slerpviz-scene", "version": 1, "camera": {"pitch_deg": 10, "pitch_deg": 20},
             "keys": [{"time": 0, "quat": [1,0,0,0]}, {"time": 1, "quat": [0,0,0,1]}]})", "camera.pitch_deg: duplicate key"},
        {R"({"format": "slerpviz-scene", "version": 1,
             "keys": [{"time": 0, "quat": [1,0,0,0]}, {"time": 1, "time": 2, "quat": [0,0,0,1]}]})", "keys[1].time: duplicate key"},
    };
    for (const auto& [text, message] : docs) {
        const SceneLoad l = parseScene(text);
        EXPECT_FALSE(l.ok);
        EXPECT_EQ(l.exitCode, 65);
        EXPECT_NE(l.error.find(message), std::string::npos) << l.error;
    }
    // Equal keys in different objects are fine.
    EXPECT_TRUE(parseScene(validDoc().dump()).ok);
}

// A value nested 100,000 deep where a number belongs is refused by the depth limit before the
// document is built (no stack overflow, no 3 GB of nested arrays); a 5 MB string is quoted by its
// first ~80 characters.
TEST(SceneFile, HugeOrDeepValuesGiveShortMessages) {
    std::string deep = R"({"format": "slerpviz-scene", "version": )";
    deep += std::string(100000, '[') + "1" + std::string(100000, ']') + "}";
    const SceneLoad d = parseScene(deep);
    EXPECT_FALSE(d.ok);
    EXPECT_EQ(d.exitCode, 65);
    EXPECT_NE(d.error.find("nested more than 32 deep"), std::string::npos)
        << d.error.substr(0, 200);
    EXPECT_EQ(d.error.rfind("version[0][0]", 0), 0u) << d.error.substr(0, 200); // where it is
    EXPECT_LT(d.error.size(), 200u);

    json big = validDoc();
    big["format"] = std::string(5 << 20, 'x');
    const SceneLoad b = parseScene(big.dump());
    EXPECT_FALSE(b.ok);
    EXPECT_NE(b.error.find("format: expected"), std::string::npos);
    EXPECT_NE(b.error.find("(5242880 bytes)"), std::string::npos) << b.error.substr(0, 200);
    EXPECT_LT(b.error.size(), 200u);

    json key = validDoc();
    key[std::string(1 << 20, 'k')] = 1;
    const SceneLoad k = parseScene(key.dump());
    EXPECT_FALSE(k.ok);
    EXPECT_NE(k.error.find("unknown field"), std::string::npos);
    EXPECT_LT(k.error.size(), 200u);
}

// n keys 10 ms apart, as a scene file's "keys" text.
std::string keysText(size_t n) {
    std::string t = "[";
    for (size_t i = 0; i < n; ++i)
        t += std::string(i ? "," : "") + R"({"time": )" + std::to_string(0.01 * double(i)) +
             R"(, "quat": [1, 0, 0, 0]})";
    return t + "]";
}

// kMaxKeys keys load; one more is refused by the pass before the document is built, naming the
// array and the limit. The depth limit: 32 levels are refused, 31 reach the reader.
TEST(SceneFile, KeysAndNestingWithinTheirLimits) {
    const std::string head = R"({"format": "slerpviz-scene", "version": 1, "keys": )";
    const SceneLoad at = parseScene(head + keysText(kMaxKeys) + "}");
    EXPECT_TRUE(at.ok) << at.error;
    EXPECT_EQ(at.state.sequence.keys.size(), kMaxKeys);
    // Counted before the keys are read: zeros will do.
    const SceneLoad past = parseScene(head + json(std::vector<int>(kMaxKeys + 1, 0)).dump() + "}");
    EXPECT_FALSE(past.ok);
    EXPECT_EQ(past.exitCode, 65);
    EXPECT_EQ(past.error, "keys: more than 100000 keys (the most a scene may have)");

    auto nested = [&](int levels) { // the root object and levels - 1 arrays as "h"
        return parseScene(R"({"format": "slerpviz-scene", "version": 1, "keys": )" + keysText(2) +
                          R"(, "h": )" + std::string(size_t(levels - 1), '[') +
                          std::string(size_t(levels - 1), ']') + "}");
    };
    EXPECT_NE(nested(kMaxJsonDepth).error.find("h: expected a number"), std::string::npos)
        << nested(kMaxJsonDepth).error;
    const SceneLoad deep = nested(kMaxJsonDepth + 1);
    EXPECT_EQ(deep.exitCode, 65);
    EXPECT_EQ(deep.error.find("h[0]"), 0u) << deep.error;
    EXPECT_NE(deep.error.find(": nested more than 32 deep"), std::string::npos) << deep.error;
}

TEST(SceneFile, ViewsAndTheS3ViewRoundTrip) {
    SceneState s;
    s.views.s3 = true;
    s.views.components = true;
    s.views.sphere = false; // the object alone: "object", not "scene"
    s.views.controls = false; // a panel: not part of scene files
    s.s3View.rotation = normalisedRotation(planeRotation(Quatd(1, 0, 0, 0), Quatd(0, 0, 1, 0), 0.7));
    s.s3View.camera = {10.0, -30.0, 8.0, 40.0};
    const std::string text = sceneToJson(s);
    EXPECT_NE(text.find("\"object\""), std::string::npos) << text;
    const SceneLoad l = parseScene(text);
    ASSERT_TRUE(l.ok) << l.error;
    EXPECT_TRUE(l.state.views.s3);
    EXPECT_TRUE(l.state.views.components);
    EXPECT_TRUE(l.state.views.object);
    EXPECT_FALSE(l.state.views.sphere);
    EXPECT_TRUE(l.state.views.graph);
    EXPECT_TRUE(l.state.views.controls); // not saved: the default
    EXPECT_LE(diffNorm(l.state.s3View.rotation.left, s.s3View.rotation.left), 1e-15);
    EXPECT_LE(diffNorm(l.state.s3View.rotation.right, s.s3View.rotation.right), 1e-15);
    EXPECT_EQ(l.state.s3View.camera, s.s3View.camera);
    // Defaults: the scene and the graph, no S^3 view, no turn.
    const SceneLoad d = parseScene(sceneToJson(SceneState{}));
    ASSERT_TRUE(d.ok) << d.error;
    EXPECT_EQ(d.state.views, ViewSet{});
    EXPECT_EQ(d.state.s3View, S3ViewState{});
    EXPECT_EQ(shownViewNames(ViewSet{}), (std::vector<std::string>{"scene", "graph"}));
}

TEST(ViewNames, ParseAsTheFlagSaysAndKeepThePanels) {
    std::string error;
    ViewSet base;
    base.readouts = false;
    const std::optional<ViewSet> v = viewsFromList("s3, components", base, error);
    ASSERT_TRUE(v) << error;
    EXPECT_TRUE(v->s3 && v->components);
    EXPECT_FALSE(v->object || v->sphere || v->graph);
    EXPECT_TRUE(v->controls);
    EXPECT_FALSE(v->readouts); // the panels as in base
    EXPECT_FALSE(viewsFromList("scene,,graph", base, error));
    EXPECT_NE(error.find("empty view name"), std::string::npos) << error;
    EXPECT_FALSE(viewsFromList("scene,readouts", base, error));
    EXPECT_NE(error.find("unknown view 'readouts'"), std::string::npos) << error;
    // Every name's own list round trips through shownViewNames.
    for (const ViewName& n : viewNames()) {
        if (n.panel()) continue;
        const std::optional<ViewSet> one = viewsFromNames({n.name}, ViewSet{}, error);
        ASSERT_TRUE(one) << n.name << ": " << error;
        EXPECT_EQ(viewsFromNames(shownViewNames(*one), ViewSet{}, error), one) << n.name;
    }
}

TEST(SceneFile, GraphModeRoundTrips) {
    SceneState s;
    s.graphMode = GraphMode::Progress;
    const SceneLoad l = parseScene(sceneToJson(s));
    ASSERT_TRUE(l.ok) << l.error;
    EXPECT_EQ(l.state.graphMode, GraphMode::Progress);
    EXPECT_EQ(parseScene(sceneToJson(SceneState{})).state.graphMode, GraphMode::Omega);
}

} // namespace
} // namespace slerpviz::test
