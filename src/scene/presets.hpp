// The lesson's prepared scenes (number keys 1-9 in the window, `--preset` for scripts): each one a
// complete SceneState that shows one point of the lecture. Pure: no GL, no ImGui.
#pragma once

#include "scene.hpp"

namespace slerpviz {

inline constexpr int kPresetCount = 9;

// index in 0..kPresetCount-1 (key 1 is index 0). Out of range: the default SceneState.
SceneState presetScene(int index);
// Short name for buttons (ASCII, at most 19 characters), e.g. "LERP/SLERP, 90 deg".
const char* presetName(int index);
// One sentence for the teacher: what to look at.
const char* presetHint(int index);

} // namespace slerpviz
