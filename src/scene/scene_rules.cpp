#include "scene_rules.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace slerpviz {

std::string numberText(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.15g", v);
    if (std::strtod(buf, nullptr) != v) std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}

namespace {

std::string num(double v) { return numberText(v); }

std::string inRange(double v, double lo, double hi, const char* range) {
    if (!std::isfinite(v)) return "must be a finite number";
    if (!(v >= lo && v <= hi)) return std::string("must be in ") + range + " (got " + num(v) + ")";
    return {};
}

} // namespace

std::string checkKeyTime(double t) { return inRange(t, -kMaxKeyTime, kMaxKeyTime, "[-1e6, 1e6] s"); }

std::string checkKeyGap(double previous, double t) {
    if (!(t > previous)) return "times out of order: " + num(t) + " is not after the previous key's " + num(previous);
    if (!(t - previous >= kMinKeyGap))
        return "too close to the previous key's " + num(previous) + " (keys must be at least 0.001 s apart)";
    return {};
}

std::string checkDuration(double seconds) {
    if (!std::isfinite(seconds)) return "must be a finite number";
    if (seconds == 0.0) return {};
    return inRange(seconds, kMinDuration, kMaxDuration, "[0.001, 1e6] s, or 0 for none");
}

std::string checkYaw(double deg) { return inRange(deg, -kMaxYawDeg, kMaxYawDeg, "[-1e6, 1e6]"); }
std::string checkPitch(double deg) { return inRange(deg, -89.0, 89.0, "[-89, 89]"); }
std::string checkDistance(double d) { return inRange(d, 1.5, 100.0, "[1.5, 100]"); }
std::string checkFov(double deg) { return inRange(deg, 5.0, 120.0, "[5, 120]"); }
std::string checkUiScale(double s) { return inRange(s, 0.5, 4.0, "[0.5, 4]"); }

std::string checkPlaySpeed(double s) {
    if (!std::isfinite(s)) return "must be a finite number";
    if (!(s > 0.0 && s <= 100.0)) return "must be in (0, 100] (got " + num(s) + ")";
    return {};
}

std::string checkTicks(long long n) {
    if (n < 0 || n > kMaxTicks)
        return "must be an integer from 0 to " + std::to_string(kMaxTicks) + " (got " + std::to_string(n) + ")";
    return {};
}

std::string checkStrip(long long n) {
    if (n < 0 || n > kMaxStrip) return "must be an integer from 0 to 12 (got " + std::to_string(n) + ")";
    return {};
}

} // namespace slerpviz
