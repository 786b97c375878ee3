// The Biovision hierarchy (BVH) reader: strict, one pass, bounded by the text's size. What it
// takes and refuses is listed in README ("Motion files"); every refusal names the file and the
// line ("walk.bvh:12: CHANNELS says 3 but the line lists 2").
#pragma once

#include "motion.hpp"

#include <string>
#include <string_view>

namespace slerpviz {

// An angle channel beyond this many degrees is refused as absurd: a long capture's unwrapped yaw
// turns a few dozen times (36 000 deg is 100 turns), while 1e30 is a broken exporter. Positions
// beyond kMaxBvhPosition (in the file's units, centimetres or metres) likewise.
inline constexpr double kMaxBvhAngleDeg = 1e5;
inline constexpr double kMaxBvhPosition = 1e9;

// Parses BVH text; path is only for messages. Rotations are R = R_first R_second R_third in the
// order CHANNELS writes them (intrinsic, as BVH defines), angles in degrees.
MotionRead parseBvh(std::string_view text, const std::string& path);

} // namespace slerpviz
