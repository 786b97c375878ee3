// Steps of buildFrame() shared by frame.cpp and s3_view.cpp (not part of the render module's
// interface): the h values every view samples at, the rules the scene, the graph and the S^3 view
// share, and the S^3 view itself. No GL here.
#pragma once

#include "frame.hpp"
#include "palette.hpp"

#include <optional>
#include <vector>

namespace slerpviz::frame_detail {

inline glm::vec3 toVec3f(const Vec3d& v) {
    return {float(v.x), float(v.y), float(v.z)};
}

inline glm::vec4 towardsWhite(glm::vec4 c, float t) {
    return {c.r + (1.0f - c.r) * t, c.g + (1.0f - c.g) * t, c.b + (1.0f - c.b) * t, c.a};
}

// steps + 1 equal steps of h from h0 to h1, both included.
std::vector<double> hValues(double h0, double h1, int steps);

// Where a trace samples q(h): over the whole h range (hRange), kTraceSteps intervals for two
// keys; for sequences as many a segment, up to kMaxTraceSteps and up to kSamplesPerPx a pixel of
// a great circle in an image heightPx high. The S^2 trace and the S^3 path share it, so that
// they show the same samples.
std::vector<double> traceHValues(const SceneState& s, int heightPx);

// Samples a plot's curve may have over a plot widthPx wide (kSamplesPerPx a pixel; at least
// kGraphSteps).
int plotSampleBudget(float widthPx);

// The span the ticks mark, in h (time for sequences): [0, 1] for two keys, also when
// extrapolating (a tick is a share of the way from p to q, wherever the trace runs on), the key
// times otherwise. The strip's columns span it too.
struct TickSpan {
    double h0 = 0.0, h1 = 1.0;
};
TickSpan tickSpan(const SceneState& s);

// The h of each tick, on the S^2 traces and on the S^3 view alike: s.ticks equal steps over
// tickSpan, both ends included; up to 1000 steps; none for 0 (the scene's "no tick marks").
std::vector<double> tickHValues(const SceneState& s);

// What is drawn thin and dashed beside the scene's own curves, as a scene for SLERP: under SQUAD
// piecewise SLERP through the same keys (the steps SQUAD smooths); for two keys with p.q < 0 SLERP
// along the other arc (q vs -q: both arcs and both speeds at once). nullopt: none. name, when not
// null, receives the reference's legend text.
std::optional<SceneState> referenceScene(const SceneState& s, const char** name);

// A method's colour: the method's own, or SQUAD's for a SQUAD sequence.
glm::vec4 curveColor(const SceneState& s, Method m);

// The unit sphere's latitude and longitude lines (the S^2 scene's grid and the S^3 view's
// reference sphere alike), lines of 1 px at 720 px.
std::vector<Polyline> sphereGridLines(const ThemePalette& pal, float pxScale);

// The S^3 view (FrameData::s3) in the layout's room, with its labels and notes in f.overlay;
// nothing when the layout has no room for it. s3_view.cpp.
// Whether two centred labels' boxes come closer than a fifth of their size (s3_view.cpp).
bool labelsTouch(const TextItem& a, const TextItem& b);
// Key labels kept off each other: each one that touches a label before it is moved away from
// that one, a fifth of its size at a time, staying inside room (s3_view.cpp).
void separateKeyLabels(std::vector<TextItem>& labels, const RectPx& room);

void addS3View(FrameData& f, const SceneState& s, const FrameLayout& lay);

} // namespace slerpviz::frame_detail
