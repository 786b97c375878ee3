// `slerpviz report --motion FILE` and `slerpviz sample --motion FILE`: keyframe reduction of a
// BVH or glTF motion, measured against its captured frames. The report gives, per joint and
// method, the kept keys and their error (text, or JSON of schema assets/schema/
// motion_report.schema.json); the sample gives one joint's captured and rebuilt rotations per
// frame as CSV. report and sample hand over here when --motion is among their flags.
#include "motion_command.hpp"

#include "cli_common.hpp"
#include "exit_codes.hpp"

#include "io/files.hpp"
#include "io/output_file.hpp"
#include "io/quote.hpp"
#include "motion/gltf_reader.hpp"
#include "motion/motion_export.hpp"
#include "motion/reduction.hpp"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

namespace slerpviz {

namespace {

using nlohmann::json;

// The flags both commands take, declared and checked once.
struct MotionFlags {
    std::string file, out;
    std::vector<std::string> jointNames, methodNames;
    std::optional<int> every;
    std::optional<double> tolerance;
    double rate = kDefaultSampleRateHz;
    // Checked.
    Motion motion;
    std::vector<int> joints;
    std::vector<MotionMethod> methods;
    ReductionRule rule;
};

std::string methodList() {
    std::vector<std::string> names;
    for (MotionMethod m : kMotionMethods) names.emplace_back(motionMethodName(m));
    return orList(names);
}

enum class JointFlag { Many, One, None };

void addMotionFlags(CLI::App& app, MotionFlags& f, JointFlag joints) {
    app.add_option("--motion", f.file, "motion file: .bvh, .gltf or .glb")->required();
    if (joints != JointFlag::None) {
        auto* j = app.add_option("--joint", f.jointNames,
                                 joints == JointFlag::One ? "the joint sampled, by its name in the file"
                                                          : "joint reported, repeatable, by its name in the file (default: every joint)");
        if (joints == JointFlag::One) j->required()->expected(1);
    }
    if (joints == JointFlag::None)
        app.add_option("--method", f.methodNames,
                       "slerp (glTF LINEAR samplers; the default) or squad (CUBICSPLINE with SQUAD's own "
                       "tangents at the keys)");
    else
        app.add_option("--method", f.methodNames,
                       "method between the kept keys, repeatable: " + methodList() +
                           " (default: all; euler, on the file's own channels, for BVH only)");
    app.add_option("--every", f.every, "keep frames 0, N, 2N, ... and the last (N from 1)");
    app.add_option("--tolerance", f.tolerance,
                   "keep, per joint and method, the fewest keys found (greedy) such that every "
                   "frame is within DEG degrees of the captured one");
    app.add_option("--rate", f.rate, "glTF: frames a second at which the file's curves are sampled (1 to 1000, default 60)");
}

std::string num(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.9g", v);
    return buf;
}

// The checks, then the file read: -1 to go on, else the exit code (the message printed).
int loadMotion(const char* cmd, MotionFlags& f) {
    if (f.every.has_value() == f.tolerance.has_value())
        return fail(cmd, kExitUsage, "--motion needs one of --every N and --tolerance DEG");
    if (f.every && (*f.every < 1)) return fail(cmd, kExitUsage, "--every must be 1 or more (got " + std::to_string(*f.every) + ")");
    if (f.tolerance && !(*f.tolerance >= kMinToleranceDeg && *f.tolerance <= kMaxToleranceDeg))
        return fail(cmd, kExitUsage, "--tolerance must be in [" + num(kMinToleranceDeg) + ", " + num(kMaxToleranceDeg) +
                                         "] degrees (got " + num(*f.tolerance) + ")");
    if (!(f.rate >= kMinSampleRateHz && f.rate <= kMaxSampleRateHz))
        return fail(cmd, kExitUsage, "--rate must be in [1, 1000] Hz (got " + num(f.rate) + ")");
    for (const std::string& n : f.methodNames) {
        const auto m = parseMotionMethod(n);
        if (!m) return fail(cmd, kExitUsage, "--method: unknown method " + quotedValue(n) + " (expected " + methodList() + ")");
        if (std::find(f.methods.begin(), f.methods.end(), *m) == f.methods.end()) f.methods.push_back(*m);
    }
    if (f.every) f.rule.every = *f.every;
    else f.rule.toleranceDeg = *f.tolerance;

    setActivity("reading the motion");
    MotionRead r = readMotionFile(f.file, f.rate);
    if (!r.ok) return fail(cmd, r.exitCode, r.error);
    for (const std::string& n : r.notes) note(cmd, n);
    f.motion = std::move(r.motion);
    const Motion& m = f.motion;
    if (f.methods.empty()) {
        for (MotionMethod mm : kMotionMethods)
            if (methodApplies(m, mm)) f.methods.push_back(mm);
    }
    for (MotionMethod mm : f.methods)
        if (!methodApplies(m, mm))
            return fail(cmd, kExitUsage, std::string("--method ") + motionMethodName(mm) +
                                             ": Euler LERP runs on a BVH's own Euler channels; a glTF has none");
    for (const std::string& n : f.jointNames) {
        const int j = m.jointIndex(n);
        if (j < 0) {
            std::vector<std::string> names;
            for (size_t i = 0; i < m.joints.size() && i < 12; ++i) names.push_back(m.joints[i].name);
            if (m.joints.size() > 12) names.push_back("... (" + std::to_string(m.joints.size()) + " in all)");
            std::string list;
            for (const std::string& s : names) list += (list.empty() ? "" : ", ") + s;
            return fail(cmd, kExitUsage, "--joint " + quotedValue(n) + ": no such joint in " + shownPath(f.file) + " (" + list + ")");
        }
        f.joints.push_back(j);
    }
    if (f.joints.empty())
        for (size_t j = 0; j < m.joints.size(); ++j) f.joints.push_back(int(j));
    return -1;
}

// Parses the flags, then reads the motion: -1 to go on, else the exit code.
int parseAndLoad(const char* cmd, CLI::App& app, MotionFlags& f, const std::string& out, int argc, char** argv) {
    if (int rc = parseCli(app, argc, argv); rc >= 0) return rc;
    if (std::string e = outputClobbersInput(out, {f.file}); !e.empty()) return fail(cmd, kExitUsage, e);
    return loadMotion(cmd, f);
}

json reportJson(const MotionFlags& f, const std::vector<std::vector<JointReduction>>& rows) {
    const Motion& m = f.motion;
    json j;
    j["format"] = "slerpviz-motion-report";
    j["version"] = 1;
    j["file"] = f.file;
    j["source"] = m.format == MotionFormat::Bvh ? "bvh" : "gltf";
    if (m.format == MotionFormat::Gltf) {
        j["animation"] = m.animation;
        j["sample_rate_hz"] = f.rate;
    }
    j["frames"] = m.frames;
    j["frame_time"] = m.frameTime;
    j["joint_count"] = m.joints.size();
    j["rule"] = f.rule.every > 0 ? json{{"every", f.rule.every}} : json{{"tolerance_deg", f.rule.toleranceDeg}};
    j["joints"] = json::array();
    for (size_t i = 0; i < f.joints.size(); ++i) {
        const Joint& jt = m.joints[size_t(f.joints[i])];
        json row{{"name", jt.name}, {"parent", jt.parent >= 0 ? json(m.joints[size_t(jt.parent)].name) : json(nullptr)}};
        row["methods"] = json::array();
        for (const JointReduction& r : rows[i])
            row["methods"].push_back({{"method", motionMethodName(r.method)},
                                      {"keys", r.keys.size()},
                                      {"key_frames", r.keys},
                                      {"max_deg", r.stats.maxDeg},
                                      {"rms_deg", r.stats.rmsDeg},
                                      {"worst_frame", r.stats.worstFrame},
                                      {"worst_time", m.timeOf(r.stats.worstFrame)}});
        j["joints"].push_back(row);
    }
    return j;
}

std::string reportText(const MotionFlags& f, const std::vector<std::vector<JointReduction>>& rows) {
    const Motion& m = f.motion;
    char buf[512];
    std::snprintf(buf, sizeof buf, "%s: %d frames, %.6g s a frame, %zu joints; %s\n", f.file.c_str(), m.frames,
                  m.frameTime, m.joints.size(),
                  f.rule.every > 0 ? ("every " + std::to_string(f.rule.every) + " frames").c_str()
                                   : ("tolerance " + num(f.rule.toleranceDeg) + " deg").c_str());
    std::string t = buf;
    std::snprintf(buf, sizeof buf, "%-28s %-6s %7s %12s %12s %11s\n", "joint", "method", "keys", "max deg", "rms deg",
                  "worst frame");
    t += buf;
    for (size_t i = 0; i < f.joints.size(); ++i)
        for (const JointReduction& r : rows[i]) {
            std::snprintf(buf, sizeof buf, "%-28s %-6s %7zu %12.6f %12.6f %11d\n",
                          clipped(m.joints[size_t(f.joints[i])].name, 28).c_str(), motionMethodName(r.method),
                          r.keys.size(), r.stats.maxDeg, r.stats.rmsDeg, r.stats.worstFrame);
            t += buf;
        }
    return t;
}

// A scene file's "motion" as the flags would give it: -1 to go on, else the exit code.
int flagsOfScene(const char* cmd, const SceneState::Motion& sm, MotionFlags& f) {
    f.file = sm.path;
    if (!sm.joint.empty()) f.jointNames = {sm.joint};
    if (sm.every > 0) f.every = sm.every;
    else f.tolerance = sm.toleranceDeg;
    return loadMotion(cmd, f);
}

int writeReport(const char* kCmd, const MotionFlags& f, bool asJson, const std::string& out);
int writeSample(const char* kCmd, const MotionFlags& f);

} // namespace

int reportSceneMotion(const SceneState::Motion& sm, bool asJson, const std::string& out) {
    MotionFlags f;
    if (int rc = flagsOfScene("report", sm, f); rc >= 0) return rc;
    return writeReport("report", f, asJson, out);
}

int sampleSceneMotion(const SceneState::Motion& sm, const std::string& out) {
    MotionFlags f;
    f.out = out;
    if (int rc = flagsOfScene("sample", sm, f); rc >= 0) return rc;
    f.joints.resize(1); // the joint named, else the first
    return writeSample("sample", f);
}

bool motionFlagGiven(int argc, char** argv) {
    for (int i = 1; i < argc; ++i)
        if (std::strcmp(argv[i], "--motion") == 0 || std::strncmp(argv[i], "--motion=", 9) == 0) return true;
    return false;
}

int runMotionReportCommand(int argc, char** argv) {
    constexpr const char* kCmd = "report";
    CLI::App app{"Keyframe reduction of a motion file (BVH, glTF 2.0): for each joint and method, the "
                 "frames kept (--every N or --tolerance DEG), and the rebuilt motion's largest and RMS "
                 "error against the captured frames, in degrees, with the frame of the largest; text, "
                 "or JSON (--json, format slerpviz-motion-report, version 1).",
                 "slerpviz report --motion"};
    MotionFlags f;
    addMotionFlags(app, f, JointFlag::Many);
    bool asJson = false;
    std::string out = "-";
    app.add_flag("--json", asJson, "JSON (format slerpviz-motion-report, version 1) instead of text");
    app.add_option("--out", out, "output file, or - for standard output (default)");
    if (int rc = parseAndLoad(kCmd, app, f, out, argc, argv); rc >= 0) return rc;
    return writeReport(kCmd, f, asJson, out);
}

namespace {
int writeReport(const char* kCmd, const MotionFlags& f, bool asJson, const std::string& out) {
    setActivity("reducing the motion");
    std::vector<std::vector<JointReduction>> rows;
    for (int j : f.joints) {
        rows.emplace_back();
        for (MotionMethod m : f.methods) {
            JointReduction r = reduceJoint(f.motion, j, m, f.rule);
            r.rebuilt = {}; // the report needs the numbers only: memory stays one joint's curve
            rows.back().push_back(std::move(r));
        }
    }
    const std::string text = asJson ? reportJson(f, rows).dump(2) + "\n" : reportText(f, rows);
    if (std::string e = writeFileAtomic(out, text); !e.empty()) return fail(kCmd, kExitCantCreate, e);
    return kExitOk;
}
} // namespace

int runMotionSampleCommand(int argc, char** argv) {
    constexpr const char* kCmd = "sample";
    CLI::App app{"One joint of a motion file (BVH, glTF 2.0) as CSV, a row per frame: frame, time (s), the "
                 "captured rotation w,x,y,z, then for each method the rotation rebuilt from the kept keys "
                 "(--every N or --tolerance DEG) w,x,y,z and its error in degrees. LERP's rebuilt "
                 "quaternion is raw (its norm dips); its error is that of the rotation it stands for.",
                 "slerpviz sample --motion"};
    MotionFlags f;
    addMotionFlags(app, f, JointFlag::One);
    app.add_option("--out", f.out, "output CSV file, or - for standard output")->required();
    if (int rc = parseAndLoad(kCmd, app, f, f.out, argc, argv); rc >= 0) return rc;
    return writeSample(kCmd, f);
}

namespace {
int writeSample(const char* kCmd, const MotionFlags& f) {
    setActivity("reducing the motion");
    const Motion& m = f.motion;
    const int joint = f.joints.front();
    std::vector<JointReduction> rs;
    for (MotionMethod mm : f.methods) rs.push_back(reduceJoint(m, joint, mm, f.rule));

    setActivity("writing the CSV");
    OutputFile file(f.out);
    if (!file.ok()) return fail(kCmd, kExitCantCreate, file.error());
    std::string head = "frame,time,captured_w,captured_x,captured_y,captured_z";
    for (const JointReduction& r : rs) {
        const std::string n = motionMethodName(r.method);
        head += "," + n + "_w," + n + "_x," + n + "_y," + n + "_z," + n + "_error_deg";
    }
    bool ok = file.write(head + "\n");
    char buf[256];
    std::string line;
    for (int fr = 0; fr < m.frames && ok; ++fr) {
        const Quatd& c = m.joints[size_t(joint)].rotations[size_t(fr)];
        std::snprintf(buf, sizeof buf, "%d,%.17g,%.17g,%.17g,%.17g,%.17g", fr, m.timeOf(fr), c.w, c.x, c.y, c.z);
        line = buf;
        for (const JointReduction& r : rs) {
            const Quatd& q = r.rebuilt[size_t(fr)];
            std::snprintf(buf, sizeof buf, ",%.17g,%.17g,%.17g,%.17g,%.17g", q.w, q.x, q.y, q.z, rotationErrorDeg(c, q));
            line += buf;
        }
        ok = file.write(line + "\n");
    }
    if (std::string err = file.commit(); !err.empty()) return fail(kCmd, kExitCantCreate, err);
    return kExitOk;
}
} // namespace

int runMotionExportCommand(int argc, char** argv) {
    constexpr const char* kCmd = "export";
    CLI::App app{"A motion file (BVH, glTF 2.0) reduced to the kept keys (--every N or --tolerance DEG) "
                 "and written as glTF (.gltf with its buffer inside, .glb) with only those keys, LINEAR "
                 "for slerp and CUBICSPLINE for squad, or as BVH (.bvh) re-sampled at every frame.",
                 "slerpviz export"};
    MotionFlags f;
    addMotionFlags(app, f, JointFlag::None);
    app.add_option("--out", f.out, "output file: .gltf, .glb or .bvh (- is refused: the format is the name's)")
        ->required();
    if (int rc = parseCli(app, argc, argv); rc >= 0) return rc;
    const auto format = exportFormatFor(f.out);
    if (!format) return fail(kCmd, kExitUsage, "--out " + quotedValue(f.out) + ": expected a .gltf, .glb or .bvh name");
    if (f.methodNames.size() > 1) return fail(kCmd, kExitUsage, "--method: export writes one method, slerp or squad");
    if (f.methodNames.empty()) f.methodNames = {"slerp"};
    const auto m = parseMotionMethod(f.methodNames[0]);
    if (m != MotionMethod::Slerp && m != MotionMethod::Squad)
        return fail(kCmd, kExitUsage, "--method " + quotedValue(f.methodNames[0]) + ": export writes slerp or squad");
    if (std::string e = outputClobbersInput(f.out, {f.file}); !e.empty()) return fail(kCmd, kExitUsage, e);
    if (int rc = loadMotion(kCmd, f); rc >= 0) return rc;

    setActivity("reducing the motion");
    std::vector<JointReduction> rs;
    for (size_t j = 0; j < f.motion.joints.size(); ++j) {
        rs.push_back(reduceJoint(f.motion, int(j), *m, f.rule));
        if (*format != ExportFormat::Bvh) rs.back().rebuilt = {}; // glTF holds the keys alone
    }
    setActivity("writing the motion");
    const std::string bytes = *format == ExportFormat::Bvh ? exportBvh(f.motion, rs)
                                                           : exportGltf(f.motion, rs, *format == ExportFormat::Glb);
    if (std::string e = writeFileAtomic(f.out, bytes); !e.empty()) return fail(kCmd, kExitCantCreate, e);
    return kExitOk;
}

} // namespace slerpviz
