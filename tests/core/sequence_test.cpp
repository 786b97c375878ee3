// Keyframe sequences: validation messages, segment lookup, sign alignment, and SQUAD's C^1 speed
// against piecewise SLERP's jumps at the keys.
#include "test_support.hpp"

#include "core/sequence.hpp"

namespace slerpviz::test {
namespace {

Sequence seq(std::initializer_list<Keyframe> keys) { return Sequence{std::vector<Keyframe>(keys)}; }

// Four keys one second apart, each turning about another body axis by another angle: 60 deg about
// x, 100 deg about y, 40 deg about z. Piecewise SLERP runs at 60, 100, 40 deg/s.
Sequence threeAxes() {
    const Quatd k0(1, 0, 0, 0);
    const Quatd k1 = k0 * fromAxisAngleDeg({1, 0, 0}, 60);
    const Quatd k2 = k1 * fromAxisAngleDeg({0, 1, 0}, 100);
    const Quatd k3 = k2 * fromAxisAngleDeg({0, 0, 1}, 40);
    return seq({{0, k0}, {1, k1}, {2, k2}, {3, k3}});
}

constexpr double kDegPerRad = 180 / M_PI;
// Piecewise SLERP turns at a constant rate, so its one-sided difference has no truncation error;
// rounding of an angle ~1e-6 rad leaves ~1e-16 / 1e-6 = 1e-10 rad/s.
constexpr double kSpeedTol = 1e-8;

TEST(Sequence, ValidateNamesTheProblem) {
    const Quatd id(1, 0, 0, 0);
    EXPECT_EQ(validateSequence(threeAxes()), "");
    EXPECT_EQ(validateSequence(seq({})), "a sequence needs at least 2 keys");
    EXPECT_EQ(validateSequence(seq({{0, id}})), "a sequence needs at least 2 keys");
    EXPECT_EQ(validateSequence(seq({{0, id}, {NAN, id}})), "key 2: time is not a finite number");
    EXPECT_EQ(validateSequence(seq({{0, id}, {INFINITY, id}})), "key 2: time is not a finite number");
    EXPECT_EQ(validateSequence(seq({{0, Quatd(2, 0, 0, 0)}, {1, id}})),
              "key 1: quaternion is not unit length");
    EXPECT_EQ(validateSequence(seq({{0, id}, {1, Quatd(NAN, 0, 0, 0)}})),
              "key 2: quaternion is not unit length");
    EXPECT_EQ(validateSequence(seq({{0, id}, {2, id}, {1.5, id}})),
              "key 3: time 1.5 is not after key 2's time 2");
    EXPECT_EQ(validateSequence(seq({{0, id}, {0, id}})), "key 2: time 0 is not after key 1's time 0");
    // Unit within 1e-6 is accepted (keys typed with 7 digits).
    EXPECT_EQ(validateSequence(seq({{0, Quatd(1 + 5e-7, 0, 0, 0)}, {1, id}})), "");
}

TEST(Sequence, SegmentAtPicksTheSegmentAndExtrapolatesAtTheEnds) {
    const auto keys = threeAxes().keys;
    EXPECT_EQ(segmentAt(keys, 0.0).index, 0);
    EXPECT_EQ(segmentAt(keys, 0.0).h, 0.0);
    EXPECT_EQ(segmentAt(keys, 1.0).index, 1); // a key starts its segment
    EXPECT_EQ(segmentAt(keys, 1.0).h, 0.0);
    EXPECT_EQ(segmentAt(keys, 2.25).index, 2);
    EXPECT_EQ(segmentAt(keys, 2.25).h, 0.25);
    EXPECT_EQ(segmentAt(keys, 3.0).index, 2);
    EXPECT_EQ(segmentAt(keys, 3.0).h, 1.0);
    // Outside the range the end segments are used and h leaves [0, 1] (the header says "clamped":
    // the index is, h is not: the scene's extrapolation slider relies on this).
    EXPECT_EQ(segmentAt(keys, -0.5).index, 0);
    EXPECT_EQ(segmentAt(keys, -0.5).h, -0.5);
    EXPECT_EQ(segmentAt(keys, 3.5).index, 2);
    EXPECT_EQ(segmentAt(keys, 3.5).h, 1.5);
}

TEST(Sequence, PiecewiseIsTheTwoKeyMethodPerSegment) {
    const Sequence s = threeAxes();
    for (Method m : kMethods)
        for (double t : {0.3, 1.5, 2.9}) {
            const auto seg = segmentAt(s.keys, t);
            const Quatd expect = interpolate(m, s.keys[size_t(seg.index)].q,
                                             s.keys[size_t(seg.index) + 1].q, seg.h);
            SequenceOptions opt;
            opt.method = m;
            EXPECT_EQ(evaluateSequence(s, t, opt), expect) << methodName(m) << " t " << t;
        }
}

TEST(Sequence, SquadPassesThroughEveryKey) {
    const Sequence s = threeAxes();
    SequenceOptions opt;
    opt.kind = SequenceMethod::Squad;
    for (const Keyframe& k : s.keys)
        EXPECT_LT(rotationAngleBetween(evaluateSequence(s, k.time, opt), k.q), 1e-14) << k.time;
    // and leaves the piecewise SLERP path between them (otherwise it would not be C^1)
    SequenceOptions pw;
    EXPECT_GT(rotationAngleBetween(evaluateSequence(s, 1.5, opt), evaluateSequence(s, 1.5, pw)), 1e-3);
}

TEST(Sequence, SquadSpeedIsContinuousAtInteriorKeysPiecewiseSlerpJumps) {
    // sequenceSpeed differences one-sidedly with d = 1e-6 s, so each side is off by |omega'| d / 2;
    // SQUAD's |omega'| here is below 10 rad/s^2 (checked below), i.e. <= 5e-6 rad/s per side, and
    // rounding adds ~1e-16 / 1e-6 = 1e-10. A C^1 curve therefore shows a jump < 1e-5 rad/s; we
    // allow 1e-4. Piecewise SLERP's speeds are 60, 100, 40 deg/s: jumps of 0.70 and 1.05 rad/s.
    constexpr double kJump = 1e-4;
    const Sequence s = threeAxes();
    SequenceOptions squad;
    squad.kind = SequenceMethod::Squad;
    SequenceOptions slerp; // piecewise SLERP
    for (double t : {1.0, 2.0}) {
        const double l = sequenceSpeed(s, squad, t, -1), r = sequenceSpeed(s, squad, t, +1);
        EXPECT_LT(std::abs(l - r), kJump) << "SQUAD at key t = " << t << ": " << l << " vs " << r;
        const double slope = std::abs(sequenceSpeed(s, squad, t + 1e-3, +1) - r) / 1e-3;
        EXPECT_LT(slope, 10.0) << "the bound on omega' used above";
        const double pl = sequenceSpeed(s, slerp, t, -1), pr = sequenceSpeed(s, slerp, t, +1);
        EXPECT_GT(std::abs(pl - pr), 0.5) << "piecewise SLERP at key t = " << t;
    }
    EXPECT_NEAR(sequenceSpeed(s, slerp, 1.0, -1), 60 / kDegPerRad, kSpeedTol);
    EXPECT_NEAR(sequenceSpeed(s, slerp, 1.0, +1), 100 / kDegPerRad, kSpeedTol);
    EXPECT_NEAR(sequenceSpeed(s, slerp, 2.0, +1), 40 / kDegPerRad, kSpeedTol);
}

TEST(Sequence, SampleSequenceSpansTheKeys) {
    const Sequence s = threeAxes();
    SequenceOptions opt;
    const auto samples = sampleSequence(s, opt, 30);
    ASSERT_EQ(samples.size(), 31u);
    EXPECT_EQ(samples.front().time, 0.0);
    EXPECT_EQ(samples.back().time, 3.0);
    EXPECT_EQ(samples.front().angleFromFirst, 0.0);
    EXPECT_NEAR(samples[5].omega, 60 / kDegPerRad, kSpeedTol);   // t = 0.5
    EXPECT_NEAR(samples[15].omega, 100 / kDegPerRad, kSpeedTol); // t = 1.5
    EXPECT_NEAR(samples.back().omega, 40 / kDegPerRad, kSpeedTol); // looks back at the end
}

// Total rotation travelled along a sampled sequence, rad.
double travelled(const Sequence& s, const SequenceOptions& opt) {
    const auto samples = sampleSequence(s, opt, 2000);
    double sum = 0;
    for (size_t i = 1; i < samples.size(); ++i)
        sum += rotationAngleBetween(*safeNormalize(samples[i - 1].q), *safeNormalize(samples[i].q));
    return sum;
}

TEST(Sequence, SignAlignmentKeepsSquadOnTheShortArc) {
    Sequence s = threeAxes();
    s.keys[1].q = -s.keys[1].q; // same rotation, other sheet
    s.keys[3].q = -s.keys[3].q;
    const auto aligned = alignedKeys(s, true);
    for (size_t i = 1; i < aligned.size(); ++i) EXPECT_GE(dot4(aligned[i - 1].q, aligned[i].q), 0.0);
    EXPECT_EQ(aligned[1].q, -s.keys[1].q);
    EXPECT_EQ(alignedKeys(s, false)[1].q, s.keys[1].q);
    SequenceOptions on, off;
    on.kind = off.kind = SequenceMethod::Squad;
    off.signAlign = false;
    const double shortest = (60 + 100 + 40) / kDegPerRad; // piecewise SLERP's path length
    EXPECT_LT(travelled(s, on), 1.2 * shortest);
    EXPECT_GT(travelled(s, off), travelled(s, on) + M_PI); // SQUAD's slerps go the long way
    for (const Keyframe& k : s.keys) // either way the keys are met as rotations
        EXPECT_LT(rotationAngleBetween(evaluateSequence(s, k.time, off), k.q), 1e-14);
}

} // namespace
} // namespace slerpviz::test
