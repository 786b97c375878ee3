// The scene file: one JSON document holding a SceneState (format "slerpviz-scene", version 1;
// documented in README). Loading is strict: every error names the field, and the line where the
// JSON parser knows it. Saving writes a temporary file and renames it over the target.
#pragma once

#include "scene.hpp"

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

SceneLoad parseScene(const std::string& jsonText);
SceneLoad loadSceneFile(const std::string& path);

std::string sceneToJson(const SceneState& s);

// Writes bytes to path atomically (path + ".tmp-XXXXXX" beside it, then rename), with the mode a
// plain fopen would give (0666 less the umask). Returns an error message, empty on success; on
// failure the previous file, if any, is untouched and no temporary is left. sync: fsync before
// the rename (durable across a power cut; image sequences skip it, the rename alone already keeps
// other processes from ever seeing a half-written file).
std::string writeFileAtomic(const std::string& path, std::string_view bytes, bool sync = true);
std::string saveSceneFile(const std::string& path, const SceneState& s);

} // namespace slerpviz
