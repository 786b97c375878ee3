// Keyframe sequences: validation, sign alignment, piecewise methods and SQUAD.
#include "sequence.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace slerpviz {

std::string validateSequence(const Sequence& s) {
    if (s.keys.size() < 2) return "a sequence needs at least 2 keys";
    char buf[160];
    for (size_t i = 0; i < s.keys.size(); ++i) {
        const Keyframe& k = s.keys[i];
        if (!std::isfinite(k.time)) {
            std::snprintf(buf, sizeof buf, "key %zu: time is not a finite number", i + 1);
            return buf;
        }
        if (!isFinite(k.q) || std::abs(norm4(k.q) - 1.0) > 1e-6) {
            std::snprintf(buf, sizeof buf, "key %zu: quaternion is not unit length", i + 1);
            return buf;
        }
        if (i > 0 && !(k.time > s.keys[i - 1].time)) {
            std::snprintf(buf, sizeof buf, "key %zu: time %g is not after key %zu's time %g",
                          i + 1, k.time, i, s.keys[i - 1].time);
            return buf;
        }
    }
    return {};
}

std::vector<Keyframe> alignedKeys(const Sequence& s, bool signAlign) {
    std::vector<Keyframe> keys = s.keys;
    if (!signAlign) return keys;
    for (size_t i = 1; i < keys.size(); ++i)
        if (dot4(keys[i - 1].q, keys[i].q) < 0.0) keys[i].q = -keys[i].q;
    return keys;
}

Quatd squadControl(const Quatd& prev, const Quatd& cur, const Quatd& next) {
    const Quatd inv = glm::conjugate(cur);
    const Quatd a = quatLog(inv * next);
    const Quatd b = quatLog(inv * prev);
    return cur * quatExp((a + b) * -0.25);
}

SegmentAt segmentAt(const std::vector<Keyframe>& keys, double t) {
    SegmentAt seg;
    const int last = int(keys.size()) - 2;
    // Extrapolation beyond the ends uses the end segments.
    int i = 0;
    while (i < last && t >= keys[size_t(i) + 1].time) ++i;
    seg.index = i;
    const double t0 = keys[size_t(i)].time, t1 = keys[size_t(i) + 1].time;
    seg.h = (t - t0) / (t1 - t0);
    return seg;
}

namespace {

Quatd evaluateAligned(const std::vector<Keyframe>& keys, double t, const SequenceOptions& opt) {
    const SegmentAt seg = segmentAt(keys, t);
    const size_t i = size_t(seg.index);
    const Quatd& a = keys[i].q;
    const Quatd& b = keys[i + 1].q;
    if (opt.kind == SequenceMethod::Piecewise) return interpolate(opt.method, a, b, seg.h, opt.interp);
    // SQUAD: slerp(slerp(a, b, h), slerp(sa, sb, h), 2h(1-h)), inner slerps as given: the keys
    // were sign-aligned already (when enabled) and the control points sit beside their keys.
    const Quatd& prev = i > 0 ? keys[i - 1].q : a;
    const Quatd& next = i + 2 < keys.size() ? keys[i + 2].q : b;
    const Quatd sa = squadControl(prev, a, b);
    const Quatd sb = squadControl(a, b, next);
    const double h = seg.h;
    return slerpSin(slerpSin(a, b, h), slerpSin(sa, sb, h), 2.0 * h * (1.0 - h));
}

} // namespace

Quatd evaluateSequence(const Sequence& s, double t, const SequenceOptions& opt) {
    return evaluateAligned(alignedKeys(s, opt.signAlign), t, opt);
}

double sequenceSpeed(const Sequence& s, const SequenceOptions& opt, double t, int side) {
    // One-sided difference inside the segment on that side: keys are where piecewise methods
    // change their derivative, so a central difference across a key would average the jump away.
    constexpr double d = 1e-6;
    const std::vector<Keyframe> keys = alignedKeys(s, opt.signAlign);
    auto unit = [](const Quatd& q) { return safeNormalize(q).value_or(q); };
    const double t2 = t + (side >= 0 ? d : -d);
    // Keep both points in one segment: evaluate at t from the chosen side.
    const double tin = t + (side >= 0 ? 1e-12 : -1e-12);
    const Quatd a = unit(evaluateAligned(keys, tin, opt));
    const Quatd b = unit(evaluateAligned(keys, t2, opt));
    // Divide by the separation actually sampled (d - 1e-12), not d: that was a 1e-6 relative bias.
    return rotationAngleBetween(a, b) / std::abs(t2 - tin);
}

std::vector<SequenceSample> sampleSequence(const Sequence& s, const SequenceOptions& opt,
                                           int steps) {
    steps = std::max(1, steps);
    const std::vector<Keyframe> keys = alignedKeys(s, opt.signAlign);
    const double t0 = keys.front().time, t1 = keys.back().time;
    std::vector<SequenceSample> out;
    out.reserve(size_t(steps) + 1);
    for (int i = 0; i <= steps; ++i) {
        SequenceSample ss;
        ss.time = t0 + (t1 - t0) * double(i) / steps;
        ss.q = evaluateAligned(keys, ss.time, opt);
        ss.angleFromFirst =
            rotationAngleBetween(keys.front().q, safeNormalize(ss.q).value_or(ss.q));
        // At the last sample look back, elsewhere forward.
        ss.omega = sequenceSpeed(s, opt, ss.time, i == steps ? -1 : +1);
        out.push_back(ss);
    }
    return out;
}

} // namespace slerpviz
