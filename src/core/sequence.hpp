// Keyframe sequences: keys with times, piecewise interpolation with any method, and SQUAD
// (Shoemake 1987, tangents scaled to the key times) for a curve through the keys whose angular
// velocity is continuous at every key, however unevenly spaced. p and q are the two-key case.
#pragma once

#include "interpolate.hpp"
#include "measures.hpp"

#include <string>
#include <vector>

namespace slerpviz {

struct Keyframe {
    double time = 0.0; // seconds, strictly increasing along a sequence
    Quatd q{1, 0, 0, 0};
};

struct Sequence {
    std::vector<Keyframe> keys;
};

enum class SequenceMethod { Piecewise, Squad };

struct SequenceOptions {
    Method method = Method::Slerp;          // for Piecewise
    SequenceMethod kind = SequenceMethod::Piecewise;
    bool signAlign = true;                  // flip keys so each has dot >= 0 with the previous one
    InterpOptions interp{};                 // per-segment path choice, Euler order
};

// Empty string when valid; otherwise a message naming the problem ("needs at least 2 keys",
// "key 3: time 1.5 is not after key 2's time 2", "key 1: quaternion is not unit").
std::string validateSequence(const Sequence& s);

// Keys after sign alignment (when enabled): key i is negated when dot(key i-1, key i) < 0.
std::vector<Keyframe> alignedKeys(const Sequence& s, bool signAlign);

// Shoemake's inner control point for key i of evenly spaced keys: s_i = q_i exp(-(log(q_i^-1
// q_{i+1}) + log(q_i^-1 q_{i-1})) / 4); end keys use themselves as their outer neighbour.
Quatd squadControl(const Quatd& prev, const Quatd& cur, const Quatd& next);
// The same for keys at any times, dPrev = t_i - t_{i-1} and dNext = t_{i+1} - t_i (> 0): with
// a = log(q_i^-1 q_{i+1}), b = log(q_i^-1 q_{i-1}), s_i = q_i exp(-(dPrev a + dNext b) /
// (2 (dPrev + dNext))), so that the curve's angular velocity leaving the key equals the one
// arriving, in rad/s: 2 (a - b) / (dPrev + dNext) in the body frame, the two segments' turns
// over their total time (derived in sequence.cpp). dPrev == dNext returns the uniform control
// above, bit for bit; durations that are not positive numbers give the uniform control too.
Quatd squadControl(const Quatd& prev, const Quatd& cur, const Quatd& next, double dPrev,
                   double dNext);

// Segment index i (keys i, i+1) and local h for time t. Before the first key or after the last,
// the end segment is used and h extrapolates (h < 0 or h > 1); a key starts its segment. Found by
// binary search: O(log n). Precondition: at least 2 keys, times increasing (validateSequence).
struct SegmentAt {
    int index = 0;
    double h = 0.0;
};
SegmentAt segmentAt(const std::vector<Keyframe>& keys, double t);

// Orientation at time t. Precondition: validateSequence(s) is empty.
Quatd evaluateSequence(const Sequence& s, double t, const SequenceOptions& opt);

struct SequenceSample {
    double time = 0.0;
    Quatd q;
    double angleFromFirst = 0.0; // rad
    double omega = 0.0;          // rad per second, one-sided at keys (see sampleSequence)
};

// steps + 1 samples evenly over [t_first, t_last]; omega by central differences of step 1e-6 s
// inside a segment and one-sided at each key, so that the jump of piecewise SLERP there is seen.
std::vector<SequenceSample> sampleSequence(const Sequence& s, const SequenceOptions& opt,
                                           int steps);
// Angular speed at time t from the left (side = -1) or right (+1) of t.
double sequenceSpeed(const Sequence& s, const SequenceOptions& opt, double t, int side);

// A sequence made ready for many evaluations: the sign-aligned keys and, for SQUAD, each key's
// control point, computed once (O(n)); then each evaluation costs a binary search, O(log n).
// The free functions above each redo that O(n) work, so a loop over them over a sequence of n
// keys is quadratic. Results equal the free functions' bit for bit. It copies what it needs:
// changing the Sequence afterwards does not change it. Precondition: validateSequence(s) is empty.
class PreparedSequence {
public:
    PreparedSequence(const Sequence& s, const SequenceOptions& opt);

    Quatd evaluate(double t) const;
    double speed(double t, int side) const; // as sequenceSpeed
    std::vector<SequenceSample> sample(int steps) const; // as sampleSequence

    const std::vector<Keyframe>& keys() const { return keys_; } // sign-aligned when enabled
    const SequenceOptions& options() const { return opt_; }

private:
    SequenceOptions opt_;
    std::vector<Keyframe> keys_;
    std::vector<Quatd> control_; // SQUAD's time-aware s_i for key i; empty for piecewise
};

} // namespace slerpviz
