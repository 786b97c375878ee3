// Exported motions read back by the project's own readers: glTF LINEAR is the reduction's SLERP
// at every frame (to float precision), CUBICSPLINE meets SQUAD at its keys and stays near it
// between, BVH re-sampled gives the rebuilt rotations with the file's own channels and positions.
#include "motion/bvh_reader.hpp"
#include "motion/gltf_reader.hpp"
#include "motion/motion_export.hpp"

#include "core/rotation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace {

using namespace slerpviz;

const std::string kDir = SLERPVIZ_MOTION_DIR;

Motion load(const std::string& name, double rate = kDefaultSampleRateHz) {
    MotionRead r = readMotionFile(kDir + "/" + name, rate);
    EXPECT_TRUE(r.ok) << r.error;
    return r.motion;
}

std::vector<JointReduction> reduceAll(const Motion& m, MotionMethod mm, const ReductionRule& rule) {
    std::vector<JointReduction> rs;
    for (size_t j = 0; j < m.joints.size(); ++j) rs.push_back(reduceJoint(m, int(j), mm, rule));
    return rs;
}

// The largest angle, over joints and frames, between a motion read back and the rebuilt curves.
double largestDifference(const Motion& back, const std::vector<JointReduction>& rs) {
    double worst = 0;
    for (size_t j = 0; j < rs.size(); ++j)
        for (size_t f = 0; f < rs[j].rebuilt.size(); ++f)
            worst = std::max(worst, rotationErrorDeg(back.joints[j].rotations[f], rs[j].rebuilt[f]));
    return worst;
}

MotionRead readBack(const std::string& bytes, ExportFormat format, double rate) {
    if (format == ExportFormat::Bvh) return parseBvh(bytes, "back.bvh");
    return parseGltf(bytes, "back.gltf", format == ExportFormat::Glb, rate);
}

// LINEAR samplers on the kept keys are the reduction's SLERP at every frame, .gltf and .glb:
// within float precision (keys and times are stored in float: ~1e-5 deg).
TEST(MotionExport, GltfLinearIsTheReductionsSlerpAtEveryFrame) {
    const Motion m = load("zxy.bvh");
    const auto rs = reduceAll(m, MotionMethod::Slerp, {.toleranceDeg = 0.5});
    for (ExportFormat fmt : {ExportFormat::Gltf, ExportFormat::Glb}) {
        const MotionRead back = readBack(exportGltf(m, rs, fmt == ExportFormat::Glb), fmt, 1.0 / m.frameTime);
        ASSERT_TRUE(back.ok) << back.error;
        EXPECT_TRUE(back.notes.empty());
        ASSERT_EQ(back.motion.frames, m.frames);
        ASSERT_EQ(back.motion.joints.size(), m.joints.size());
        for (size_t j = 0; j < m.joints.size(); ++j) {
            EXPECT_EQ(back.motion.joints[j].name, m.joints[j].name);
            EXPECT_EQ(back.motion.joints[j].parent, m.joints[j].parent);
        }
        EXPECT_LT(largestDifference(back.motion, rs), 2e-5);
    }
}

// CUBICSPLINE with SQUAD's own tangents: equal to SQUAD at the keys, and between them a small
// part of SQUAD's own error away from it (it is a Hermite spline, not SQUAD: README has the
// figures), so that the exported file is as far from the capture as SQUAD is.
TEST(MotionExport, GltfCubicSplineMeetsSquadAtKeysAndStaysNear) {
    const Motion m = load("mixed_orders.bvh");
    const auto rs = reduceAll(m, MotionMethod::Squad, {.every = 6});
    const MotionRead back = readBack(exportGltf(m, rs, false), ExportFormat::Gltf, 1.0 / m.frameTime);
    ASSERT_TRUE(back.ok) << back.error;
    double atKeys = 0;
    for (size_t j = 0; j < rs.size(); ++j)
        for (int k : rs[j].keys)
            atKeys = std::max(atKeys, rotationErrorDeg(back.motion.joints[j].rotations[size_t(k)], rs[j].rebuilt[size_t(k)]));
    EXPECT_LT(atKeys, 2e-5);
    const double between = largestDifference(back.motion, rs);
    double squadError = 0, cubicError = 0;
    for (size_t j = 0; j < rs.size(); ++j) {
        squadError = std::max(squadError, rs[j].stats.maxDeg);
        for (size_t f = 0; f < rs[j].rebuilt.size(); ++f)
            cubicError = std::max(cubicError, rotationErrorDeg(back.motion.joints[j].rotations[f], m.joints[j].rotations[f]));
    }
    // Measured: 0.15 deg from SQUAD where SQUAD is 8.8 deg from the capture (and the spline 8.80).
    EXPECT_LT(between, 0.05 * squadError);
    EXPECT_NEAR(cubicError, squadError, 0.05 * squadError);
    EXPECT_GT(between, atKeys); // between keys it is a different curve
}

// BVH re-sampled: the rebuilt rotations at every frame, the file's channels and positions kept.
TEST(MotionExport, BvhKeepsChannelsAndPositionsAndGivesTheRebuiltRotations) {
    for (const char* file : {"zxy.bvh", "mixed_orders.bvh", "six_channels_crlf.bvh"}) {
        const Motion m = load(file);
        const auto rs = reduceAll(m, MotionMethod::Squad, {.every = 5});
        const MotionRead back = readBack(exportBvh(m, rs), ExportFormat::Bvh, 0);
        ASSERT_TRUE(back.ok) << back.error;
        EXPECT_EQ(back.motion.frameTime, m.frameTime);
        EXPECT_LT(largestDifference(back.motion, rs), 1e-8) << file;
        for (size_t j = 0; j < m.joints.size(); ++j) {
            EXPECT_EQ(back.motion.joints[j].channels, m.joints[j].channels) << file;
            EXPECT_EQ(back.motion.joints[j].positions, m.joints[j].positions) << file;
            EXPECT_EQ(back.motion.joints[j].offset, m.joints[j].offset) << file;
            EXPECT_EQ(back.motion.joints[j].hasEndSite, m.joints[j].hasEndSite) << file;
        }
    }
}

// From a glTF: Z X Y channels, the root's translation as positions; rotations as rebuilt.
TEST(MotionExport, BvhFromGltfGivesTheRebuiltRotations) {
    const Motion m = load("cubic.gltf");
    const auto rs = reduceAll(m, MotionMethod::Slerp, {.toleranceDeg = 1});
    const MotionRead back = readBack(exportBvh(m, rs), ExportFormat::Bvh, 0);
    ASSERT_TRUE(back.ok) << back.error;
    EXPECT_EQ(back.motion.frames, m.frames);
    EXPECT_EQ(back.motion.joints[0].channels, (std::vector<int>{0, 1, 2, 5, 3, 4}));
    EXPECT_EQ(back.motion.joints[1].channels, (std::vector<int>{5, 3, 4}));
    EXPECT_LT(largestDifference(back.motion, rs), 1e-8);
}

// A joint with two rotation channels gets the third (two cannot hold every rebuilt rotation);
// angles are unwrapped: a 720 degree turn about z is written without a jump.
TEST(MotionExport, BvhAddsAThirdAxisToTwoAndUnwrapsAngles) {
    std::string t = "HIERARCHY\nROOT a\n{\n OFFSET 0 0 0\n CHANNELS 1 Zrotation\n JOINT b\n {\n  OFFSET 0 1 0\n"
                    "  CHANNELS 2 Zrotation Xrotation\n }\n}\nMOTION\nFrames: 73\nFrame Time: 0.1\n";
    for (int f = 0; f < 73; ++f) t += std::to_string(10 * f) + " " + std::to_string(3 * f) + " " + std::to_string(2 * f) + "\n";
    const MotionRead r = parseBvh(t, "two.bvh");
    ASSERT_TRUE(r.ok) << r.error;
    const auto rs = reduceAll(r.motion, MotionMethod::Slerp, {.every = 4});
    const MotionRead back = parseBvh(exportBvh(r.motion, rs), "back.bvh");
    ASSERT_TRUE(back.ok) << back.error;
    EXPECT_EQ(back.motion.joints[1].channels, (std::vector<int>{5, 3, 4}));
    EXPECT_LT(largestDifference(back.motion, rs), 1e-8);
    const auto& z = back.motion.joints[0].eulerDeg;
    for (size_t f = 1; f < z.size(); ++f) EXPECT_LT(std::abs(z[f] - z[f - 1]), 180.0) << f;
    EXPECT_NEAR(z.back(), 720.0, 1e-9);
}

TEST(MotionExport, FormatIsTheNamesExtension) {
    EXPECT_EQ(exportFormatFor("a/b.GLTF"), ExportFormat::Gltf);
    EXPECT_EQ(exportFormatFor("b.glb"), ExportFormat::Glb);
    EXPECT_EQ(exportFormatFor("b.bvh"), ExportFormat::Bvh);
    EXPECT_FALSE(exportFormatFor("b.json").has_value());
    EXPECT_FALSE(exportFormatFor("dir.bvh/b").has_value());
}

} // namespace
