// Orientation of the object for a scene: the two-key case and sequences share one path.
#include "scene.hpp"

#include <glm/geometric.hpp>

#include <cmath>

namespace slerpviz {

void hRange(const SceneState& s, double& hMin, double& hMax) {
    if (s.isTwoKey()) {
        hMin = s.extrapolate ? -0.5 : 0.0;
        hMax = s.extrapolate ? 1.5 : 1.0;
    } else {
        hMin = s.tMin();
        hMax = s.tMax();
    }
}

bool isSquad(const SceneState& s) { return !s.isTwoKey() && s.sequenceKind == SequenceMethod::Squad; }

std::vector<Method> shownMethods(const SceneState& s) {
    if (!isSquad(s)) return s.methods;
    if (s.methods.empty()) return {};
    return {s.methods.front()};
}

SpeedUnit speedUnit(const SceneState& s) {
    constexpr double kDeg = 180.0 / M_PI;
    if (!s.isTwoKey()) return {kDeg, "deg/s"};
    if (s.durationSec > 0.0) return {kDeg / s.durationSec, "deg/s"};
    return {};
}

Vec3d unitTraceAxis(const SceneState& s) {
    const double n = glm::length(s.traceAxis);
    if (!(n > 1e-12) || !std::isfinite(n)) return {1, 0, 0};
    return s.traceAxis / n;
}

SequenceOptions sequenceOptions(const SceneState& s, Method m) {
    SequenceOptions opt;
    opt.method = m;
    opt.kind = s.isTwoKey() ? SequenceMethod::Piecewise : s.sequenceKind;
    opt.signAlign = s.signAlign;
    opt.interp = s.interpOptions();
    return opt;
}

namespace {

// h is the lesson's parameter directly (times of p, q are 0 and 1 by construction); no sign
// alignment here: the path option alone decides the arc.
Quatd twoKeyAt(Method m, const Quatd& p, const Quatd& q, double t0, double t1, double h,
               const InterpOptions& interp) {
    return interpolate(m, p, q, (h - t0) / (t1 - t0), interp);
}

} // namespace

Quatd orientationAt(const SceneState& s, Method m, double h) {
    const SequenceOptions opt = sequenceOptions(s, m);
    if (s.isTwoKey()) return twoKeyAt(m, s.p(), s.q(), s.tMin(), s.tMax(), h, opt.interp);
    return evaluateSequence(s.sequence, h, opt);
}

PreparedOrientation::PreparedOrientation(const SceneState& s, Method m)
    : method_(m), interp_(s.interpOptions()), p_(s.p()), q_(s.q()), t0_(s.tMin()), t1_(s.tMax()) {
    if (!s.isTwoKey()) sequence_.emplace(s.sequence, sequenceOptions(s, m));
}

Quatd PreparedOrientation::at(double h) const {
    if (sequence_) return sequence_->evaluate(h);
    return twoKeyAt(method_, p_, q_, t0_, t1_, h, interp_);
}

} // namespace slerpviz
