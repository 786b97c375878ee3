// The BVH reader: rotations composed in the written order (intrinsic) against rotation matrices
// multiplied here, for all six orders over a seeded sweep; the layouts real files use (any names,
// tabs, CRLF, 6 channels everywhere, several roots); and every refusal, with its line and 65.
#include "motion/bvh_reader.hpp"

#include "core/rotation.hpp"
#include "test_support.hpp" // tests/core: elementary rotation matrices

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

namespace {

using namespace slerpviz;

using test::elementary;
using test::maxMatrixDiff;

std::string oneJoint(const std::string& channels, int count, const std::string& rows, int frames = 2) {
    return "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n  CHANNELS " + std::to_string(count) + " " + channels +
           "\n  End Site\n  {\n    OFFSET 0 1 0\n  }\n}\nMOTION\nFrames: " + std::to_string(frames) +
           "\nFrame Time: 0.04\n" + rows;
}

// R = R_first R_second R_third: the rotation of v' = R v, for every order, 200 seeded frames.
TEST(BvhReader, RotationsAreIntrinsicInTheWrittenOrderForAllSixOrders) {
    std::mt19937_64 rng(0x51e77u);
    std::uniform_real_distribution<double> angle(-179.0, 179.0);
    const char* orders[] = {"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"};
    for (const char* order : orders) {
        std::string ch;
        int axes[3];
        for (int i = 0; i < 3; ++i) {
            ch += std::string(i ? " " : "") + order[i] + "rotation";
            axes[i] = order[i] - 'X';
        }
        std::string rows;
        std::vector<glm::dmat3> want;
        for (int f = 0; f < 200; ++f) {
            const double a = angle(rng), b = angle(rng), c = angle(rng);
            rows += std::to_string(a) + " " + std::to_string(b) + " " + std::to_string(c) + "\n";
            // std::to_string keeps 6 decimals: multiply what the file says.
            auto deg = [](double v) { return std::stod(std::to_string(v)) * M_PI / 180.0; };
            want.push_back(elementary(axes[0], deg(a)) * elementary(axes[1], deg(b)) * elementary(axes[2], deg(c)));
        }
        const MotionRead r = parseBvh(oneJoint(ch, 3, rows, 200), "t.bvh");
        ASSERT_TRUE(r.ok) << r.error;
        ASSERT_EQ(r.motion.frames, 200);
        for (int f = 0; f < 200; ++f)
            EXPECT_LT(maxMatrixDiff(toMatrix(r.motion.joints[0].rotations[size_t(f)]), want[size_t(f)]), 1e-12)
                << order << " frame " << f;
    }
}

// The layouts of real files: names with ':' and '_', tabs, CRLF, '{' on the name's line, a BOM,
// positions on every joint, two roots, lowercase channel names, blank lines between rows.
TEST(BvhReader, ReadsTheLayoutsRealFilesUse) {
    const std::string text =
        "\xEF\xBB\xBFHIERARCHY\r\nROOT mixamorig:Hips {\r\n\tOFFSET 1 2 3\r\n"
        "\tCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\r\n"
        "\tJOINT Left_Up_Leg\r\n\t{\r\n\t\tOFFSET 0 -1 0\r\n"
        "\t\tCHANNELS 6 xposition yposition zposition xrotation yrotation zrotation\r\n"
        "\t\tEnd Site\r\n\t\t{\r\n\t\t\tOFFSET 0 -2 0\r\n\t\t}\r\n\t}\r\n}\r\n"
        "ROOT Prop\r\n{\r\n  OFFSET 0 0 0\r\n  CHANNELS 1 Yrotation\r\n}\r\n"
        "MOTION\r\nFrames: 2\r\nFrame Time:\t0.0083333\r\n"
        "1 2 3\t90 0 0  0 0 0 0 45 0 10\r\n\r\n1 2 3 0 0 0 0 0 0 0 0 90 -10\r\n";
    const MotionRead r = parseBvh(text, "m.bvh");
    ASSERT_TRUE(r.ok) << r.error;
    const Motion& m = r.motion;
    ASSERT_EQ(m.joints.size(), 3u);
    EXPECT_EQ(m.joints[0].name, "mixamorig:Hips");
    EXPECT_EQ(m.joints[1].name, "Left_Up_Leg");
    EXPECT_EQ(m.joints[1].parent, 0);
    EXPECT_EQ(m.joints[2].parent, -1);
    EXPECT_TRUE(m.joints[1].hasEndSite);
    EXPECT_EQ(m.joints[1].endSite.y, -2.0);
    EXPECT_EQ(m.joints[0].offset, Vec3d(1, 2, 3));
    EXPECT_DOUBLE_EQ(m.frameTime, 0.0083333);
    EXPECT_EQ(m.frames, 2);
    auto near = [](const Quatd& a, const Quatd& b) { return rotationAngleBetween(a, b) < 1e-12; };
    EXPECT_TRUE(near(m.joints[0].rotations[0], fromAxisAngleDeg({0, 0, 1}, 90)));
    EXPECT_TRUE(near(m.joints[1].rotations[0], fromAxisAngleDeg({0, 1, 0}, 45)));
    EXPECT_TRUE(near(m.joints[1].rotations[1], fromAxisAngleDeg({0, 0, 1}, 90)));
    EXPECT_TRUE(near(m.joints[2].rotations[0], fromAxisAngleDeg({0, 1, 0}, 10)));
    EXPECT_TRUE(near(m.joints[2].rotations[1], fromAxisAngleDeg({0, 1, 0}, -10)));
    EXPECT_EQ(m.joints[1].rotationAxes, (std::vector<int>{0, 1, 2}));
    EXPECT_EQ(m.joints[1].eulerDeg[size_t(3 + 2)], 90.0);
}

// Consecutive frames sit on one side of S^3: 179 deg then -179 deg about z are 2 deg apart.
TEST(BvhReader, FramesAreSignContinuous) {
    const MotionRead r = parseBvh(oneJoint("Zrotation", 1, "179\n-179\n181\n", 3), "t.bvh");
    ASSERT_TRUE(r.ok) << r.error;
    const auto& q = r.motion.joints[0].rotations;
    EXPECT_GT(dot4(q[0], q[1]), 0.99);
    EXPECT_GT(dot4(q[1], q[2]), 0.99);
}

struct Bad {
    const char* name;
    std::string text;
    int line;
    const char* says;
};

std::string motionOf(const std::string& header, const std::string& rest) {
    return "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n" + header + "}\nMOTION\n" + rest;
}

// Every refusal names the file and the line, and is exit code 65.
TEST(BvhReader, RefusesEachBadInputNamingTheLine) {
    const std::string ch3 = "  CHANNELS 3 Zrotation Xrotation Yrotation\n";
    const std::string ok = "Frames: 2\nFrame Time: 0.04\n";
    const std::vector<Bad> cases = {
        {"count vs names", motionOf("  CHANNELS 3 Zrotation Xrotation\n", ok + "0 0\n0 0\n"), 5, "CHANNELS says 3 but the line lists 2"},
        {"row too short", motionOf(ch3, ok + "0 0 0\n0 0\n"), 11, "frame 1 has 2 numbers, the hierarchy's CHANNELS add up to 3"},
        {"row too long", motionOf(ch3, ok + "0 0 0 0\n0 0 0\n"), 10, "frame 0 has 4 numbers"},
        {"fewer rows than Frames", motionOf(ch3, "Frames: 3\nFrame Time: 0.04\n0 0 0\n0 0 0\n"), 8, "Frames: 3 but 2 rows follow"},
        {"more rows than Frames", motionOf(ch3, ok + "0 0 0\n0 0 0\n0 0 0\n"), 12, "more rows than Frames: 2"},
        {"nan", motionOf(ch3, ok + "0 nan 0\n0 0 0\n"), 10, "value 2 'nan' is not a finite number"},
        {"inf", motionOf(ch3, ok + "0 0 0\n0 0 -inf\n"), 11, "is not a finite number"},
        {"not a number", motionOf(ch3, ok + "0 0 0\n0 1.5.2 0\n"), 11, "'1.5.2' is not a number"},
        {"absurd angle", motionOf(ch3, ok + "0 0 0\n0 1e30 0\n"), 11, "angle 1e+30 deg is absurd"},
        {"unknown channel", motionOf("  CHANNELS 3 Zrotation Wrotation Yrotation\n", ok), 5, "unknown channel name 'Wrotation'"},
        {"channel twice", motionOf("  CHANNELS 3 Zrotation Zrotation Yrotation\n", ok), 5, "channel 'Zrotation' listed twice"},
        {"zero frame time", motionOf(ch3, "Frames: 2\nFrame Time: 0\n0 0 0\n0 0 0\n"), 9, "Frame Time: '0' must be more than 0 seconds"},
        {"negative frame time", motionOf(ch3, "Frames: 2\nFrame Time: -0.1\n0 0 0\n0 0 0\n"), 9, "must be more than 0 seconds"},
        {"frame time not a number", motionOf(ch3, "Frames: 2\nFrame Time: fast\n"), 9, "is not a number"},
        {"one frame", motionOf(ch3, "Frames: 1\nFrame Time: 0.1\n0 0 0\n"), 8, "at least 2 frames"},
        {"frames not whole", motionOf(ch3, "Frames: 2.5\nFrame Time: 0.1\n"), 8, "is not a whole number"},
        {"joint twice",
         "HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n CHANNELS 1 Zrotation\n JOINT Arm\n {\n  OFFSET 0 1 0\n  CHANNELS 1 Xrotation\n }\n"
         " JOINT Arm\n {\n  OFFSET 0 1 0\n  CHANNELS 1 Xrotation\n }\n}\nMOTION\n" + ok + "0 0 0\n0 0 0\n",
         11, "joint 'Arm' given twice (first at line 6)"},
        {"name with a space", "HIERARCHY\nROOT Left Arm\n{\n", 2, "joint name 'Left' is followed by 'Arm'"},
        {"no HIERARCHY", "ROOT Hips\n", 1, "must begin with HIERARCHY"},
        {"no MOTION", "HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n}\n", 5, "no MOTION section"},
        {"no OFFSET", "HIERARCHY\nROOT Hips\n{\n CHANNELS 1 Xrotation\n}\nMOTION\n" + ok, 5, "has no OFFSET"},
        {"OFFSET of two", "HIERARCHY\nROOT Hips\n{\n OFFSET 0 0\n}\nMOTION\n" + ok, 4, "OFFSET needs three numbers"},
        {"unclosed joint", "HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\nMOTION\n" + ok, 5, "MOTION inside joint 'Hips'"},
        {"stray word", "HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n ROTATE 1\n}\nMOTION\n" + ok, 5, "found 'ROTATE'"},
        {"no Frames", motionOf(ch3, "Frame Time: 0.1\n"), 8, "Frames: expected"},
    };
    for (const Bad& b : cases) {
        const MotionRead r = parseBvh(b.text, "dir/walk.bvh");
        EXPECT_FALSE(r.ok) << b.name;
        EXPECT_EQ(r.exitCode, 65) << b.name;
        const std::string where = "dir/walk.bvh:" + std::to_string(b.line) + ": ";
        EXPECT_EQ(r.error.rfind(where, 0), 0u) << b.name << ": " << r.error;
        EXPECT_NE(r.error.find(b.says), std::string::npos) << b.name << ": " << r.error;
        EXPECT_TRUE(r.motion.joints.empty()) << b.name;
    }
}

// Frames: claiming a billion rows reserves nothing it does not read: the text bounds the memory.
TEST(BvhReader, AHugeFramesCountCostsOnlyWhatTheTextHolds) {
    const MotionRead r = parseBvh(oneJoint("Zrotation", 1, "1\n2\n", 1000000000), "t.bvh");
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.error.find("Frames: 1000000000 but 2 rows follow"), std::string::npos) << r.error;
}

// Deep nesting is parsed without recursion: 200 000 joints in a chain.
TEST(BvhReader, ADeepChainDoesNotOverflowTheStack) {
    std::string t = "HIERARCHY\n";
    const int n = 200000;
    for (int i = 0; i < n; ++i) t += (i ? "JOINT j" : "ROOT j") + std::to_string(i) + "\n{\nOFFSET 0 1 0\nCHANNELS 0\n";
    for (int i = 0; i < n; ++i) t += "}\n";
    t += "MOTION\nFrames: 2\nFrame Time: 1\n\n\n";
    // Rows with no numbers are blank and skipped, so 0 rows for 2 frames: refused, after parsing.
    const MotionRead r = parseBvh(t, "deep.bvh");
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.error.find("Frames: 2 but 0 rows follow"), std::string::npos) << r.error;
}

} // namespace
