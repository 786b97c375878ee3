// The scene file: one JSON document holding a SceneState (format "slerpviz-scene", version 1;
// documented in README). Loading is strict: every error names the field, and the line where the
// JSON parser knows it. Saving writes a temporary file and renames it over the target.
#pragma once

#include "scene.hpp"

#include "io/output_file.hpp"

#include <optional>
#include <string>
#include <string_view>

namespace slerpviz {

inline constexpr const char* kSceneFormat = "slerpviz-scene";
inline constexpr int kSceneVersion = 1;

// Limits that keep a file's cost in proportion to its size, refused (65) before that cost is
// paid (README: Scene files, Limits; the schemas state the same numbers, SchemaAgreement holds
// them to these). Keys: 10^5 render in ~2 s (the curves are sampled by the pixel, not by the
// key); a lesson has tens. Depth: a deck nests 7 levels (deck, steps, step, scene, keys, key,
// quat); past 32 is no scene or deck, and a 60 MB file of brackets was 66 s and 3.3 GB before
// it was refused.
inline constexpr size_t kMaxKeys = 100000;
inline constexpr int kMaxJsonDepth = 32;

// The room settings a scene file names (view.ui_scale, view.theme, or the old
// view.high_contrast: true), with their values; nullopt where it names none. They belong to the
// room (window.json, flags): a file changes them only where it says so; the rest of a scene is
// the lesson.
struct RoomFields {
    std::optional<double> uiScale;
    std::optional<Theme> theme;
};

struct SceneLoad {
    bool ok = false;
    SceneState state;
    RoomFields room; // which room settings the file set explicitly
    std::string error; // e.g. "keys[1].quat: zero-length quaternion"
    int exitCode = 0;  // 0 ok, 65 bad content, 66 missing or unreadable file
};

// The scene file's "play" object, each field optional (absent: unchanged). A lesson deck's steps
// and reveal stages (deck.hpp) change playback with the same fields.
struct PlayChange {
    std::optional<bool> playing;
    std::optional<PlayMode> mode;
    std::optional<double> speed;
};
void applyPlay(const PlayChange& c, SceneState& s);

SceneLoad parseScene(const std::string& jsonText);
SceneLoad loadSceneFile(const std::string& path);

// The lesson of `load` into s: everything the file holds, but the room settings (UI scale,
// theme) only where the file set them; s keeps its own otherwise. The window opening a scene
// (--scene, the load button) goes through here, so that a lesson never resets the room.
void takeLesson(const SceneLoad& load, SceneState& s);

// Saved scenes leave the room settings out (they belong to the room, not to the lesson) but for
// those `room` names, written with s's values: a lesson loaded with its own theme keeps one.
std::string sceneToJson(const SceneState& s, RoomFields room = {});

// Written through OutputFile (io/output_file.hpp): atomically, nothing lost on failure.
std::string saveSceneFile(const std::string& path, const SceneState& s, RoomFields room = {});

} // namespace slerpviz
