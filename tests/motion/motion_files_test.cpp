// Motion files as the project's generator writes them (assets/make_motion.py, run at build time):
// each BVH convention and each glTF sampler kind against the closed form the generator wrote to
// truth.json; then bad glTF made from those files, and the files refused before reading.
#include "motion/gltf_reader.hpp"
#include "motion/motion.hpp"

#include "core/interpolate.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>

#include <sys/stat.h>
#include <unistd.h>

namespace {

using namespace slerpviz;
using nlohmann::json;

const std::string kDir = SLERPVIZ_MOTION_DIR;

std::string slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}
void spit(const std::string& path, const std::string& bytes) {
    std::ofstream(path, std::ios::binary) << bytes;
}

const json& truth() {
    static const json t = json::parse(slurp(kDir + "/truth.json"));
    return t;
}
Quatd wxyz(const json& a) { return Quatd(a[0].get<double>(), a[1].get<double>(), a[2].get<double>(), a[3].get<double>()); }
Quatd xyzw(const json& a) { return Quatd(a[3].get<double>(), a[0].get<double>(), a[1].get<double>(), a[2].get<double>()); }

// A scratch folder of the test's own, removed at the end.
struct Scratch {
    std::string dir;
    Scratch() {
        char t[] = "/tmp/slerpviz-motion-XXXXXX";
        dir = mkdtemp(t);
    }
    ~Scratch() { std::system(("rm -rf '" + dir + "'").c_str()); }
};

// Each BVH convention (ZXY with a 6-channel root; 6 channels everywhere with tabs and CRLF; a
// different order per joint) gives the closed form's rotations: the angles are written with 12
// digits, so within 1e-9 rad.
TEST(MotionFiles, EveryBvhConventionGivesTheClosedForm) {
    const json& t = truth();
    for (const char* file : {"zxy.bvh", "six_channels_crlf.bvh", "mixed_orders.bvh"}) {
        const MotionRead r = readMotionFile(kDir + "/" + file);
        ASSERT_TRUE(r.ok) << r.error;
        const Motion& m = r.motion;
        EXPECT_EQ(m.frames, t["frames"].get<int>()) << file;
        EXPECT_DOUBLE_EQ(m.frameTime, t["frame_time"].get<double>()) << file;
        ASSERT_EQ(m.joints.size(), t["joints"].size()) << file;
        for (size_t j = 0; j < m.joints.size(); ++j) {
            const json& tj = t["joints"][j];
            EXPECT_EQ(m.joints[j].name, tj["name"].get<std::string>());
            EXPECT_EQ(m.joints[j].parent, tj["parent"].get<int>());
            for (int f = 0; f < m.frames; ++f)
                ASSERT_LT(rotationAngleBetween(m.joints[j].rotations[size_t(f)], wxyz(tj["rotations"][size_t(f)])), 1e-9)
                    << file << " joint " << j << " frame " << f;
        }
    }
}

Quatd unitKey(const json& keys, size_t k) {
    const Quatd q = xyzw(keys[k]);
    return q * (1.0 / norm4(q));
}

// LINEAR: at 32 Hz the keys (every 2nd frame) come back as stored, and each frame between is the
// shortest-arc SLERP of its keys at h = 1/2, against core's long-double great-circle reference.
TEST(MotionFiles, GltfLinearIsShortestArcSlerpBetweenKeys) {
    const MotionRead r = readMotionFile(kDir + "/linear.gltf", 32.0);
    ASSERT_TRUE(r.ok) << r.error;
    const json& g = truth()["gltf"];
    EXPECT_EQ(r.motion.frames, truth()["frames"].get<int>());
    EXPECT_EQ(r.motion.animation, "wave");
    for (size_t j = 0; j < r.motion.joints.size(); ++j) {
        const json& keys = g["keys"][j];
        const auto& rot = r.motion.joints[j].rotations;
        for (size_t k = 0; k + 1 < keys.size(); ++k) {
            const Quatd a = unitKey(keys, k), b = unitKey(keys, k + 1);
            EXPECT_LT(rotationAngleBetween(rot[2 * k], a), 1e-12);
            EXPECT_LT(rotationAngleBetween(rot[2 * k + 1], slerpReference(a, b, 0.5)), 1e-12) << j << " " << k;
            // And the keys are the closed form's, to float precision.
            EXPECT_LT(rotationAngleBetween(rot[2 * k], wxyz(truth()["joints"][j]["rotations"][2 * k])), 1e-6);
        }
    }
}

// STEP (in a .glb): a frame between keys holds the key before it.
TEST(MotionFiles, GlbStepHoldsTheKeyBefore) {
    const MotionRead r = readMotionFile(kDir + "/step.glb", 32.0);
    ASSERT_TRUE(r.ok) << r.error;
    const json& keys = truth()["gltf"]["keys"][2];
    const auto& rot = r.motion.joints[2].rotations;
    for (size_t k = 0; k + 1 < keys.size(); ++k) {
        EXPECT_LT(rotationAngleBetween(rot[2 * k], unitKey(keys, k)), 1e-12);
        EXPECT_LT(rotationAngleBetween(rot[2 * k + 1], unitKey(keys, k)), 1e-12);
    }
}

// CUBICSPLINE (external .bin): the Hermite spline of the components with the tangents scaled by
// the key interval (glTF 2.0 Appendix C), normalised, written out here from the stored values;
// with the curve's own tangents it is the closed form within 1e-3 rad (Hermite's error over 1/16 s
// of these sines is ~1.3e-4; tangents not scaled by the interval would be ~0.1 off).
TEST(MotionFiles, GltfCubicSplineIsHermiteOnComponentsThenNormalised) {
    const MotionRead r = readMotionFile(kDir + "/cubic.gltf", 64.0);
    ASSERT_TRUE(r.ok) << r.error;
    const json& g = truth()["gltf"];
    for (size_t j = 0; j < r.motion.joints.size(); ++j) {
        const json& keys = g["keys"][j];
        const json& tan = g["tangents"][j];
        const auto& rot = r.motion.joints[j].rotations;
        const double td = g["times"][1].get<double>() - g["times"][0].get<double>();
        for (size_t k = 0; k + 1 < keys.size(); ++k)
            for (int sub = 0; sub < 4; ++sub) {
                const double s = sub / 4.0, s2 = s * s, s3 = s2 * s;
                const Quatd p = xyzw(keys[k]) * (2 * s3 - 3 * s2 + 1) + xyzw(tan[k]) * (td * (s3 - 2 * s2 + s)) +
                                xyzw(keys[k + 1]) * (-2 * s3 + 3 * s2) + xyzw(tan[k + 1]) * (td * (s3 - s2));
                const Quatd want = p * (1.0 / norm4(p));
                const Quatd& got = rot[4 * k + size_t(sub)];
                EXPECT_LT(rotationAngleBetween(got, want), 1e-12) << j << " " << k << " " << sub;
                if (k % 2 == 0 && sub == 2) {
                    EXPECT_LT(rotationAngleBetween(got, wxyz(truth()["joints"][j]["rotations"][2 * k + 1])), 1e-3);
                }
            }
    }
}

// The default rate is 60 Hz: the 3 s animation is frames 0 .. 180.
TEST(MotionFiles, GltfIsSampledAtSixtyHertzByDefault) {
    const MotionRead r = readMotionFile(kDir + "/linear.gltf");
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_EQ(r.motion.frames, 181);
    EXPECT_DOUBLE_EQ(r.motion.frameTime, 1.0 / 60.0);
}

// The generator's .gltf/.bin pair, edited: the JSON by nlohmann, the buffer byte by byte.
struct Edited {
    Scratch s;
    json doc = json::parse(slurp(kDir + "/cubic.gltf"));
    std::string bin = slurp(kDir + "/cubic.bin");
    MotionRead read() {
        spit(s.dir + "/cubic.bin", bin);
        spit(s.dir + "/e.gltf", doc.dump());
        return readMotionFile(s.dir + "/e.gltf");
    }
    void setFloat(size_t byte, float v) { std::memcpy(&bin[byte], &v, 4); }
    size_t viewStart(int accessor) {
        return doc["bufferViews"][doc["accessors"][accessor]["bufferView"].get<size_t>()]["byteOffset"].get<size_t>();
    }
};

void expectRefused(const MotionRead& r, const std::string& path, const std::string& says) {
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.exitCode, 65);
    EXPECT_NE(r.error.find(path), std::string::npos) << r.error;
    EXPECT_NE(r.error.find(says), std::string::npos) << r.error;
}

TEST(MotionFiles, GltfRefusalsNameTheJsonPath) {
    {
        Edited e;
        e.doc["accessors"][1]["count"] = 100000;
        expectRefused(e.read(), "animations[0].samplers[0].output (accessors[1])", "are out of bufferViews[1]");
    }
    {
        Edited e;
        e.doc["bufferViews"][2]["byteLength"] = 1 << 30;
        expectRefused(e.read(), "bufferViews[2]", "are out of buffers[0]");
    }
    {
        Edited e; // times 0, 1/16, 1/16, ...: not increasing
        e.setFloat(e.viewStart(0) + 2 * 4, 1.0f / 16);
        expectRefused(e.read(), "animations[0].samplers[0].input", "time 0.0625 at [2] is not after 0.0625 at [1]");
    }
    {
        Edited e;
        e.doc["animations"][0]["samplers"][1]["interpolation"] = "SMOOTH";
        expectRefused(e.read(), "animations[0].samplers[1].interpolation", "'SMOOTH' is not STEP, LINEAR or CUBICSPLINE");
    }
    {
        Edited e;
        e.doc["animations"][0]["channels"][1]["target"]["node"] = 0;
        expectRefused(e.read(), "animations[0].channels[1]", "node 0's rotation is animated already by channels[0]");
    }
    {
        Edited e; // key 3's value of joint 0 (element 3 * 3 + 1) made zero
        const size_t at = e.viewStart(1) + (3 * 3 + 1) * 16;
        for (int c = 0; c < 4; ++c) e.setFloat(at + size_t(c) * 4, 0.0f);
        expectRefused(e.read(), "animations[0].samplers[0].output[10]", "has no direction (length 0)");
    }
    {
        Edited e;
        e.doc["buffers"][0]["uri"] = "missing.bin";
        expectRefused(e.read(), "e.gltf", "missing.bin");
    }
    {
        Edited e;
        e.doc["animations"] = json::array();
        expectRefused(e.read(), "animations", "the file has no animation");
    }
}

// A rotation off unit is normalised, with a note saying how far off it was.
TEST(MotionFiles, GltfNonUnitRotationIsNormalisedWithANote) {
    Edited e;
    const size_t at = e.viewStart(1) + (3 * 3 + 1) * 16;
    for (int c = 0; c < 4; ++c) {
        float v;
        std::memcpy(&v, &e.bin[at + size_t(c) * 4], 4);
        e.setFloat(at + size_t(c) * 4, v * 0.9f);
    }
    const MotionRead r = e.read();
    ASSERT_TRUE(r.ok) << r.error;
    ASSERT_EQ(r.notes.size(), 1u);
    EXPECT_NE(r.notes[0].find("animations[0].samplers[0].output[10]: rotation has length 0.89999"), std::string::npos) << r.notes[0];
    EXPECT_NE(r.notes[0].find("(0.10000"), std::string::npos) << r.notes[0]; // 0.9 in float
    EXPECT_NE(r.notes[0].find("from unit), normalised"), std::string::npos) << r.notes[0];
    for (const Quatd& q : r.motion.joints[0].rotations) EXPECT_NEAR(norm4(q), 1.0, 1e-12);
}

// Refused before reading, as scenes are: a FIFO, a directory, a device, a file over 64 MiB; and
// a file that is no motion.
TEST(MotionFiles, RefusesWhatIsNoRegularFileBeforeReading) {
    Scratch s;
    const std::string fifo = s.dir + "/pipe.bvh";
    ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
    MotionRead r = readMotionFile(fifo);
    EXPECT_EQ(r.exitCode, 66);
    EXPECT_NE(r.error.find("pipe.bvh: is a FIFO"), std::string::npos) << r.error;
    ASSERT_EQ(mkdir((s.dir + "/d.gltf").c_str(), 0700), 0);
    r = readMotionFile(s.dir + "/d.gltf");
    EXPECT_EQ(r.exitCode, 66);
    EXPECT_NE(r.error.find("d.gltf: is a directory"), std::string::npos) << r.error;
    ASSERT_EQ(symlink("/dev/zero", (s.dir + "/zero.bvh").c_str()), 0);
    r = readMotionFile(s.dir + "/zero.bvh");
    EXPECT_EQ(r.exitCode, 66);
    EXPECT_NE(r.error.find("not a regular file"), std::string::npos) << r.error;
    const std::string big = s.dir + "/big.bvh";
    spit(big, "");
    ASSERT_EQ(truncate(big.c_str(), (off_t(64) << 20) + 1), 0);
    r = readMotionFile(big);
    EXPECT_EQ(r.exitCode, 65);
    EXPECT_NE(r.error.find("too large"), std::string::npos) << r.error;
    spit(s.dir + "/notes.txt", "hello\n");
    r = readMotionFile(s.dir + "/notes.txt");
    EXPECT_EQ(r.exitCode, 65);
    EXPECT_NE(r.error.find("not a motion file"), std::string::npos) << r.error;
    // Told by its content: a BVH under another name.
    spit(s.dir + "/walk.txt", slurp(kDir + "/zxy.bvh"));
    EXPECT_TRUE(readMotionFile(s.dir + "/walk.txt").ok);
}

} // namespace
