// The ranges a scene's numbers must lie in, written once: the scene file's loader, the command
// line of every command and the panels check the same rules. Each check returns what is wrong
// ("must be in [-89, 89]"), empty when the value is fine; the caller names the field or flag.
#pragma once

#include "scene.hpp"

#include <string>

namespace slerpviz {

// Key times in seconds: finite, |t| <= kMaxKeyTime, each at least kMinKeyGap after the one
// before. The gap keeps every segment wider than the 1e-6 s differences that measure omega, so
// that each segment is sampled inside itself (and wider than rounding: [0, 5e-324, 1e-323] or
// [1e15, 1e15 + 0.2] are refused, not drawn as NaN). The key editor keeps the same rules.
inline constexpr double kMaxKeyTime = 1e6;
inline constexpr double kMinKeyGap = 1e-3;
// duration_s / --duration: 0 (none), or in [kMinDuration, kMaxDuration] seconds.
inline constexpr double kMinDuration = 1e-3, kMaxDuration = 1e6;
inline constexpr double kMaxYawDeg = 1e6; // orbiting adds up; past this float precision is gone

// A number in a message as typed: where 15 digits read back the same double ("0.1", not
// "0.10000000000000001"), else all 17 ("1.5000001" stays itself, never "1.5").
std::string numberText(double v);

std::string checkKeyTime(double t);
std::string checkKeyGap(double previous, double t);
std::string checkDuration(double seconds);
std::string checkYaw(double deg);
std::string checkPitch(double deg);
std::string checkDistance(double d);
std::string checkFov(double deg);
std::string checkUiScale(double s);
std::string checkPlaySpeed(double s);
std::string checkTicks(long long n);
std::string checkStrip(long long n); // 0 .. kMaxStrip

} // namespace slerpviz
