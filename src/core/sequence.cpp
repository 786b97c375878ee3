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

// Why this s_i. With X = log(q_i^-1 s_i), SQUAD's derivative in its local h, as q^-1 dq/dh, is
// a + 2X leaving key i (segment i at h = 0) and -b - 2X arriving (segment i-1 at h = 1): there
// the outer weight 2h(1-h) is 0 with slope +-2, so only the key-to-key slerp, whose log is a or
// -b, and the pull towards s_i contribute. t = t_0 + d h, so d/dt = (1/d) d/dh: C^1 in time needs
// (a + 2X) / dNext = (-b - 2X) / dPrev, i.e. X = -(dPrev a + dNext b) / (2 (dPrev + dNext)):
// Kochanek-Bartels' scaling of the uniform tangent (a - b) / 2 by 2 d / (dPrev + dNext) on each
// side. As the two h-tangents always sum to a - b, no other single s_i is C^1. Written as the
// uniform exponent plus a term in r = (dPrev - dNext) / (dPrev + dNext), so that keys whose
// even spacing was lost to rounding (times in 0.1 s steps) stay within rounding of it.
Quatd squadControl(const Quatd& prev, const Quatd& cur, const Quatd& next, double dPrev,
                   double dNext) {
    // Even spacing keeps Shoemake's bits (r = 0 could still flip the sign of a zero component);
    // durations outside the precondition get a defined result, not NaN.
    if (dPrev == dNext || !(dPrev > 0.0) || !(dNext > 0.0)) return squadControl(prev, cur, next);
    const Quatd inv = glm::conjugate(cur);
    const Quatd a = quatLog(inv * next);
    const Quatd b = quatLog(inv * prev);
    // r from the shorter over the longer, k in [0, 1], so that neither the sum nor a ratio of
    // durations can overflow (1e308 s, or 1e-300 s beside 1e10 s); |r| <= 1.
    const double k = std::min(dPrev, dNext) / std::max(dPrev, dNext);
    const double r = std::copysign((1.0 - k) / (1.0 + k), dPrev - dNext);
    return cur * quatExp((a + b + (a - b) * r) * -0.25);
}

SegmentAt segmentAt(const std::vector<Keyframe>& keys, double t) {
    SegmentAt seg;
    // Segment i starts at key i, so i counts the keys 1 .. n-2 at or before t; extrapolation
    // beyond the ends uses the end segments. The comparison is !(t >= time), not t < time, so
    // that a NaN t gives segment 0 (as the linear scan this replaced did) and not the last.
    const auto first = keys.begin() + 1, last = keys.end() - 1;
    const auto after = std::upper_bound(first, last, t, [](double v, const Keyframe& k) {
        return !(v >= k.time);
    });
    const size_t i = size_t(after - first);
    seg.index = int(i);
    const double t0 = keys[i].time, t1 = keys[i + 1].time;
    seg.h = (t - t0) / (t1 - t0);
    return seg;
}

namespace {

// Key i's control point, scaled to the two segments' durations. An end key stands in for its
// missing outer neighbour and keeps Shoemake's uniform control: with no segment beyond it there
// is no speed to match, so the end tangents are as they always were.
Quatd controlAt(const std::vector<Keyframe>& keys, size_t i) {
    const Quatd& cur = keys[i].q;
    if (i == 0 || i + 1 == keys.size()) {
        const Quatd& prev = i > 0 ? keys[i - 1].q : cur;
        const Quatd& next = i + 1 < keys.size() ? keys[i + 1].q : cur;
        return squadControl(prev, cur, next);
    }
    return squadControl(keys[i - 1].q, cur, keys[i + 1].q, keys[i].time - keys[i - 1].time,
                        keys[i + 1].time - keys[i].time);
}

// keys sign-aligned already (when enabled); control: one per key, or empty for a one-off
// evaluation, which computes only the two it needs rather than all n.
Quatd evaluateAligned(const std::vector<Keyframe>& keys, const std::vector<Quatd>& control,
                      double t, const SequenceOptions& opt) {
    const SegmentAt seg = segmentAt(keys, t);
    const size_t i = size_t(seg.index);
    const Quatd& a = keys[i].q;
    const Quatd& b = keys[i + 1].q;
    if (opt.kind == SequenceMethod::Piecewise) return interpolate(opt.method, a, b, seg.h, opt.interp);
    // SQUAD: slerp(slerp(a, b, h), slerp(sa, sb, h), 2h(1-h)), inner slerps as given: the keys
    // were sign-aligned already (when enabled) and the control points sit beside their keys.
    const Quatd sa = control.empty() ? controlAt(keys, i) : control[i];
    const Quatd sb = control.empty() ? controlAt(keys, i + 1) : control[i + 1];
    const double h = seg.h;
    return slerpSin(slerpSin(a, b, h), slerpSin(sa, sb, h), 2.0 * h * (1.0 - h));
}

double speedAligned(const std::vector<Keyframe>& keys, const std::vector<Quatd>& control,
                    const SequenceOptions& opt, double t, int side) {
    // One-sided difference inside the segment on that side: keys are where piecewise methods
    // change their derivative, so a central difference across a key would average the jump away.
    constexpr double d = 1e-6;
    auto unit = [](const Quatd& q) { return safeNormalize(q).value_or(q); };
    const double t2 = t + (side >= 0 ? d : -d);
    // Keep both points in one segment: evaluate at t from the chosen side.
    const double tin = t + (side >= 0 ? 1e-12 : -1e-12);
    const Quatd a = unit(evaluateAligned(keys, control, tin, opt));
    const Quatd b = unit(evaluateAligned(keys, control, t2, opt));
    // Divide by the separation actually sampled (d - 1e-12), not d: that was a 1e-6 relative bias.
    return rotationAngleBetween(a, b) / std::abs(t2 - tin);
}

} // namespace

Quatd evaluateSequence(const Sequence& s, double t, const SequenceOptions& opt) {
    return evaluateAligned(alignedKeys(s, opt.signAlign), {}, t, opt);
}

double sequenceSpeed(const Sequence& s, const SequenceOptions& opt, double t, int side) {
    return speedAligned(alignedKeys(s, opt.signAlign), {}, opt, t, side);
}

std::vector<SequenceSample> sampleSequence(const Sequence& s, const SequenceOptions& opt,
                                           int steps) {
    return PreparedSequence(s, opt).sample(steps);
}

PreparedSequence::PreparedSequence(const Sequence& s, const SequenceOptions& opt)
    : opt_(opt), keys_(alignedKeys(s, opt.signAlign)) {
    if (opt_.kind != SequenceMethod::Squad) return;
    control_.reserve(keys_.size());
    for (size_t i = 0; i < keys_.size(); ++i) control_.push_back(controlAt(keys_, i));
}

Quatd PreparedSequence::evaluate(double t) const {
    return evaluateAligned(keys_, control_, t, opt_);
}

double PreparedSequence::speed(double t, int side) const {
    return speedAligned(keys_, control_, opt_, t, side);
}

std::vector<SequenceSample> PreparedSequence::sample(int steps) const {
    steps = std::max(1, steps);
    const double t0 = keys_.front().time, t1 = keys_.back().time;
    std::vector<SequenceSample> out;
    out.reserve(size_t(steps) + 1);
    for (int i = 0; i <= steps; ++i) {
        SequenceSample ss;
        ss.time = t0 + (t1 - t0) * double(i) / steps;
        ss.q = evaluate(ss.time);
        ss.angleFromFirst =
            rotationAngleBetween(keys_.front().q, safeNormalize(ss.q).value_or(ss.q));
        // At the last sample look back, elsewhere forward.
        ss.omega = speed(ss.time, i == steps ? -1 : +1);
        out.push_back(ss);
    }
    return out;
}

} // namespace slerpviz
