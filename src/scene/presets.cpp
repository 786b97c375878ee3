// The lesson's prepared scenes. Each preset starts from the default SceneState (so camera, UI
// scale and the like keep their defaults) and sets keys, methods, path and h.
#include "presets.hpp"

#include <array>

namespace slerpviz {

namespace {

struct PresetInfo {
    const char* name;
    const char* hint;
};

constexpr std::array<PresetInfo, kPresetCount> kPresets{{
    {"LERP/SLERP, 90 deg",
     "Equal steps of h: SLERP's ticks are evenly spaced, LERP's bunch at the ends."},
    {"LERP/SLERP, 170 deg",
     "Near 180 deg the raw LERP shrinks towards 0 mid-way and its speed peaks in the middle."},
    {"keys 1 deg apart",
     "All methods agree when p and q are close: the difference only shows for large angles."},
    {"q vs -q: long way",
     "q is given with p.q < 0 and used as given: a 300 deg turn instead of the 60 deg short arc."},
    {"p.q = 0 (180 deg)",
     "cos Omega = 0: Omega = 90 deg, a 180 deg rotation; LERP's norm dips to 1/sqrt 2."},
    {"axes differ: form 5",
     "p^(1-h) q^h is not SLERP when p and q do not commute (pq != qp)."},
    {"same axis: form 5",
     "30 and 150 deg about z: one axis, logs the same way, angles within 180 deg, so all five forms give SLERP here (one axis alone is not enough: see Equivalence)."},
    {"homework: r^h",
     "SLERP = p (p^-1 q)^h: r = p^-1 q, and r^h by the closed form (cos(h theta/2), u sin(h theta/2))."},
    {"Euler LERP",
     "Lerping Euler angles gives neither a great circle nor a constant speed."},
}};

SceneState twoKeys(const Quatd& p, const Quatd& q, std::vector<Method> methods) {
    SceneState s;
    s.sequence.keys = {{0.0, p}, {1.0, q}};
    s.methods = std::move(methods);
    s.h = 0.35;
    s.selectedKey = 1;
    return s;
}

} // namespace

SceneState presetScene(int index) {
    const Quatd id{1, 0, 0, 0};
    switch (index) {
    case 0: return twoKeys(id, fromAxisAngleDeg({0, 0, 1}, 90.0), {Method::Slerp, Method::Lerp});
    case 1:
        return twoKeys(id, fromAxisAngleDeg({0.3, 0.2, 1.0}, 170.0), {Method::Slerp, Method::Lerp});
    case 2:
        return twoKeys(id, fromAxisAngleDeg({0, 0, 1}, 1.0),
                       {Method::Slerp, Method::Nlerp, Method::Lerp});
    case 3: {
        SceneState s = twoKeys(id, -fromAxisAngleDeg({0, 0, 1}, 60.0), {Method::Slerp, Method::Nlerp});
        s.path = Path::AsGiven;
        return s;
    }
    case 4:
        return twoKeys(id, fromAxisAngleDeg({1, 0, 0}, 180.0), {Method::Slerp, Method::Lerp});
    case 5: {
        SceneState s = twoKeys(fromAxisAngleDeg({1, 0, 0}, 90.0), fromAxisAngleDeg({0, 1, 0}, 90.0),
                               {Method::Slerp, Method::Form5});
        s.traceAxis = {0, 0, 1};
        return s;
    }
    case 6:
        return twoKeys(fromAxisAngleDeg({0, 0, 1}, 30.0), fromAxisAngleDeg({0, 0, 1}, 150.0),
                       {Method::Slerp, Method::Form5});
    case 7:
        return twoKeys(fromAxisAngleDeg({1, 1, 0}, 40.0), fromAxisAngleDeg({0, 1, 1}, 130.0),
                       {Method::Slerp, Method::Form1, Method::Form3});
    case 8: {
        const double d = M_PI / 180.0;
        SceneState s = twoKeys(id, fromEuler(Vec3d(90.0 * d, 60.0 * d, 45.0 * d), EulerOrder::XYZ),
                               {Method::Slerp, Method::EulerLerp});
        return s;
    }
    default: return SceneState{};
    }
}

const char* presetName(int index) {
    return index >= 0 && index < kPresetCount ? kPresets[size_t(index)].name : "";
}

const char* presetHint(int index) {
    return index >= 0 && index < kPresetCount ? kPresets[size_t(index)].hint : "";
}

} // namespace slerpviz
