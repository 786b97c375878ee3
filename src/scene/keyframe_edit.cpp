// Keyframe edits with the rules stated in keyframe_edit.hpp.
#include "keyframe_edit.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace slerpviz {

namespace {

std::string fmt(const char* f, double a, double b = 0.0, double c = 0.0) {
    char buf[160];
    std::snprintf(buf, sizeof buf, f, a, b, c);
    return buf;
}

KeyEdit refused(std::string why) { return {false, std::move(why)}; }
KeyEdit done(std::string what) { return {true, std::move(what)}; }

bool validIndex(const SceneState& s, int i) { return i >= 0 && i < int(s.sequence.keys.size()); }

// The orientation the object shows at time t: the first visible method (SLERP when none),
// normalised (raw LERP is not unit), as the renderer's displayedOrientation().
Quatd shownAt(const SceneState& s, double t) {
    const Method m = s.methods.empty() ? Method::Slerp : s.methods.front();
    const Quatd q = orientationAt(s, m, t);
    return safeNormalize(q).value_or(Quatd(1, 0, 0, 0));
}

void clampH(SceneState& s) {
    if (!s.isTwoKey()) s.h = std::clamp(s.h, s.tMin(), s.tMax());
}

void insertKey(SceneState& s, Keyframe k) {
    auto& keys = s.sequence.keys;
    const auto at = std::upper_bound(keys.begin(), keys.end(), k.time,
                                     [](double t, const Keyframe& kf) { return t < kf.time; });
    s.selectedKey = int(at - keys.begin());
    keys.insert(at, k);
    clampH(s);
}

// Key index within kMinKeyGap of t, or -1.
int keyNear(const SceneState& s, double t) {
    for (size_t i = 0; i < s.sequence.keys.size(); ++i)
        if (std::abs(s.sequence.keys[i].time - t) < kMinKeyGap) return int(i);
    return -1;
}

// Halfway to the next key after key i, or half the last span after the last key.
double timeAfter(const SceneState& s, int i) {
    const auto& keys = s.sequence.keys;
    const size_t n = keys.size();
    if (size_t(i) + 1 < n) return 0.5 * (keys[size_t(i)].time + keys[size_t(i) + 1].time);
    return keys[n - 1].time + 0.5 * (keys[n - 1].time - keys[n - 2].time);
}

} // namespace

KeyEdit addKeyAtCurrentTime(SceneState& s) {
    if (s.sequence.keys.size() < 2 || !std::isfinite(s.h)) return refused("no valid sequence to add to");
    double t = s.h;
    if (const int near = keyNear(s, t); near >= 0) {
        t = timeAfter(s, near);
        if (keyNear(s, t) >= 0) return refused("no room for a key here (keys closer than 1 ms)");
    }
    const Keyframe k{t, shownAt(s, t)};
    insertKey(s, k);
    return done(fmt("added key %.0f at t = %.3f s", double(s.selectedKey + 1), t));
}

KeyEdit duplicateKey(SceneState& s, int index) {
    if (!validIndex(s, index)) return refused("no key selected");
    const double t = timeAfter(s, index);
    if (keyNear(s, t) >= 0) return refused("no room after this key (keys closer than 1 ms)");
    insertKey(s, Keyframe{t, s.sequence.keys[size_t(index)].q});
    return done(fmt("duplicated key %.0f at t = %.3f s", double(index + 1), t));
}

KeyEdit deleteKey(SceneState& s, int index) {
    if (!validIndex(s, index)) return refused("no key selected");
    auto& keys = s.sequence.keys;
    if (keys.size() <= 2) return refused("a sequence keeps at least 2 keys (p and q)");
    keys.erase(keys.begin() + index);
    s.selectedKey = std::clamp(index, 0, int(keys.size()) - 1);
    if (keys.size() == 2) {
        // Back to p and q: times 0 and 1, h where it was relative to the two keys.
        const double t0 = keys[0].time, t1 = keys[1].time;
        s.h = std::clamp((s.h - t0) / (t1 - t0), 0.0, 1.0);
        keys[0].time = 0.0;
        keys[1].time = 1.0;
    }
    clampH(s);
    return done(fmt("deleted key %.0f", double(index + 1)));
}

KeyEdit moveKey(SceneState& s, int index, int direction) {
    if (!validIndex(s, index)) return refused("no key selected");
    const int other = index + (direction < 0 ? -1 : 1);
    if (!validIndex(s, other)) return refused(direction < 0 ? "already the first key" : "already the last key");
    auto& keys = s.sequence.keys;
    std::swap(keys[size_t(index)].q, keys[size_t(other)].q); // the times stay in their slots
    s.selectedKey = other;
    return done(fmt("moved key %.0f to place %.0f (times kept)", double(index + 1), double(other + 1)));
}

KeyEdit setKeyTime(SceneState& s, int index, double time) {
    if (!validIndex(s, index)) return refused("no key selected");
    if (s.isTwoKey()) return refused("p and q have times 0 and 1: add a key to make a sequence");
    if (!std::isfinite(time)) return refused("time must be a finite number");
    if (const std::string e = checkKeyTime(time); !e.empty()) return refused("time " + e);
    const auto& keys = s.sequence.keys;
    const size_t i = size_t(index);
    const bool hasPrev = i > 0, hasNext = i + 1 < keys.size();
    const double lo = hasPrev ? keys[i - 1].time : -INFINITY;
    const double hi = hasNext ? keys[i + 1].time : INFINITY;
    if (!(time >= lo + kMinKeyGap && time <= hi - kMinKeyGap)) {
        std::string why = fmt("key %.0f: t = %g s refused: ", double(index + 1), time);
        if (hasPrev && hasNext)
            why += fmt("must lie between key %.0f (%g s) and the next key (%g s)", double(index), lo, hi);
        else if (hasPrev)
            why += fmt("must be after key %.0f (%g s)", double(index), lo);
        else
            why += fmt("must be before key 2 (%g s)", hi);
        return refused(why + " - to change the order, use the up/down buttons");
    }
    s.sequence.keys[i].time = time;
    s.selectedKey = index;
    clampH(s);
    return done(fmt("key %.0f: t = %g s", double(index + 1), time));
}

} // namespace slerpviz
