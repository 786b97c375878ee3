// Keyframe sequences: validation messages, segment lookup, sign alignment, and SQUAD's C^1 speed
// against piecewise SLERP's jumps at the keys.
#include "test_support.hpp"

#include "core/sequence.hpp"

#include <bit>
#include <cstdint>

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

// The definitions before PreparedSequence, kept here as the independent reference: every
// evaluation copies and sign-aligns all keys, scans for its segment from the first key and
// computes SQUAD's two control points afresh. O(n) each; what the prepared form must reproduce.
namespace reference {

std::vector<Keyframe> aligned(const Sequence& s, bool signAlign) {
    std::vector<Keyframe> keys = s.keys;
    if (!signAlign) return keys;
    for (size_t i = 1; i < keys.size(); ++i)
        if (dot4(keys[i - 1].q, keys[i].q) < 0.0) keys[i].q = -keys[i].q;
    return keys;
}

SegmentAt segmentLinear(const std::vector<Keyframe>& keys, double t) {
    SegmentAt seg;
    const int last = int(keys.size()) - 2;
    int i = 0;
    while (i < last && t >= keys[size_t(i) + 1].time) ++i;
    seg.index = i;
    const double t0 = keys[size_t(i)].time, t1 = keys[size_t(i) + 1].time;
    seg.h = (t - t0) / (t1 - t0);
    return seg;
}

Quatd evaluate(const Sequence& s, double t, const SequenceOptions& opt) {
    const std::vector<Keyframe> keys = aligned(s, opt.signAlign);
    const SegmentAt seg = segmentLinear(keys, t);
    const size_t i = size_t(seg.index);
    const Quatd& a = keys[i].q;
    const Quatd& b = keys[i + 1].q;
    if (opt.kind == SequenceMethod::Piecewise)
        return interpolate(opt.method, a, b, seg.h, opt.interp);
    const Quatd& prev = i > 0 ? keys[i - 1].q : a;
    const Quatd& next = i + 2 < keys.size() ? keys[i + 2].q : b;
    const Quatd sa = squadControl(prev, a, b);
    const Quatd sb = squadControl(a, b, next);
    const double h = seg.h;
    return slerpSin(slerpSin(a, b, h), slerpSin(sa, sb, h), 2.0 * h * (1.0 - h));
}

double speed(const Sequence& s, const SequenceOptions& opt, double t, int side) {
    constexpr double d = 1e-6;
    auto unit = [](const Quatd& q) { return safeNormalize(q).value_or(q); };
    const double t2 = t + (side >= 0 ? d : -d);
    const double tin = t + (side >= 0 ? 1e-12 : -1e-12);
    const Quatd a = unit(evaluate(s, tin, opt));
    const Quatd b = unit(evaluate(s, t2, opt));
    return rotationAngleBetween(a, b) / std::abs(t2 - tin);
}

std::vector<SequenceSample> sample(const Sequence& s, const SequenceOptions& opt, int steps) {
    const std::vector<Keyframe> keys = aligned(s, opt.signAlign);
    const double t0 = keys.front().time, t1 = keys.back().time;
    std::vector<SequenceSample> out;
    for (int i = 0; i <= steps; ++i) {
        SequenceSample ss;
        ss.time = t0 + (t1 - t0) * double(i) / steps;
        ss.q = evaluate(s, ss.time, opt);
        ss.angleFromFirst =
            rotationAngleBetween(keys.front().q, safeNormalize(ss.q).value_or(ss.q));
        ss.omega = speed(s, opt, ss.time, i == steps ? -1 : +1);
        out.push_back(ss);
    }
    return out;
}

} // namespace reference

// Bit for bit: EXPECT_EQ on doubles would take -0 for +0, and fail on equal NaNs.
bool sameBits(double a, double b) {
    return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}
bool sameBits(const Quatd& a, const Quatd& b) {
    return sameBits(a.w, b.w) && sameBits(a.x, b.x) && sameBits(a.y, b.y) && sameBits(a.z, b.z);
}

// 2..50 random unit keys at random increasing times (gaps 1 ms .. 2 s, so h runs over many
// scales), starting anywhere in [-5, 5]. Random keys have dot < 0 with their neighbour about
// half the time, so sign alignment flips many of them.
Sequence randomSequence(std::mt19937_64& rng) {
    std::uniform_int_distribution<int> count(2, 50);
    std::uniform_real_distribution<double> start(-5.0, 5.0), logGap(std::log(1e-3), std::log(2.0));
    Sequence s;
    double t = start(rng);
    for (int i = count(rng); i > 0; --i) {
        s.keys.push_back({t, randomUnitQuat<double>(rng)});
        t += std::exp(logGap(rng));
    }
    return s;
}

// Times to evaluate at: every key's time exactly, random times inside, just beside keys, and
// extrapolated up to a whole span before the first key and after the last.
std::vector<double> probeTimes(const Sequence& s, std::mt19937_64& rng) {
    const double t0 = s.keys.front().time, t1 = s.keys.back().time, span = t1 - t0;
    std::uniform_real_distribution<double> inside(t0, t1), out(0.0, span);
    std::vector<double> ts;
    for (const Keyframe& k : s.keys) {
        ts.push_back(k.time);
        ts.push_back(std::nextafter(k.time, -INFINITY));
        ts.push_back(std::nextafter(k.time, INFINITY));
    }
    for (int i = 0; i < 20; ++i) ts.push_back(inside(rng));
    for (int i = 0; i < 4; ++i) {
        ts.push_back(t0 - out(rng));
        ts.push_back(t1 + out(rng));
    }
    return ts;
}

TEST(Sequence, SegmentAtBinarySearchAgreesWithALinearScan) {
    std::mt19937_64 rng = makeRng(101);
    int checked = 0;
    for (int trial = 0; trial < 500; ++trial) {
        const Sequence s = randomSequence(rng);
        std::vector<double> ts = probeTimes(s, rng);
        for (double t : {-double(INFINITY), double(INFINITY), double(NAN)}) ts.push_back(t);
        for (double t : ts) {
            const SegmentAt got = segmentAt(s.keys, t), want = reference::segmentLinear(s.keys, t);
            ASSERT_EQ(got.index, want.index) << "trial " << trial << " t " << t;
            ASSERT_TRUE(sameBits(got.h, want.h)) << "trial " << trial << " t " << t;
            ++checked;
        }
    }
    EXPECT_GT(checked, 500 * 30);
}

TEST(Sequence, PreparedEvaluationEqualsTheOldDefinitionBitForBit) {
    std::mt19937_64 rng = makeRng(102);
    std::uniform_int_distribution<int> order(0, int(kEulerOrders.size()) - 1);
    int flipped = 0, checked = 0;
    for (int trial = 0; trial < 60; ++trial) {
        const Sequence s = randomSequence(rng);
        const std::vector<double> ts = probeTimes(s, rng);
        flipped += reference::aligned(s, true)[1].q != s.keys[1].q;
        std::vector<SequenceOptions> opts;
        for (bool align : {true, false})
            for (Path path : {Path::Shortest, Path::AsGiven}) {
                SequenceOptions o;
                o.signAlign = align;
                o.interp = {path, kEulerOrders[size_t(order(rng))]};
                o.kind = SequenceMethod::Squad; // SQUAD ignores the method
                opts.push_back(o);
                o.kind = SequenceMethod::Piecewise;
                for (Method m : kMethods) {
                    o.method = m;
                    opts.push_back(o);
                }
            }
        for (const SequenceOptions& opt : opts) {
            const PreparedSequence prepared(s, opt);
            const std::string what =
                "trial " + std::to_string(trial) + " " +
                (opt.kind == SequenceMethod::Squad ? "squad" : methodName(opt.method)) +
                (opt.signAlign ? " aligned" : " as given");
            const std::vector<Keyframe> keys = reference::aligned(s, opt.signAlign);
            ASSERT_EQ(prepared.keys().size(), keys.size());
            for (size_t i = 0; i < keys.size(); ++i)
                ASSERT_TRUE(sameBits(prepared.keys()[i].q, keys[i].q)) << what << " key " << i;
            for (double t : ts) {
                const Quatd want = reference::evaluate(s, t, opt);
                ASSERT_TRUE(sameBits(prepared.evaluate(t), want)) << what << " t " << t;
                ASSERT_TRUE(sameBits(evaluateSequence(s, t, opt), want)) << what << " t " << t;
                for (int side : {-1, +1}) {
                    const double w = reference::speed(s, opt, t, side);
                    ASSERT_TRUE(sameBits(prepared.speed(t, side), w)) << what << " t " << t;
                    ASSERT_TRUE(sameBits(sequenceSpeed(s, opt, t, side), w)) << what << " t " << t;
                }
                ++checked;
            }
            // 3 samples a segment: sample times fall between and (for some) on keys.
            const int steps = 3 * int(s.keys.size() - 1);
            const auto want = reference::sample(s, opt, steps);
            const auto got = sampleSequence(s, opt, steps);
            ASSERT_EQ(got.size(), want.size());
            for (size_t i = 0; i < got.size(); ++i) {
                ASSERT_TRUE(sameBits(got[i].time, want[i].time)) << what << " sample " << i;
                ASSERT_TRUE(sameBits(got[i].q, want[i].q)) << what << " sample " << i;
                ASSERT_TRUE(sameBits(got[i].angleFromFirst, want[i].angleFromFirst)) << what;
                ASSERT_TRUE(sameBits(got[i].omega, want[i].omega)) << what << " sample " << i;
            }
        }
    }
    EXPECT_GT(flipped, 10) << "sign alignment must flip keys for the sweep to test it";
    EXPECT_GT(checked, 60 * 40);
}

} // namespace
} // namespace slerpviz::test
