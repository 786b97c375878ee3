// The lesson's prepared scenes. Each preset starts from the default SceneState (UI scale and the
// like keep their defaults) and sets keys, methods, path, h, the traced axis and a camera that
// faces the midpoint of its first method's trace (dot with the eye direction > 0.5). The numbers
// in the hints are what the core computes: tests/core/presets_test.cpp recomputes each one.
#include "presets.hpp"

#include <array>
#include <cmath>

namespace slerpviz {

namespace {

struct PresetInfo {
    const char* name;
    const char* hint;
};

// Speed ratios are NLERP's (raw LERP has its direction): max/min of omega over h is
// 1/cos^2(theta/4) on the short arc, so 1.17 at 90 deg and at most 2 (180 deg). Key 1's hint
// stays within two lines of the controls panel: a third pushes the File section's buttons out of
// view at 1600x900 (tests/app/ui_panels_test.cpp, SaveAndLoadButtons...).
constexpr std::array<PresetInfo, kPresetCount> kPresets{{
    {"LERP/SLERP, 90 deg",
     "SLERP's ticks are evenly spaced; at 90 deg LERP's barely bunch at the ends "
     "(fastest/slowest = 1.17)."},
    {"LERP/SLERP, 170 deg",
     "At 170 deg LERP's ticks bunch at the ends (fastest/slowest = 1.84): its speed peaks mid-way, "
     "where the raw LERP's norm dips to 0.737 (cos 42.5 deg; never below 0.707 on the short arc)."},
    {"keys 1 deg apart",
     "All methods agree when p and q are close: at 1 deg NLERP stays within 1.2e-6 deg of SLERP; "
     "the difference only shows for large angles."},
    {"q vs -q: long way",
     "q is given with p.q < 0 and used as given: a 300 deg turn instead of the 60 deg short arc; "
     "NLERP rushes through the middle (fastest/slowest = 14.93)."},
    {"p.q = 0 (180 deg)",
     "cos Omega = 0: Omega = 90 deg, a 180 deg rotation; LERP's norm dips to 1/sqrt 2 = 0.707 and "
     "its ticks bunch at the ends (fastest/slowest = 2.00). Traced: (x+y)/sqrt 2, 45 deg off the "
     "turn axis x."},
    {"axes differ: form 5",
     "pq != qp: form 5's tip strays by up to 12.2 deg from SLERP's on S\xC2\xB2; on S\xC2\xB3 it bends: "
     "curvature 1.41 (SLERP's: 1.00)."},
    {"same axis: form 5",
     "30 and 150 deg about z: one axis, logs the same way, angles within 180 deg, so all five "
     "forms give SLERP here (one axis alone is not enough: see Equivalence)."},
    {"homework: r^h",
     "SLERP = p (p^-1 q)^h: r = p^-1 q (here theta = 113.0 deg). Work out r^h in closed form; "
     "the Homework tab checks it."},
    {"Euler LERP",
     "Lerping Euler angles (XYZ) leaves SLERP's path: its tip strays up to 11.0 deg from SLERP's "
     "arc, and its speed is not constant (fastest/slowest = 1.23)."},
}};

SceneState twoKeys(const Quatd& p, const Quatd& q, std::vector<Method> methods) {
    SceneState s;
    s.sequence.keys = {{0.0, p}, {1.0, q}};
    s.methods = std::move(methods);
    s.h = 0.35;
    s.selectedKey = 1;
    return s;
}

// Yaw and pitch put the eye towards the trace's midpoint (see the list in presetScene); distance
// and field of view are the defaults, so the sphere keeps its size from preset to preset.
SceneState withCamera(SceneState s, double yawDeg, double pitchDeg) {
    s.camera.yawDeg = yawDeg;
    s.camera.pitchDeg = pitchDeg;
    s.camera.distance = CameraState{}.distance;
    s.camera.fovYDeg = CameraState{}.fovYDeg;
    return s;
}

} // namespace

// Cameras, by key: the yaw/pitch of the first trace's midpoint (the traced axis turned by SLERP
// at h = 1/2) -> the camera's, pitch raised where that shows the arc's shape better:
//   1: 45/0 -> 45/30   2: 81/3 -> 25/25 (dot 0.53: facing the midpoint of this 146 deg arc puts
//   both ends and their ghosts under the panels)   3: 0/0 -> 10/25   4: -150/0 -> -150/50 (300 deg
//   round: its far part cannot face the eye)   5: 0/45 -> 10/30   6: -45/20 -> -45/20
//   7: 90/0 -> 90/30   8: 10/27 -> 15/35   9: 38/10 -> 30/25.
SceneState presetScene(int index) {
    const Quatd id{1, 0, 0, 0};
    switch (index) {
    case 0:
        return withCamera(
            twoKeys(id, fromAxisAngleDeg({0, 0, 1}, 90.0), {Method::Slerp, Method::Lerp}), 45.0,
            30.0);
    case 1:
        return withCamera(
            twoKeys(id, fromAxisAngleDeg({0.3, 0.2, 1.0}, 170.0), {Method::Slerp, Method::Lerp}),
            25.0, 25.0);
    case 2:
        return withCamera(twoKeys(id, fromAxisAngleDeg({0, 0, 1}, 1.0),
                                  {Method::Slerp, Method::Nlerp, Method::Lerp}),
                          10.0, 25.0);
    case 3: {
        SceneState s =
            twoKeys(id, -fromAxisAngleDeg({0, 0, 1}, 60.0), {Method::Slerp, Method::Nlerp});
        s.path = Path::AsGiven;
        return withCamera(s, -150.0, 50.0);
    }
    case 4: {
        SceneState s =
            twoKeys(id, fromAxisAngleDeg({1, 0, 0}, 180.0), {Method::Slerp, Method::Lerp});
        // Not x: that is the turn axis, whose tip stays put. Not y or z either: their half circle
        // ends at antipodes, one of which is always on the far side.
        s.traceAxis = {M_SQRT1_2, M_SQRT1_2, 0.0};
        return withCamera(s, 10.0, 30.0);
    }
    case 5: {
        SceneState s = twoKeys(fromAxisAngleDeg({1, 0, 0}, 90.0), fromAxisAngleDeg({0, 1, 0}, 90.0),
                               {Method::Slerp, Method::Form5});
        s.traceAxis = {0, 0, 1};
        return withCamera(s, -45.0, 20.0);
    }
    case 6:
        return withCamera(twoKeys(fromAxisAngleDeg({0, 0, 1}, 30.0),
                                  fromAxisAngleDeg({0, 0, 1}, 150.0),
                                  {Method::Slerp, Method::Form5}),
                          90.0, 30.0);
    case 7: {
        SceneState s =
            twoKeys(fromAxisAngleDeg({1, 1, 0}, 40.0), fromAxisAngleDeg({0, 1, 1}, 130.0),
                    {Method::Slerp, Method::Form1, Method::Form3});
        // z, not x: x's trace runs below the equator (midpoint 42 deg down), seen only from below.
        s.traceAxis = {0, 0, 1};
        return withCamera(s, 15.0, 35.0);
    }
    case 8: {
        const double d = M_PI / 180.0;
        SceneState s = twoKeys(id, fromEuler(Vec3d(90.0 * d, 60.0 * d, 45.0 * d), EulerOrder::XYZ),
                               {Method::Slerp, Method::EulerLerp});
        return withCamera(s, 30.0, 25.0);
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
