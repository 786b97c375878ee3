// Keyframe reduction (see reduction.hpp). The rebuilt curves are core's: piecewise methods and
// SQUAD through PreparedSequence over the kept keys, so that a motion's SLERP is the lesson's.
#include "reduction.hpp"

#include "core/interpolate.hpp"
#include "core/sequence.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

namespace slerpviz {

const char* motionMethodName(MotionMethod m) {
    switch (m) {
    case MotionMethod::Lerp: return "lerp";
    case MotionMethod::Nlerp: return "nlerp";
    case MotionMethod::Slerp: return "slerp";
    case MotionMethod::Squad: return "squad";
    case MotionMethod::Euler: return "euler";
    }
    return "";
}

std::optional<MotionMethod> parseMotionMethod(std::string_view name) {
    std::string lower(name);
    std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    for (MotionMethod m : kMotionMethods)
        if (lower == motionMethodName(m)) return m;
    return std::nullopt;
}

bool methodApplies(const Motion& motion, MotionMethod m) {
    return m != MotionMethod::Euler || motion.format == MotionFormat::Bvh;
}

double rotationErrorDeg(const Quatd& captured, const Quatd& rebuilt) {
    const Quatd a = safeNormalize(captured).value_or(captured);
    const Quatd b = safeNormalize(rebuilt).value_or(rebuilt);
    return rotationAngleBetween(a, b) * (180.0 / M_PI);
}

std::vector<int> keysEvery(int frames, int n) {
    std::vector<int> keys;
    for (long long f = 0; f < frames - 1; f += n) keys.push_back(int(f));
    keys.push_back(frames - 1);
    return keys;
}

namespace {

Sequence sequenceOf(const Motion& motion, const Joint& j, const std::vector<int>& keys) {
    Sequence s;
    s.keys.reserve(keys.size());
    for (int k : keys) s.keys.push_back({motion.timeOf(k), j.rotations[size_t(k)]});
    return s;
}

SequenceOptions optionsFor(MotionMethod m) {
    SequenceOptions o;
    o.interp.path = Path::Shortest;
    switch (m) {
    case MotionMethod::Lerp: o.method = Method::Lerp; break;
    case MotionMethod::Nlerp: o.method = Method::Nlerp; break;
    case MotionMethod::Squad: o.kind = SequenceMethod::Squad; break;
    default: o.method = Method::Slerp; break;
    }
    return o;
}

// Euler LERP of the file's channels between keys a and b, at frame f.
Quatd eulerAt(const Motion& motion, const Joint& j, int a, int b, int f) {
    const size_t k = j.rotationAxes.size();
    double deg[6] = {};
    const double h = (motion.timeOf(f) - motion.timeOf(a)) / (motion.timeOf(b) - motion.timeOf(a));
    for (size_t c = 0; c < k; ++c) {
        const double va = j.eulerDeg[size_t(a) * k + c], vb = j.eulerDeg[size_t(b) * k + c];
        deg[c] = (1.0 - h) * va + h * vb;
    }
    return composeChannels(j.rotationAxes, deg);
}

// The largest error over frames a..b (exclusive) of one method's segment: piecewise methods and
// Euler see keys a and b alone; SQUAD also the key before a (prev, or -1) and a guessed next.
bool segmentWithin(const Motion& motion, const Joint& j, MotionMethod m, int prev, int a, int b, double tol) {
    const int last = motion.frames - 1;
    if (m == MotionMethod::Euler) {
        for (int f = a + 1; f < b; ++f)
            if (rotationErrorDeg(j.rotations[size_t(f)], eulerAt(motion, j, a, b, f)) > tol) return false;
        return true;
    }
    std::vector<int> keys;
    if (m == MotionMethod::Squad && prev >= 0) keys.push_back(prev);
    keys.push_back(a);
    keys.push_back(b);
    if (m == MotionMethod::Squad && b < last) keys.push_back(std::min(last, b + (b - a)));
    const PreparedSequence seq(sequenceOf(motion, j, keys), optionsFor(m));
    for (int f = a + 1; f < b; ++f)
        if (rotationErrorDeg(j.rotations[size_t(f)], seq.evaluate(motion.timeOf(f))) > tol) return false;
    return true;
}

} // namespace

std::vector<Quatd> rebuildJoint(const Motion& motion, int joint, const std::vector<int>& keys, MotionMethod m) {
    const Joint& j = motion.joints[size_t(joint)];
    std::vector<Quatd> out(size_t(motion.frames));
    if (m == MotionMethod::Euler) {
        for (size_t s = 0; s + 1 < keys.size(); ++s)
            for (int f = keys[s]; f <= keys[s + 1]; ++f) out[size_t(f)] = eulerAt(motion, j, keys[s], keys[s + 1], f);
        return out;
    }
    const PreparedSequence seq(sequenceOf(motion, j, keys), optionsFor(m));
    for (int f = 0; f < motion.frames; ++f) out[size_t(f)] = seq.evaluate(motion.timeOf(f));
    return out;
}

ErrorStats measureJoint(const Motion& motion, int joint, const std::vector<Quatd>& rebuilt) {
    const Joint& j = motion.joints[size_t(joint)];
    ErrorStats s;
    double sum = 0;
    for (size_t f = 0; f < rebuilt.size(); ++f) {
        const double e = rotationErrorDeg(j.rotations[f], rebuilt[f]);
        sum += e * e;
        if (e > s.maxDeg) {
            s.maxDeg = e;
            s.worstFrame = int(f);
        }
    }
    s.rmsDeg = rebuilt.empty() ? 0.0 : std::sqrt(sum / double(rebuilt.size()));
    return s;
}

std::vector<int> keysWithinTolerance(const Motion& motion, int joint, MotionMethod m, double tol) {
    const Joint& j = motion.joints[size_t(joint)];
    const int last = motion.frames - 1;
    std::vector<int> keys{0};
    while (keys.back() < last) {
        const int a = keys.back();
        const int prev = keys.size() >= 2 ? keys[keys.size() - 2] : -1;
        auto ok = [&](int b) { return segmentWithin(motion, j, m, prev, a, b, tol); };
        // A segment with no frame between its keys is always within tolerance.
        int good = a + 1, reach = 2;
        int bad = -1;
        while (good < last) {
            const int cand = int(std::min<long long>(last, (long long)a + reach));
            if (!ok(cand)) {
                bad = cand;
                break;
            }
            good = cand;
            reach *= 2;
        }
        if (bad > 0)
            while (bad - good > 1) {
                const int mid = good + (bad - good) / 2;
                (ok(mid) ? good : bad) = mid;
            }
        keys.push_back(good);
    }
    // The whole curve checked: SQUAD's guess of the next key can be wrong, and rounding differs
    // between a segment alone and the whole sequence. Each segment still over tolerance gets its
    // worst frame as a key; this ends, at the latest when every frame is a key.
    for (;;) {
        const std::vector<Quatd> r = rebuildJoint(motion, joint, keys, m);
        std::vector<int> add;
        for (size_t s = 0; s + 1 < keys.size(); ++s) {
            double worst = tol;
            int at = -1;
            for (int f = keys[s] + 1; f < keys[s + 1]; ++f) {
                const double e = rotationErrorDeg(j.rotations[size_t(f)], r[size_t(f)]);
                if (e > worst) {
                    worst = e;
                    at = f;
                }
            }
            if (at >= 0) add.push_back(at);
        }
        if (add.empty()) return keys;
        std::vector<int> merged;
        std::merge(keys.begin(), keys.end(), add.begin(), add.end(), std::back_inserter(merged));
        keys = std::move(merged);
    }
}

JointReduction reduceJoint(const Motion& motion, int joint, MotionMethod m, const ReductionRule& rule) {
    JointReduction r;
    r.joint = joint;
    r.method = m;
    r.keys = rule.every > 0 ? keysEvery(motion.frames, rule.every)
                            : keysWithinTolerance(motion, joint, m, rule.toleranceDeg);
    r.rebuilt = rebuildJoint(motion, joint, r.keys, m);
    r.stats = measureJoint(motion, joint, r.rebuilt);
    return r;
}

} // namespace slerpviz
