// Orientation of the object for a scene: the two-key case and sequences share one path.
#include "scene.hpp"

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

Quatd orientationAt(const SceneState& s, Method m, double h) {
    SequenceOptions opt;
    opt.method = m;
    opt.kind = s.isTwoKey() ? SequenceMethod::Piecewise : s.sequenceKind;
    opt.signAlign = s.signAlign;
    opt.interp = s.interpOptions();
    if (s.isTwoKey()) {
        // h is the lesson's parameter directly (times of p, q are 0 and 1 by construction);
        // no sign alignment here: the path option alone decides the arc.
        const double t0 = s.tMin(), t1 = s.tMax();
        return interpolate(m, s.p(), s.q(), (h - t0) / (t1 - t0), opt.interp);
    }
    return evaluateSequence(s.sequence, h, opt);
}

} // namespace slerpviz
