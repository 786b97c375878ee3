// Editing a scene's keyframes: add, delete, duplicate, reorder and retime. Pure functions on
// SceneState (no ImGui, no GL) that the keyframe list in the panels calls; each one either leaves
// a valid sequence (>= 2 keys, times strictly increasing, unit keys) or changes nothing and says
// why. p and q are the two-key case: their times are 0 and 1, so that h and time agree.
//
// The rules:
// - add: a key with the orientation shown at the current time s.h, inserted at that time. When a
//   key already sits within kMinKeyGap of it, the new key goes halfway to the next key (halfway
//   from the previous one after the last key) instead.
// - duplicate: a copy of key i halfway between key i and key i + 1; of the last key, half of the
//   last span after it (a "hold": the object rests there).
// - delete: refused below 2 keys. Back at 2 keys, the two are retimed to 0 and 1 (p and q) and h
//   keeps its place relative to them.
// - move up / down: key i's orientation swaps with its neighbour's; the times stay in their slots
//   (the list of times never changes), so the sequence stays sorted.
// - set time: accepted only if finite, within ±kMaxKeyTime and at least kMinKeyGap after the previous key's time and
//   before the next key's; otherwise refused with a message, the sequence untouched. Two keys
//   have fixed times 0 and 1.
// After every edit s.selectedKey points at the key edited (the new one for add and duplicate) and
// s.h is clamped into [tMin, tMax] for sequences.
#pragma once

#include "scene.hpp"
#include "scene_rules.hpp" // kMinKeyGap, kMaxKeyTime: the scene file's rules, so every edit loads again

#include <string>

namespace slerpviz {

struct KeyEdit {
    bool ok = false;
    std::string message; // what was done, or why nothing was
};

KeyEdit addKeyAtCurrentTime(SceneState& s);
KeyEdit duplicateKey(SceneState& s, int index);
KeyEdit deleteKey(SceneState& s, int index);
// direction -1: towards the first key (up in the list), +1: towards the last.
KeyEdit moveKey(SceneState& s, int index, int direction);
KeyEdit setKeyTime(SceneState& s, int index, double time);

} // namespace slerpviz
