// `slerpviz report --motion` and `slerpviz sample --motion` as a pipeline calls them: the JSON
// against the library's own reduction (the same numbers, bit for bit) and against its schema,
// the CSV's columns against each other, and the exit codes of every refusal.
#include "run_process.hpp"

#include "motion/motion.hpp"
#include "motion/reduction.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>

#include <sys/stat.h>
#include <unistd.h>

namespace {

using namespace slerpviz;
using nlohmann::json;
using test::runProcess;

const std::string kDir = SLERPVIZ_MOTION_DIR;

test::ProcessResult slerpviz(std::vector<std::string> args) {
    args.insert(args.begin(), SLERPVIZ_EXE);
    return runProcess(args);
}

json reportOf(const std::vector<std::string>& args) {
    std::vector<std::string> a{"report", "--json"};
    a.insert(a.end(), args.begin(), args.end());
    const auto r = slerpviz(a);
    EXPECT_EQ(r.exitCode, 0) << r.err;
    return json::parse(r.out);
}

// Every joint and method of the report is reduceJoint's, to the last bit (JSON keeps a double's
// 17 digits); frames, frame time and joints are the file's.
TEST(MotionCommand, ReportIsTheLibrarysReductionForEveryJointAndMethod) {
    const std::string file = kDir + "/zxy.bvh";
    const json j = reportOf({"--motion", file, "--every", "4"});
    const MotionRead m = readMotionFile(file);
    ASSERT_TRUE(m.ok);
    EXPECT_EQ(j["format"], "slerpviz-motion-report");
    EXPECT_EQ(j["version"], 1);
    EXPECT_EQ(j["source"], "bvh");
    EXPECT_EQ(j["frames"], 97);
    EXPECT_EQ(j["frame_time"].get<double>(), 1.0 / 32);
    EXPECT_EQ(j["joint_count"], 6);
    EXPECT_EQ(j["rule"]["every"], 4);
    ASSERT_EQ(j["joints"].size(), 6u);
    EXPECT_EQ(j["joints"][2]["name"], "mixamorig:Neck");
    EXPECT_EQ(j["joints"][2]["parent"], "Spine");
    EXPECT_TRUE(j["joints"][0]["parent"].is_null());
    for (size_t ji = 0; ji < 6; ++ji) {
        const json& methods = j["joints"][ji]["methods"];
        ASSERT_EQ(methods.size(), 5u); // lerp nlerp slerp squad euler: all apply to a BVH
        for (const json& mj : methods) {
            const MotionMethod mm = *parseMotionMethod(mj["method"].get<std::string>());
            const JointReduction r = reduceJoint(m.motion, int(ji), mm, {.every = 4});
            EXPECT_EQ(mj["keys"], 25);
            EXPECT_EQ(mj["key_frames"].get<std::vector<int>>(), r.keys);
            EXPECT_EQ(mj["max_deg"].get<double>(), r.stats.maxDeg);
            EXPECT_EQ(mj["rms_deg"].get<double>(), r.stats.rmsDeg);
            EXPECT_EQ(mj["worst_frame"].get<int>(), r.stats.worstFrame);
            EXPECT_GT(r.stats.maxDeg, 0.0);
        }
    }
}

// The report validates against assets/schema/motion_report.schema.json (python3-jsonschema),
// for a BVH by --every and a glTF by --tolerance, and the schema refuses a report with a field
// it does not know (so it is a check, not a formality).
TEST(MotionCommand, ReportValidatesAgainstItsSchema) {
    const std::string schema = std::string(SLERPVIZ_SOURCE_DIR) + "/assets/schema/motion_report.schema.json";
    char dir[] = "/tmp/slerpviz-motion-cli-XXXXXX";
    ASSERT_NE(mkdtemp(dir), nullptr);
    const std::string out = std::string(dir) + "/r.json";
    auto validate = [&](const std::string& path) {
        return test::runShell("python3 -m jsonschema -i " + test::shellQuote(path) + " " + test::shellQuote(schema) + " 2>&1");
    };
    for (const auto& args : {std::vector<std::string>{"--motion", kDir + "/mixed_orders.bvh", "--every", "3"},
                             std::vector<std::string>{"--motion", kDir + "/cubic.gltf", "--tolerance", "0.5", "--joint", "Spine"}}) {
        std::vector<std::string> a{"report", "--json", "--out", out};
        a.insert(a.end(), args.begin(), args.end());
        const auto r = slerpviz(a);
        ASSERT_EQ(r.exitCode, 0) << r.err;
        const auto v = validate(out);
        EXPECT_EQ(v.exitCode, 0) << v.out;
    }
    json j = json::parse(test::readWholeFile(out));
    j["joints"][0]["methods"][0]["extra"] = 1;
    std::FILE* f = std::fopen(out.c_str(), "w");
    std::fputs(j.dump().c_str(), f);
    std::fclose(f);
    EXPECT_NE(validate(out).exitCode, 0);
    std::remove(out.c_str());
    rmdir(dir);
}

// --tolerance: every method of every joint within it; --joint and --method choose what is listed.
TEST(MotionCommand, ToleranceHoldsForEveryJointAndMethod) {
    const json j = reportOf({"--motion", kDir + "/six_channels_crlf.bvh", "--tolerance", "2"});
    ASSERT_EQ(j["joints"].size(), 6u);
    for (const json& jt : j["joints"])
        for (const json& m : jt["methods"]) {
            EXPECT_LE(m["max_deg"].get<double>(), 2.0) << jt["name"] << " " << m["method"];
            EXPECT_LT(m["keys"].get<int>(), 97) << jt["name"] << " " << m["method"];
        }
    const json one = reportOf({"--motion", kDir + "/zxy.bvh", "--tolerance", "1", "--joint", "Left_Arm",
                               "--method", "squad", "--method", "slerp"});
    ASSERT_EQ(one["joints"].size(), 1u);
    EXPECT_EQ(one["joints"][0]["name"], "Left_Arm");
    ASSERT_EQ(one["joints"][0]["methods"].size(), 2u);
    EXPECT_EQ(one["joints"][0]["methods"][0]["method"], "squad");
    EXPECT_EQ(one["joints"][0]["methods"][1]["method"], "slerp");
}

// A glTF whose LINEAR keys sit on every 2nd frame at 32 Hz is rebuilt exactly by SLERP on those
// same frames: LINEAR is SLERP, and the reduction's SLERP is the file's own curve.
TEST(MotionCommand, GltfLinearKeysAreRebuiltExactlyBySlerp) {
    const json j = reportOf({"--motion", kDir + "/linear.gltf", "--rate", "32", "--every", "2", "--method", "slerp"});
    EXPECT_EQ(j["source"], "gltf");
    EXPECT_EQ(j["animation"], "wave");
    EXPECT_EQ(j["sample_rate_hz"], 32.0);
    for (const json& jt : j["joints"]) EXPECT_LT(jt["methods"][0]["max_deg"].get<double>(), 1e-9) << jt["name"];
    // At every 4th frame the glTF's frames between keys are no longer kept: SLERP misses them.
    const json k = reportOf({"--motion", kDir + "/linear.gltf", "--rate", "32", "--every", "4", "--method", "slerp"});
    EXPECT_GT(k["joints"][0]["methods"][0]["max_deg"].get<double>(), 1e-4);
}

std::vector<std::vector<double>> csvRows(const std::string& text, std::string& header) {
    std::istringstream in(text);
    std::getline(in, header);
    std::vector<std::vector<double>> rows;
    for (std::string line; std::getline(in, line);) {
        std::vector<double> row;
        std::istringstream l(line);
        for (std::string cell; std::getline(l, cell, ',');) row.push_back(std::stod(cell));
        rows.push_back(row);
    }
    return rows;
}

// sample --motion: a row per frame, the captured rotation the reader's, each method's error the
// angle between the row's own captured and rebuilt quaternions; zero at the kept frames.
TEST(MotionCommand, SampleWritesCapturedRebuiltAndErrorPerFrame) {
    const std::string file = kDir + "/zxy.bvh";
    const auto r = slerpviz({"sample", "--motion", file, "--joint", "mixamorig:LeftForeArm", "--every", "8",
                             "--method", "lerp", "--method", "squad", "--out", "-"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    std::string header;
    const auto rows = csvRows(r.out, header);
    EXPECT_EQ(header, "frame,time,captured_w,captured_x,captured_y,captured_z,lerp_w,lerp_x,lerp_y,lerp_z,"
                      "lerp_error_deg,squad_w,squad_x,squad_y,squad_z,squad_error_deg");
    ASSERT_EQ(rows.size(), 97u);
    const MotionRead m = readMotionFile(file);
    const Joint& jt = m.motion.joints[size_t(m.motion.jointIndex("mixamorig:LeftForeArm"))];
    double lerpNormMin = 2;
    for (size_t f = 0; f < rows.size(); ++f) {
        const auto& row = rows[f];
        ASSERT_EQ(row.size(), 16u);
        EXPECT_EQ(row[0], double(f));
        EXPECT_DOUBLE_EQ(row[1], f / 32.0);
        const Quatd c(row[2], row[3], row[4], row[5]);
        EXPECT_EQ(c, jt.rotations[f]);
        for (size_t at : {6u, 11u}) {
            const Quatd q(row[at], row[at + 1], row[at + 2], row[at + 3]);
            EXPECT_NEAR(row[at + 4], rotationErrorDeg(c, q), 1e-12);
            if (f % 8 == 0) {
                EXPECT_LT(row[at + 4], 1e-9);
            }
            if (at == 6) lerpNormMin = std::min(lerpNormMin, norm4(q));
        }
    }
    EXPECT_LT(lerpNormMin, 0.9999); // the raw LERP's quaternion, as it is
}

TEST(MotionCommand, RefusalsHaveTheirExitCodes) {
    const std::string bvh = kDir + "/zxy.bvh";
    struct Case {
        std::vector<std::string> args;
        int code;
        const char* says;
    };
    char dir[] = "/tmp/slerpviz-motion-cli-XXXXXX";
    ASSERT_NE(mkdtemp(dir), nullptr);
    const std::string bad = std::string(dir) + "/bad.bvh";
    {
        std::FILE* f = std::fopen(bad.c_str(), "w");
        std::fputs("HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n CHANNELS 3 Zrotation Xrotation Yrotation\n}\nMOTION\n"
                   "Frames: 2\nFrame Time: 0.1\n0 0 0\n0 0\n", f);
        std::fclose(f);
    }
    const std::string fifo = std::string(dir) + "/p.bvh";
    ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
    const std::vector<Case> cases = {
        {{"report", "--motion", bvh}, 64, "needs one of --every N and --tolerance DEG"},
        {{"report", "--motion", bvh, "--every", "2", "--tolerance", "1"}, 64, "needs one of"},
        {{"report", "--motion", bvh, "--every", "0"}, 64, "--every must be 1 or more"},
        {{"report", "--motion", bvh, "--tolerance", "0"}, 64, "--tolerance must be in [1e-06, 180]"},
        {{"report", "--motion", bvh, "--every", "2", "--joint", "Head"}, 64, "--joint 'Head': no such joint in"},
        {{"report", "--motion", bvh, "--every", "2", "--method", "form5"}, 64, "--method: unknown method 'form5'"},
        {{"report", "--motion", kDir + "/step.glb", "--every", "2", "--method", "euler"}, 64, "a glTF has none"},
        {{"report", "--motion", kDir + "/step.glb", "--every", "2", "--rate", "0.5"}, 64, "--rate must be in [1, 1000]"},
        {{"report", "--motion", bad, "--every", "2"}, 65, "bad.bvh:11: frame 1 has 2 numbers"},
        {{"report", "--motion", std::string(dir) + "/none.bvh", "--every", "2"}, 66, "none.bvh"},
        {{"report", "--motion", fifo, "--every", "2"}, 66, "is a FIFO"},
        {{"sample", "--motion", bvh, "--every", "2", "--out", "-"}, 64, "--joint is required"},
        {{"report", "--motion", bvh, "--every", "2", "--p", "1,0,0,0"}, 64, "--p"},
    };
    for (const Case& c : cases) {
        const auto r = slerpviz(c.args);
        EXPECT_EQ(r.exitCode, c.code) << c.args.back() << ": " << r.err;
        EXPECT_NE(r.err.find(c.says), std::string::npos) << r.err;
        EXPECT_TRUE(r.out.empty()) << r.out;
    }
    std::remove(bad.c_str());
    std::remove(fifo.c_str());
    rmdir(dir);
}

// `report --help` tells of --motion; `report --motion x --help` lists the motion flags.
TEST(MotionCommand, HelpTellsOfMotion) {
    EXPECT_NE(slerpviz({"report", "--help"}).out.find("--motion FILE"), std::string::npos);
    const auto h = slerpviz({"report", "--motion", "x.bvh", "--help"});
    EXPECT_EQ(h.exitCode, 0);
    for (const char* flag : {"--every", "--tolerance", "--joint", "--method", "--rate", "--json"})
        EXPECT_NE(h.out.find(flag), std::string::npos) << flag;
    EXPECT_NE(slerpviz({"sample", "--motion", "x.bvh", "--help"}).out.find("--joint"), std::string::npos);
}

// export: the file written is what the readers read back as the reduction's curve (glTF LINEAR
// at 32 Hz is SLERP of the kept keys to float precision; BVH every rebuilt frame).
TEST(MotionCommand, ExportWritesTheReducedMotion) {
    char dir[] = "/tmp/slerpviz-motion-cli-XXXXXX";
    ASSERT_NE(mkdtemp(dir), nullptr);
    const std::string src = kDir + "/zxy.bvh";
    const MotionRead m = readMotionFile(src);
    ASSERT_TRUE(m.ok);
    for (const char* name : {"r.gltf", "r.glb", "r.bvh"}) {
        const std::string out = std::string(dir) + "/" + name;
        for (const char* method : {"slerp", "squad"}) {
            const auto r = slerpviz({"export", "--motion", src, "--tolerance", "0.5", "--method", method, "--out", out});
            ASSERT_EQ(r.exitCode, 0) << r.err;
            const MotionRead back = readMotionFile(out, 32.0);
            ASSERT_TRUE(back.ok) << back.error;
            ASSERT_EQ(back.motion.frames, 97);
            const MotionMethod mm = *parseMotionMethod(method);
            const bool exact = mm == MotionMethod::Slerp || std::string(name) == "r.bvh";
            for (size_t j = 0; j < m.motion.joints.size(); ++j) {
                const JointReduction red = reduceJoint(m.motion, int(j), mm, {.toleranceDeg = 0.5});
                double worst = 0;
                for (int f = 0; f < 97; ++f)
                    worst = std::max(worst, rotationErrorDeg(back.motion.joints[j].rotations[size_t(f)], red.rebuilt[size_t(f)]));
                // SQUAD in glTF is a Hermite spline through SQUAD's keys with its tangents.
                EXPECT_LT(worst, exact ? 2e-5 : 0.5) << name << " " << method << " joint " << j;
            }
        }
        std::remove(out.c_str());
    }
    EXPECT_EQ(test::readWholeFile(src).substr(0, 9), "HIERARCHY"); // the input untouched
    const std::string glb = std::string(dir) + "/x.glb";
    ASSERT_EQ(slerpviz({"export", "--motion", src, "--every", "4", "--out", glb}).exitCode, 0);
    EXPECT_EQ(test::readWholeFile(glb).substr(0, 4), "glTF");
    std::remove(glb.c_str());
    const std::vector<std::pair<std::vector<std::string>, int>> bad = {
        {{"--every", "4", "--out", std::string(dir) + "/x.json"}, 64},
        {{"--every", "4", "--method", "nlerp", "--out", std::string(dir) + "/x.gltf"}, 64},
        {{"--every", "4", "--method", "slerp", "--method", "squad", "--out", std::string(dir) + "/x.gltf"}, 64},
        {{"--every", "4", "--out", src}, 64},
        {{"--every", "4", "--out", std::string(dir) + "/no/such/x.bvh"}, 73},
        {{"--out", std::string(dir) + "/x.bvh"}, 64},
    };
    for (const auto& [args, code] : bad) {
        std::vector<std::string> a{"export", "--motion", src};
        a.insert(a.end(), args.begin(), args.end());
        const auto r = slerpviz(a);
        EXPECT_EQ(r.exitCode, code) << args.back() << ": " << r.err;
        EXPECT_FALSE(r.err.empty());
    }
    EXPECT_NE(slerpviz({"--help"}).out.find("export"), std::string::npos);
    rmdir(dir);
}

// A scene file's "motion", its path relative to the scene file (run from another folder): report
// --scene and sample --scene give what the flags give.
TEST(MotionCommand, ASceneFilesMotionIsReportedAndSampled) {
    char dir[] = "/tmp/slerpviz-motion-cli-XXXXXX";
    ASSERT_NE(mkdtemp(dir), nullptr);
    const std::string d = dir;
    ASSERT_EQ(test::runShell("mkdir " + test::shellQuote(d + "/lesson") + " && cp " + test::shellQuote(kDir + "/zxy.bvh") +
                             " " + test::shellQuote(d + "/lesson/walk.bvh")).exitCode, 0);
    auto scene = [&](const std::string& motion) {
        std::FILE* f = std::fopen((d + "/lesson/s.json").c_str(), "w");
        std::fprintf(f, R"({"format": "slerpviz-scene", "version": 1, "keys": [{"time": 0, "quat": [1, 0, 0, 0]},
            {"time": 1, "quat": [0, 0, 0, 1]}], "motion": %s})", motion.c_str());
        std::fclose(f);
    };
    scene(R"({"file": "walk.bvh", "tolerance_deg": 0.5})");
    const auto viaScene = test::runShell("cd / && " + test::shellQuote(SLERPVIZ_EXE) + " report --json --scene " +
                                         test::shellQuote(d + "/lesson/s.json"));
    ASSERT_EQ(viaScene.exitCode, 0) << viaScene.err;
    const json a = json::parse(viaScene.out);
    const json b = reportOf({"--motion", d + "/lesson/walk.bvh", "--tolerance", "0.5"});
    EXPECT_EQ(a["joints"], b["joints"]);
    EXPECT_EQ(a["rule"], b["rule"]);
    EXPECT_EQ(a["file"], d + "/lesson/walk.bvh");
    scene(R"({"file": "walk.bvh", "joint": "Spine", "every": 8})");
    const auto csv = slerpviz({"sample", "--scene", d + "/lesson/s.json", "--out", "-"});
    ASSERT_EQ(csv.exitCode, 0) << csv.err;
    EXPECT_EQ(csv.out, slerpviz({"sample", "--motion", d + "/lesson/walk.bvh", "--joint", "Spine", "--every", "8",
                                 "--out", "-"}).out);
    scene(R"({"file": "gone.bvh", "every": 8})");
    const auto gone = slerpviz({"report", "--scene", d + "/lesson/s.json"});
    EXPECT_EQ(gone.exitCode, 66);
    EXPECT_NE(gone.err.find("lesson/gone.bvh"), std::string::npos) << gone.err;
    test::runShell("rm -rf " + test::shellQuote(d));
}

} // namespace
