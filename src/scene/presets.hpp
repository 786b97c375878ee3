// The lesson's prepared scenes (number keys 1-9 in the window): each one a complete SceneState,
// camera included, that shows one point of the lecture. Pure: no GL, no ImGui.
#pragma once

#include "scene.hpp"

namespace slerpviz {

inline constexpr int kPresetCount = 9;

// index in 0..kPresetCount-1 (key 1 is index 0). Out of range: the default SceneState.
SceneState presetScene(int index);
// Short name for buttons (ASCII, at most 19 characters), e.g. "LERP/SLERP, 90 deg".
const char* presetName(int index);
// A sentence or two for the teacher: what to look at. Its numbers are the preset's, computed
// (tests/core/presets_test.cpp).
const char* presetHint(int index);

} // namespace slerpviz
