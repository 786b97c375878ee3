// Keyframe reduction: which frames are kept, each method's rebuilt curve against closed forms
// (SLERP exact on a constant-speed turn, NLERP's known lag, Euler LERP exact on linear channels),
// and the tolerance rule over a seeded sweep: no frame ever exceeds it.
#include "motion/bvh_reader.hpp"
#include "motion/reduction.hpp"

#include "core/rotation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>
#include <string>

namespace {

using namespace slerpviz;

// A BVH of `joints` joints in a chain, each with Z X Y rotation channels given by angle(j, f, c).
Motion makeMotion(int joints, int frames, const std::function<double(int, int, int)>& angle) {
    std::string t = "HIERARCHY\n";
    for (int j = 0; j < joints; ++j)
        t += std::string(j ? "JOINT" : "ROOT") + " j" + std::to_string(j) + "\n{\nOFFSET 0 1 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n";
    for (int j = 0; j < joints; ++j) t += "}\n";
    t += "MOTION\nFrames: " + std::to_string(frames) + "\nFrame Time: 0.0333333333333\n";
    char buf[64];
    for (int f = 0; f < frames; ++f) {
        for (int j = 0; j < joints; ++j)
            for (int c = 0; c < 3; ++c) {
                std::snprintf(buf, sizeof buf, "%.17g ", angle(j, f, c));
                t += buf;
            }
        t += "\n";
    }
    MotionRead r = parseBvh(t, "made.bvh");
    EXPECT_TRUE(r.ok) << r.error;
    return r.motion;
}

TEST(MotionReduction, EveryNKeepsMultiplesAndTheLast) {
    EXPECT_EQ(keysEvery(10, 4), (std::vector<int>{0, 4, 8, 9}));
    EXPECT_EQ(keysEvery(9, 4), (std::vector<int>{0, 4, 8}));
    EXPECT_EQ(keysEvery(3, 1), (std::vector<int>{0, 1, 2}));
    EXPECT_EQ(keysEvery(5, 100), (std::vector<int>{0, 4}));
}

TEST(MotionReduction, ErrorIsTwiceTheAcosOfTheAbsoluteDot) {
    std::mt19937_64 rng(0x51e77u);
    std::normal_distribution<double> n;
    for (int i = 0; i < 1000; ++i) {
        Quatd a(n(rng), n(rng), n(rng), n(rng)), b(n(rng), n(rng), n(rng), n(rng));
        a = a * (1.0 / norm4(a));
        b = b * (1.0 / norm4(b));
        const double want = 2.0 * std::acos(std::min(1.0, std::abs(dot4(a, b)))) * 180.0 / M_PI;
        EXPECT_NEAR(rotationErrorDeg(a, b), want, 1e-9);
        EXPECT_NEAR(rotationErrorDeg(a, -b), want, 1e-9); // sign-blind
        EXPECT_NEAR(rotationErrorDeg(a, b * 3.0), want, 1e-9); // a raw LERP's length is no error
    }
}

// Keeping every frame rebuilds every frame, whatever the method.
TEST(MotionReduction, EveryFrameKeptIsExact) {
    const Motion m = makeMotion(2, 40, [](int j, int f, int c) { return 30 * std::sin(0.2 * f + j + c); });
    for (MotionMethod mm : kMotionMethods)
        for (int j = 0; j < 2; ++j) {
            const JointReduction r = reduceJoint(m, j, mm, {.every = 1});
            EXPECT_EQ(r.keys.size(), 40u);
            EXPECT_LT(r.stats.maxDeg, 1e-9) << motionMethodName(mm);
        }
}

// A turn at constant speed about a fixed axis (3 deg a frame about z): SLERP between any keys is
// the captured motion; NLERP lags and leads by the closed form 2 |atan2(h sin W, 1 - h + h cos W)
// - h W| with W the keys' quaternion angle; raw LERP is the same rotation as NLERP.
TEST(MotionReduction, ConstantSpeedTurnSlerpExactNlerpByClosedForm) {
    const Motion m = makeMotion(1, 41, [](int, int f, int c) { return c == 0 ? 3.0 * f : 0.0; });
    const JointReduction s = reduceJoint(m, 0, MotionMethod::Slerp, {.every = 8});
    EXPECT_LT(s.stats.maxDeg, 1e-9);
    const JointReduction nl = reduceJoint(m, 0, MotionMethod::Nlerp, {.every = 8});
    const JointReduction l = reduceJoint(m, 0, MotionMethod::Lerp, {.every = 8});
    const double w = (8 * 3.0 / 2.0) * M_PI / 180.0; // quaternion angle between keys 8 frames apart
    for (int f = 0; f <= 8; ++f) {
        const double h = f / 8.0;
        const double want = 2.0 * std::abs(std::atan2(h * std::sin(w), 1 - h + h * std::cos(w)) - h * w) * 180.0 / M_PI;
        EXPECT_NEAR(rotationErrorDeg(m.joints[0].rotations[size_t(f)], nl.rebuilt[size_t(f)]), want, 1e-9) << f;
    }
    EXPECT_GT(nl.stats.maxDeg, 0.01);
    EXPECT_NEAR(l.stats.maxDeg, nl.stats.maxDeg, 1e-9);
    EXPECT_NE(norm4(l.rebuilt[4]), 1.0); // raw LERP is not normalised: its norm dips between keys
    EXPECT_LT(norm4(l.rebuilt[4]), 0.999); // cos(6 deg)
    // Every 8th frame of 41 keeps 0, 8, ..., 40: NLERP is exact at the keys and mid-segment.
    EXPECT_LT(rotationErrorDeg(m.joints[0].rotations[4], nl.rebuilt[4]), 1e-9);
    // The whole turn is 120 deg: SLERP needs the two end keys only.
    EXPECT_EQ(keysWithinTolerance(m, 0, MotionMethod::Slerp, 1e-3), (std::vector<int>{0, 40}));
}

// Channels linear in time: Euler LERP of the file's own channels is exact at any spacing, while
// SLERP between the same keys is not (the motion is no great circle).
TEST(MotionReduction, EulerLerpIsExactOnLinearChannels) {
    const Motion m = makeMotion(1, 61, [](int, int f, int c) { return (c == 0 ? 2.0 : c == 1 ? -1.3 : 0.7) * f; });
    EXPECT_LT(reduceJoint(m, 0, MotionMethod::Euler, {.every = 20}).stats.maxDeg, 1e-9);
    EXPECT_GT(reduceJoint(m, 0, MotionMethod::Slerp, {.every = 20}).stats.maxDeg, 0.05);
    EXPECT_EQ(keysWithinTolerance(m, 0, MotionMethod::Euler, 1e-6), (std::vector<int>{0, 60}));
}

// The tolerance rule over a seeded sweep of smooth random motions: for every method and
// tolerance, no frame exceeds it, the keys start at 0, end at the last frame, increase, and a
// tolerance of half a degree or more keeps fewer keys than frames.
TEST(MotionReduction, ToleranceKeepsEveryFrameWithinIt) {
    std::mt19937_64 rng(0x51e77u);
    std::uniform_real_distribution<double> amp(5.0, 70.0), freq(0.01, 0.12), phase(0.0, 6.3);
    for (int trial = 0; trial < 4; ++trial) {
        double a[3][3][3];
        for (auto& j : a)
            for (auto& c : j) c[0] = amp(rng), c[1] = freq(rng), c[2] = phase(rng);
        const Motion m = makeMotion(3, 240, [&](int j, int f, int c) {
            const double* p = a[j][c];
            return p[0] * std::sin(p[1] * f + p[2]) + 0.3 * p[0] * std::sin(2.7 * p[1] * f);
        });
        for (MotionMethod mm : kMotionMethods)
            for (double tol : {0.02, 0.5, 2.0, 15.0})
                for (int j = 0; j < 3; ++j) {
                    const JointReduction r = reduceJoint(m, j, mm, {.toleranceDeg = tol});
                    EXPECT_LE(r.stats.maxDeg, tol) << motionMethodName(mm) << " tol " << tol << " joint " << j;
                    ASSERT_GE(r.keys.size(), 2u);
                    EXPECT_EQ(r.keys.front(), 0);
                    EXPECT_EQ(r.keys.back(), 239);
                    for (size_t k = 1; k < r.keys.size(); ++k) EXPECT_LT(r.keys[k - 1], r.keys[k]);
                    if (tol >= 0.5) {
                        EXPECT_LT(r.keys.size(), 240u) << motionMethodName(mm) << " tol " << tol;
                    }
                }
    }
}

// At sparse keys SQUAD's C1 curve follows a smooth motion better than piecewise SLERP.
TEST(MotionReduction, SquadBeatsSlerpOnASmoothMotionAtSparseKeys) {
    const Motion m = makeMotion(1, 241, [](int, int f, int c) { return 60 * std::sin(0.03 * f + c); });
    const double slerp = reduceJoint(m, 0, MotionMethod::Slerp, {.every = 24}).stats.rmsDeg;
    const double squad = reduceJoint(m, 0, MotionMethod::Squad, {.every = 24}).stats.rmsDeg;
    EXPECT_LT(squad, slerp);
    EXPECT_LT(keysWithinTolerance(m, 0, MotionMethod::Squad, 0.5).size(),
              keysWithinTolerance(m, 0, MotionMethod::Slerp, 0.5).size());
}

TEST(MotionReduction, MethodNamesRoundTrip) {
    for (MotionMethod m : kMotionMethods) EXPECT_EQ(parseMotionMethod(motionMethodName(m)), m);
    EXPECT_EQ(parseMotionMethod("SQUAD"), MotionMethod::Squad);
    EXPECT_FALSE(parseMotionMethod("form5").has_value());
}

} // namespace
