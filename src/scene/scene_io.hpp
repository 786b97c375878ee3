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

struct SceneLoad {
    bool ok = false;
    SceneState state;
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

std::string sceneToJson(const SceneState& s);

// Written through OutputFile (io/output_file.hpp): atomically, nothing lost on failure.
std::string saveSceneFile(const std::string& path, const SceneState& s);

} // namespace slerpviz
