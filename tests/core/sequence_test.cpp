// Keyframe sequences: validation messages, segment lookup, sign alignment, and SQUAD's C^1 speed
// against piecewise SLERP's jumps at the keys, at even and uneven key times.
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
    // Each segment and its h written out here, not found by segmentAt (the code under test).
    const Sequence s = threeAxes();
    struct At {
        double t;
        size_t seg;
        double h;
    };
    // t - t_seg is exact for 0.3 and 1.5; 2.9 - 2 is 0.8999999999999999, h's rounding (1 ulp of h
    // moves a result of these methods by ~2e-16 per component: 4e-16 allows two).
    constexpr double kTol = 4e-16;
    for (Method m : kMethods)
        for (const At at : {At{0.3, 0, 0.3}, At{1.5, 1, 0.5}, At{2.9, 2, 0.9}}) {
            const Quatd expect = interpolate(m, s.keys[at.seg].q, s.keys[at.seg + 1].q, at.h);
            SequenceOptions opt;
            opt.method = m;
            EXPECT_LT(maxComponentDiff(evaluateSequence(s, at.t, opt), expect), kTol)
                << methodName(m) << " t " << at.t;
        }
    // SLERP from first principles: the keys turn about body axis x, y, z by 60, 100, 40 deg, so
    // piecewise SLERP at h into a segment is the key times that turn scaled by h.
    SequenceOptions slerp;
    EXPECT_LT(maxComponentDiff(evaluateSequence(s, 0.3, slerp), fromAxisAngleDeg({1, 0, 0}, 18)), 1e-15);
    EXPECT_LT(maxComponentDiff(evaluateSequence(s, 1.5, slerp), s.keys[1].q * fromAxisAngleDeg({0, 1, 0}, 50)), 1e-15);
    EXPECT_LT(maxComponentDiff(evaluateSequence(s, 2.9, slerp), s.keys[2].q * fromAxisAngleDeg({0, 0, 1}, 36)), 1e-15);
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
// Since issue 13 an interior key's control point takes its two segments' durations (the sweep
// below has uneven times, so it would fail on time-blind controls); uniformSquad keeps the
// time-blind formula written out, for the evenly spaced keys where both must agree.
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
    // End keys keep the uniform control, standing in for their missing outer neighbour.
    auto control = [&](size_t k) {
        const Quatd& cur = keys[k].q;
        if (k == 0) return squadControl(cur, cur, keys[k + 1].q);
        if (k + 1 == keys.size()) return squadControl(keys[k - 1].q, cur, cur);
        return squadControl(keys[k - 1].q, cur, keys[k + 1].q, keys[k].time - keys[k - 1].time,
                            keys[k + 1].time - keys[k].time);
    };
    const Quatd sa = control(i);
    const Quatd sb = control(i + 1);
    const double h = seg.h;
    return slerpSin(slerpSin(a, b, h), slerpSin(sa, sb, h), 2.0 * h * (1.0 - h));
}

// Shoemake's SQUAD as it was before issue 13, blind to the key times: s_i = q_i exp(-(log(q_i^-1
// q_{i+1}) + log(q_i^-1 q_{i-1})) / 4), written out here rather than through squadControl.
Quatd uniformControl(const Quatd& prev, const Quatd& cur, const Quatd& next) {
    const Quatd inv = glm::conjugate(cur);
    return cur * quatExp((quatLog(inv * next) + quatLog(inv * prev)) * -0.25);
}

Quatd uniformSquad(const Sequence& s, double t, bool signAlign) {
    const std::vector<Keyframe> keys = aligned(s, signAlign);
    const SegmentAt seg = segmentLinear(keys, t);
    const size_t i = size_t(seg.index);
    const Quatd& a = keys[i].q;
    const Quatd& b = keys[i + 1].q;
    const Quatd& prev = i > 0 ? keys[i - 1].q : a;
    const Quatd& next = i + 2 < keys.size() ? keys[i + 2].q : b;
    const Quatd sa = uniformControl(prev, a, b);
    const Quatd sb = uniformControl(a, b, next);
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

// 3..8 random unit keys (sign alignment makes each dot with the previous one >= 0) with
// durations uniform in [0.2, 5] s: neighbouring durations differ by up to a factor of 25.
Sequence unevenSequence(std::mt19937_64& rng) {
    std::uniform_int_distribution<int> count(3, 8);
    std::uniform_real_distribution<double> start(-5.0, 5.0), gap(0.2, 5.0);
    Sequence s;
    double t = start(rng);
    for (int i = count(rng); i > 0; --i) {
        s.keys.push_back({t, randomUnitQuat<double>(rng)});
        t += gap(rng);
    }
    return s;
}

Vec3d vec(const Quatd& q) {
    return Vec3d(q.x, q.y, q.z);
}

// Body-frame angular velocity (rad/s) from one side of t: the rotation vector of
// q(t)^-1 q(t + side d) over side d, d = 1e-6 s. It errs by |w'| d / 2 (truncation) and by
// ~1e-16 / 1e-6 = 1e-10 rad/s (rounding).
Vec3d angularVelocity(const PreparedSequence& p, double t, int side) {
    constexpr double d = 1e-6;
    const double dt = side * d;
    const Quatd q0 = *safeNormalize(p.evaluate(t)), q1 = *safeNormalize(p.evaluate(t + dt));
    Quatd r = glm::conjugate(q0) * q1;
    if (r.w < 0) r = -r;                 // the same rotation; log's short branch
    return vec(quatLog(r)) * (2.0 / dt); // a quaternion angle is half the rotation
}

TEST(Sequence, SquadAngularVelocityIsContinuousAtKeysWhateverTheTimes) {
    // At an interior key both one-sided velocities must equal 2 (a - b) / (dPrev + dNext) with
    // a = log(q_i^-1 q_{i+1}), b = log(q_i^-1 q_{i-1}) (sequence.hpp). Each side errs by
    // |w'| d / 2, measured at most 2.8e-4 of the speed over this sweep: 1 % is 35 times that.
    // Time-blind SQUAD scales the two sides by dPrev / dNext, in [1/25, 25] here (worst 95 %).
    std::mt19937_64 rng = makeRng(103);
    SequenceOptions opt;
    opt.kind = SequenceMethod::Squad;
    int keysChecked = 0, uneven = 0;
    double worstSpeed = 0, worstVector = 0, worstPredicted = 0;
    for (int trial = 0; trial < 200; ++trial) {
        const Sequence s = unevenSequence(rng);
        const PreparedSequence p(s, opt);
        const std::vector<Keyframe>& k = p.keys();
        for (size_t i = 1; i + 1 < k.size(); ++i) {
            const double t = k[i].time, dPrev = t - k[i - 1].time, dNext = k[i + 1].time - t;
            uneven += std::abs(dPrev / dNext - 1) > 0.05;
            const std::string what = "trial " + std::to_string(trial) + " key " + std::to_string(i);
            const double l = p.speed(t, -1), r = p.speed(t, +1);
            EXPECT_EQ(sequenceSpeed(s, opt, t, -1), l) << what;
            EXPECT_EQ(sequenceSpeed(s, opt, t, +1), r) << what;
            const double speedGap = std::abs(l - r) / std::max(l, r);
            EXPECT_LT(speedGap, 0.01) << what << ": omega " << l << " | " << r;
            const Vec3d wl = angularVelocity(p, t, -1), wr = angularVelocity(p, t, +1);
            const double vectorGap =
                glm::length(wl - wr) / std::max(glm::length(wl), glm::length(wr));
            EXPECT_LT(vectorGap, 0.01) << what << ": direction or size differs";
            const Quatd inv = glm::conjugate(k[i].q);
            const Vec3d want = (vec(quatLog(inv * k[i + 1].q)) - vec(quatLog(inv * k[i - 1].q))) *
                               (2.0 / (dPrev + dNext));
            const double predictedGap =
                std::max(glm::length(wl - want), glm::length(wr - want)) / glm::length(want);
            EXPECT_LT(predictedGap, 0.01) << what << ": not the chord velocity";
            worstSpeed = std::max(worstSpeed, speedGap);
            worstVector = std::max(worstVector, vectorGap);
            worstPredicted = std::max(worstPredicted, predictedGap);
            ++keysChecked;
        }
    }
    std::printf("SQUAD at %d uneven keys: worst relative gap, speed %.2e, velocity %.2e, vs the "
                "chord velocity %.2e\n",
                keysChecked, worstSpeed, worstVector, worstPredicted);
    EXPECT_GT(keysChecked, 600);
    EXPECT_GT(uneven, keysChecked * 9 / 10) << "the sweep must have uneven neighbouring segments";
}

TEST(Sequence, SquadPassesThroughEveryKeyAtUnevenTimes) {
    // At a key its segment starts (h = 0), where SQUAD is the key up to the rounding of its
    // slerps, ~1e-16. One ulp before it the previous segment ends, h = 1 less ~1e-16 / 0.2 s,
    // which adds ulp(t) (< 1e-14 s for |t| < 40) times omega. Measured 8.7e-15 rad at worst.
    std::mt19937_64 rng = makeRng(104);
    SequenceOptions opt;
    opt.kind = SequenceMethod::Squad;
    double worst = 0;
    for (int trial = 0; trial < 200; ++trial) {
        const Sequence s = unevenSequence(rng);
        const PreparedSequence p(s, opt);
        for (size_t i = 0; i < p.keys().size(); ++i) {
            const Keyframe& k = p.keys()[i];
            const double at = rotationAngleBetween(p.evaluate(k.time), k.q);
            const double before =
                rotationAngleBetween(p.evaluate(std::nextafter(k.time, -INFINITY)), k.q);
            EXPECT_LT(at, 1e-12) << "trial " << trial << " key " << i;
            EXPECT_LT(before, 1e-12) << "trial " << trial << " key " << i << " from the left";
            EXPECT_TRUE(sameBits(evaluateSequence(s, k.time, opt), p.evaluate(k.time)));
            worst = std::max({worst, at, before});
        }
    }
    std::printf("SQUAD through uneven keys: %.2e rad at worst\n", worst);
}

TEST(Sequence, SquadOmegaRatiosAtTheIssueTimesAreOne) {
    // Issue 13: keys at 0, 1, 3, 3.5, 6 s. Time-blind SQUAD has the same tangent in h on both
    // sides, so omega right / left = dPrev / dNext = 0.5, 4 and 0.2; time-aware, 1. One-sided
    // differences err by |omega'| d / 2 per side, d = 1e-6 s (measured 2.2e-5 relative): 1e-3.
    const Sequence s = seq({{0, fromAxisAngleDeg({0, 0, 1}, 0)},
                            {1, fromAxisAngleDeg({0, 0, 1}, 90)},
                            {3, fromAxisAngleDeg({1, 0, 0}, 90)},
                            {3.5, fromAxisAngleDeg({0, 1, 1}, 120)},
                            {6, fromAxisAngleDeg({0, 1, 0}, 60)}});
    SequenceOptions opt;
    opt.kind = SequenceMethod::Squad;
    const PreparedSequence p(s, opt);
    for (size_t i = 1; i + 1 < s.keys.size(); ++i) {
        const double t = s.keys[i].time;
        EXPECT_NEAR(p.speed(t, +1) / p.speed(t, -1), 1.0, 1e-3) << "key at t = " << t;
    }
}

// Time-aware SQUAD must not change the curve of evenly spaced keys: bit for bit where the
// durations are exactly equal, within rounding where typed times make them differ by ulps.
TEST(Sequence, SquadOnEvenlySpacedKeysIsShoemakesUniformCurve) {
    std::mt19937_64 rng = makeRng(105);
    std::uniform_int_distribution<int> eighths(1, 40), start(-5, 5), count(2, 12);
    int checked = 0, roundedUneven = 0;
    double worstRounded = 0;
    for (int trial = 0; trial < 100; ++trial) {
        // Integer start, steps in eighths of a second: every time and duration is exact, so
        // the two durations at each key are equal and the bits must be Shoemake's.
        Sequence exact, tenths;
        const double step = eighths(rng) / 8.0, t0 = start(rng);
        for (int i = count(rng) + 1; i > 0; --i) {
            const Quatd q = randomUnitQuat<double>(rng);
            exact.keys.push_back({t0 + step * double(exact.keys.size()), q});
            // 0.1 s steps: sums of 0.1 round, so neighbouring durations differ by an ulp or so.
            tenths.keys.push_back({t0 + 0.1 * double(tenths.keys.size()), q});
        }
        for (size_t i = 1; i + 1 < tenths.keys.size(); ++i)
            roundedUneven += tenths.keys[i].time - tenths.keys[i - 1].time !=
                             tenths.keys[i + 1].time - tenths.keys[i].time;
        for (bool align : {true, false}) {
            SequenceOptions opt;
            opt.kind = SequenceMethod::Squad;
            opt.signAlign = align;
            const PreparedSequence p(exact, opt), pt(tenths, opt);
            for (double t : probeTimes(exact, rng)) {
                const Quatd want = reference::uniformSquad(exact, t, align);
                ASSERT_TRUE(sameBits(p.evaluate(t), want)) << "trial " << trial << " t " << t;
                ASSERT_TRUE(sameBits(evaluateSequence(exact, t, opt), want)) << "t " << t;
                ++checked;
            }
            for (double t : probeTimes(tenths, rng)) {
                // Within the keys; beyond them extrapolated h reaches -n and n + 1, where the
                // outer weight 2h(1-h) (up to ~300) magnifies the same ulps to ~5e-11 rad.
                if (t < tenths.keys.front().time || t > tenths.keys.back().time) continue;
                const Quatd want = reference::uniformSquad(tenths, t, align);
                worstRounded = std::max(worstRounded, rotationAngleBetween(pt.evaluate(t), want));
            }
        }
    }
    EXPECT_GT(checked, 100 * 2 * 30);
    EXPECT_GT(roundedUneven, 100) << "0.1 s steps must round to unequal durations somewhere";
    // The durations' ulps move a control point by ~1e-15 rad; the curve follows within ~1e-15
    // with sign alignment and ~1e-13 without (long-arc inner slerps near antipodal magnify it).
    std::printf("SQUAD, keys in 0.1 s steps vs time-blind: %.2e rad at worst\n", worstRounded);
    EXPECT_LT(worstRounded, 1e-12);
}

} // namespace
} // namespace slerpviz::test
