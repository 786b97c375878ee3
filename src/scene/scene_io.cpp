// JSON reading and writing of SceneState with nlohmann::json.
#include "scene_io.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>
#include <sys/stat.h>
#include <unistd.h>

namespace slerpviz {

using nlohmann::json;

namespace {

// Thrown inside the loader with the field path; turned into SceneLoad.error.
struct FieldError {
    std::string message;
};

[[noreturn]] void fail(const std::string& where, const std::string& what) {
    throw FieldError{where + ": " + what};
}

const char* typeName(const json& j) { return j.type_name(); }

double number(const json& j, const std::string& where) {
    if (!j.is_number()) fail(where, std::string("expected a number, got ") + typeName(j));
    const double v = j.get<double>();
    if (!std::isfinite(v)) fail(where, "not a finite number");
    return v;
}

bool boolean(const json& j, const std::string& where) {
    if (!j.is_boolean()) fail(where, std::string("expected true or false, got ") + typeName(j));
    return j.get<bool>();
}

std::string string(const json& j, const std::string& where) {
    if (!j.is_string()) fail(where, std::string("expected a string, got ") + typeName(j));
    return j.get<std::string>();
}

const json& object(const json& j, const std::string& where) {
    if (!j.is_object()) fail(where, std::string("expected an object, got ") + typeName(j));
    return j;
}

std::vector<double> numbers(const json& j, size_t n, const std::string& where) {
    if (!j.is_array() || j.size() != n)
        fail(where, "expected an array of " + std::to_string(n) + " numbers");
    std::vector<double> out;
    for (size_t i = 0; i < n; ++i) out.push_back(number(j[i], where + "[" + std::to_string(i) + "]"));
    return out;
}

void rejectUnknown(const json& obj, const std::set<std::string>& known, const std::string& where) {
    for (auto it = obj.begin(); it != obj.end(); ++it)
        if (!known.count(it.key()))
            fail(where.empty() ? it.key() : where + "." + it.key(), "unknown field");
}

// Unit vector of a non-zero finite axis. Scaled by its largest component first: |a|^2 of an axis
// like [1e-200, 0, 0] underflows to 0 and glm::normalize would return NaN.
Vec3d unitAxis(const std::vector<double>& a) {
    const double m = std::max({std::abs(a[0]), std::abs(a[1]), std::abs(a[2])});
    return glm::normalize(Vec3d(a[0] / m, a[1] / m, a[2] / m));
}

Quatd readKeyRotation(const json& k, const std::string& where) {
    const bool hasQuat = k.contains("quat");
    const bool hasAxis = k.contains("axis");
    if (hasQuat == hasAxis)
        fail(where, "give exactly one of \"quat\" [w,x,y,z] or \"axis\" with \"angle_deg\"/\"angle_rad\"");
    if (hasQuat) {
        const auto v = numbers(k["quat"], 4, where + ".quat");
        const auto unit = safeNormalize(Quatd(v[0], v[1], v[2], v[3]));
        if (!unit) fail(where + ".quat", "zero-length quaternion");
        return *unit;
    }
    const auto a = numbers(k["axis"], 3, where + ".axis");
    if (a[0] == 0.0 && a[1] == 0.0 && a[2] == 0.0) fail(where + ".axis", "zero-length axis");
    const bool deg = k.contains("angle_deg"), rad = k.contains("angle_rad");
    if (deg == rad) fail(where, "axis needs exactly one of \"angle_deg\" or \"angle_rad\"");
    const Vec3d axis = unitAxis(a);
    return deg ? fromAxisAngleDeg(axis, number(k["angle_deg"], where + ".angle_deg"))
               : fromAxisAngleRad(axis, number(k["angle_rad"], where + ".angle_rad"));
}

const char* pathName(Path p) { return p == Path::Shortest ? "shortest" : "as-given"; }
const char* playModeName(PlayMode m) {
    return m == PlayMode::Once ? "once" : m == PlayMode::Loop ? "loop" : "pingpong";
}

SceneState readScene(const json& root) {
    object(root, "(document)");
    rejectUnknown(root,
                  {"format", "version", "keys", "methods", "sequence", "sign_align", "path",
                   "euler_order", "h", "extrapolate", "ticks", "trace_axis", "duration_s", "play",
                   "view", "camera", "model"},
                  "");
    if (!root.contains("format")) fail("format", "missing (expected \"slerpviz-scene\")");
    if (string(root["format"], "format") != kSceneFormat)
        fail("format", "expected \"slerpviz-scene\", got \"" + root["format"].get<std::string>() + "\"");
    if (!root.contains("version")) fail("version", "missing (expected 1)");
    if (!root["version"].is_number_integer() || root["version"].get<long long>() != kSceneVersion)
        fail("version", "unsupported version " + root["version"].dump() + " (this build reads 1)");

    SceneState s;
    if (!root.contains("keys")) fail("keys", "missing (expected an array of at least 2 keys)");
    const json& keys = root["keys"];
    if (!keys.is_array()) fail("keys", std::string("expected an array, got ") + typeName(keys));
    if (keys.size() < 2) fail("keys", "needs at least 2 keys, got " + std::to_string(keys.size()));
    s.sequence.keys.clear();
    for (size_t i = 0; i < keys.size(); ++i) {
        const std::string where = "keys[" + std::to_string(i) + "]";
        const json& k = object(keys[i], where);
        rejectUnknown(k, {"time", "quat", "axis", "angle_deg", "angle_rad"}, where);
        Keyframe kf;
        if (!k.contains("time")) fail(where + ".time", "missing");
        kf.time = number(k["time"], where + ".time");
        kf.q = readKeyRotation(k, where);
        if (i > 0 && !(kf.time > s.sequence.keys.back().time))
            fail(where + ".time", "times out of order: " + k["time"].dump() +
                                      " is not after the previous key's " +
                                      keys[i - 1]["time"].dump());
        s.sequence.keys.push_back(kf);
    }
    s.h = s.tMin() + 0.35 * (s.tMax() - s.tMin());

    if (root.contains("methods")) {
        const json& ms = root["methods"];
        if (!ms.is_array() || ms.empty()) fail("methods", "expected a non-empty array of method names");
        s.methods.clear();
        for (size_t i = 0; i < ms.size(); ++i) {
            const std::string where = "methods[" + std::to_string(i) + "]";
            const std::string name = string(ms[i], where);
            const auto m = parseMethod(name);
            if (!m)
                fail(where, "unknown method \"" + name +
                                "\" (lerp, nlerp, slerp, euler, form1..form5)");
            s.methods.push_back(*m);
        }
    }
    if (root.contains("sequence")) {
        const std::string v = string(root["sequence"], "sequence");
        if (v == "piecewise") s.sequenceKind = SequenceMethod::Piecewise;
        else if (v == "squad") s.sequenceKind = SequenceMethod::Squad;
        else fail("sequence", "expected \"piecewise\" or \"squad\", got \"" + v + "\"");
    }
    if (root.contains("sign_align")) s.signAlign = boolean(root["sign_align"], "sign_align");
    if (root.contains("path")) {
        const std::string v = string(root["path"], "path");
        if (v == "shortest") s.path = Path::Shortest;
        else if (v == "as-given") s.path = Path::AsGiven;
        else fail("path", "expected \"shortest\" or \"as-given\", got \"" + v + "\"");
    }
    if (root.contains("euler_order")) {
        const std::string v = string(root["euler_order"], "euler_order");
        const auto o = parseEulerOrder(v);
        if (!o) fail("euler_order", "expected one of XYZ XZY YXZ YZX ZXY ZYX, got \"" + v + "\"");
        s.eulerOrder = *o;
    }
    if (root.contains("extrapolate")) s.extrapolate = boolean(root["extrapolate"], "extrapolate");
    if (root.contains("h")) {
        s.h = number(root["h"], "h");
        const double span = s.tMax() - s.tMin();
        const double lo = s.tMin() - 0.5 * span, hi = s.tMax() + 0.5 * span;
        if (s.h < lo || s.h > hi)
            fail("h", "out of range [" + json(lo).dump() + ", " + json(hi).dump() + "]");
    }
    if (root.contains("ticks")) {
        const json& t = root["ticks"];
        if (!t.is_number_integer() || t.get<long long>() < 0 || t.get<long long>() > 1000)
            fail("ticks", "expected an integer from 0 to 1000");
        s.ticks = t.get<int>();
    }
    if (root.contains("trace_axis")) {
        const auto a = numbers(root["trace_axis"], 3, "trace_axis");
        if (a[0] == 0.0 && a[1] == 0.0 && a[2] == 0.0) fail("trace_axis", "zero-length axis");
        s.traceAxis = unitAxis(a);
    }
    if (root.contains("duration_s")) {
        s.durationSec = number(root["duration_s"], "duration_s");
        if (s.durationSec < 0) fail("duration_s", "must be >= 0 (0: no duration)");
    }
    if (root.contains("play")) {
        const json& p = object(root["play"], "play");
        rejectUnknown(p, {"playing", "mode", "speed"}, "play");
        if (p.contains("playing")) s.playing = boolean(p["playing"], "play.playing");
        if (p.contains("mode")) {
            const std::string v = string(p["mode"], "play.mode");
            if (v == "once") s.playMode = PlayMode::Once;
            else if (v == "loop") s.playMode = PlayMode::Loop;
            else if (v == "pingpong") s.playMode = PlayMode::PingPong;
            else fail("play.mode", "expected \"once\", \"loop\" or \"pingpong\", got \"" + v + "\"");
        }
        if (p.contains("speed")) {
            s.playSpeed = number(p["speed"], "play.speed");
            if (!(s.playSpeed > 0 && s.playSpeed <= 100)) fail("play.speed", "must be in (0, 100]");
        }
    }
    if (root.contains("view")) {
        const json& v = object(root["view"], "view");
        rejectUnknown(v, {"show_ui", "ui_scale", "high_contrast"}, "view");
        if (v.contains("show_ui")) s.showUi = boolean(v["show_ui"], "view.show_ui");
        if (v.contains("high_contrast")) s.highContrast = boolean(v["high_contrast"], "view.high_contrast");
        if (v.contains("ui_scale")) {
            s.uiScale = number(v["ui_scale"], "view.ui_scale");
            if (!(s.uiScale >= 0.5 && s.uiScale <= 4.0)) fail("view.ui_scale", "must be in [0.5, 4]");
        }
    }
    if (root.contains("camera")) {
        const json& c = object(root["camera"], "camera");
        rejectUnknown(c, {"yaw_deg", "pitch_deg", "distance", "fov_y_deg"}, "camera");
        if (c.contains("yaw_deg")) s.camera.yawDeg = number(c["yaw_deg"], "camera.yaw_deg");
        if (c.contains("pitch_deg")) {
            s.camera.pitchDeg = number(c["pitch_deg"], "camera.pitch_deg");
            if (std::abs(s.camera.pitchDeg) > 89.0) fail("camera.pitch_deg", "must be in [-89, 89]");
        }
        if (c.contains("distance")) {
            s.camera.distance = number(c["distance"], "camera.distance");
            if (!(s.camera.distance >= 1.5 && s.camera.distance <= 100)) fail("camera.distance", "must be in [1.5, 100]");
        }
        if (c.contains("fov_y_deg")) {
            s.camera.fovYDeg = number(c["fov_y_deg"], "camera.fov_y_deg");
            if (!(s.camera.fovYDeg >= 5 && s.camera.fovYDeg <= 120)) fail("camera.fov_y_deg", "must be in [5, 120]");
        }
    }
    if (root.contains("model")) s.modelPath = string(root["model"], "model");
    return s;
}

// 1-based line and column of a byte offset.
std::string lineColumn(const std::string& text, size_t byte) {
    size_t line = 1, col = 1;
    for (size_t i = 0; i < byte && i < text.size(); ++i) {
        if (text[i] == '\n') {
            ++line;
            col = 1;
        } else {
            ++col;
        }
    }
    return "line " + std::to_string(line) + ", column " + std::to_string(col);
}

} // namespace

SceneLoad parseScene(const std::string& text) {
    SceneLoad out;
    out.exitCode = 65;
    json root;
    try {
        root = json::parse(text);
    } catch (const json::parse_error& e) {
        // e.what() is "[json.exception.parse_error.101] parse error at line 3, column 5: ..."
        std::string what = e.what();
        const size_t colon = what.find("] ");
        out.error = "invalid JSON: " + (colon == std::string::npos ? what : what.substr(colon + 2));
        if (what.find("line") == std::string::npos) out.error += " (" + lineColumn(text, e.byte) + ")";
        return out;
    } catch (const json::exception& e) {
        // e.g. out_of_range.406 "number overflow parsing '1e999'": not a parse_error, no position.
        const std::string what = e.what();
        const size_t colon = what.find("] ");
        out.error = "invalid JSON: " + (colon == std::string::npos ? what : what.substr(colon + 2));
        return out;
    }
    try {
        out.state = readScene(root);
    } catch (const FieldError& e) {
        out.error = e.message;
        return out;
    } catch (const json::exception& e) {
        out.error = std::string("scene: ") + e.what();
        return out;
    }
    out.ok = true;
    out.exitCode = 0;
    return out;
}

SceneLoad loadSceneFile(const std::string& path) {
    SceneLoad out;
    struct stat st {};
    if (::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) {
        out.error = path + ": is a directory, not a scene file";
        out.exitCode = 66;
        return out;
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        out.error = path + ": cannot open (" + std::strerror(errno) + ")";
        out.exitCode = 66;
        return out;
    }
    std::ostringstream ss;
    ss << in.rdbuf();
    if (in.bad()) {
        out.error = path + ": read error";
        out.exitCode = 66;
        return out;
    }
    out = parseScene(ss.str());
    if (!out.ok) out.error = path + ": " + out.error;
    return out;
}

std::string sceneToJson(const SceneState& s) {
    json root;
    root["format"] = kSceneFormat;
    root["version"] = kSceneVersion;
    json keys = json::array();
    for (const Keyframe& k : s.sequence.keys)
        keys.push_back({{"time", k.time}, {"quat", {k.q.w, k.q.x, k.q.y, k.q.z}}});
    root["keys"] = keys;
    json ms = json::array();
    for (Method m : s.methods) ms.push_back(methodName(m));
    root["methods"] = ms;
    root["sequence"] = s.sequenceKind == SequenceMethod::Squad ? "squad" : "piecewise";
    root["sign_align"] = s.signAlign;
    root["path"] = pathName(s.path);
    root["euler_order"] = eulerOrderName(s.eulerOrder);
    root["h"] = s.h;
    root["extrapolate"] = s.extrapolate;
    root["ticks"] = s.ticks;
    root["trace_axis"] = {s.traceAxis.x, s.traceAxis.y, s.traceAxis.z};
    root["duration_s"] = s.durationSec;
    root["play"] = {{"playing", s.playing}, {"mode", playModeName(s.playMode)}, {"speed", s.playSpeed}};
    root["view"] = {{"show_ui", s.showUi}, {"ui_scale", s.uiScale}, {"high_contrast", s.highContrast}};
    root["camera"] = {{"yaw_deg", s.camera.yawDeg},
                      {"pitch_deg", s.camera.pitchDeg},
                      {"distance", s.camera.distance},
                      {"fov_y_deg", s.camera.fovYDeg}};
    root["model"] = s.modelPath;
    return root.dump(2) + "\n";
}

std::string writeFileAtomic(const std::string& path, std::string_view bytes, bool sync) {
    std::string tmpl = path + ".tmp-XXXXXX";
    const int fd = mkstemp(tmpl.data());
    if (fd < 0) return path + ": cannot create a temporary file beside it (" + std::strerror(errno) + ")";
    auto failWith = [&](const std::string& what) {
        const std::string err = std::strerror(errno);
        ::close(fd);
        ::unlink(tmpl.c_str());
        return path + ": " + what + " (" + err + ")";
    };
    const char* p = bytes.data();
    size_t left = bytes.size();
    while (left > 0) {
        const ssize_t n = ::write(fd, p, left);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            if (n == 0) errno = ENOSPC;
            return failWith("write failed");
        }
        p += n;
        left -= size_t(n);
    }
    // mkstemp creates 0600; a scene, CSV or image is an ordinary user file.
    const mode_t mask = ::umask(0);
    ::umask(mask);
    ::fchmod(fd, 0666 & ~mask);
    if (sync && ::fsync(fd) != 0) return failWith("write failed");
    if (::close(fd) != 0) {
        const std::string err = std::strerror(errno);
        ::unlink(tmpl.c_str());
        return path + ": write failed (" + err + ")";
    }
    if (std::rename(tmpl.c_str(), path.c_str()) != 0) {
        const std::string err = std::strerror(errno);
        ::unlink(tmpl.c_str());
        return path + ": cannot replace (" + err + ")";
    }
    return {};
}

std::string saveSceneFile(const std::string& path, const SceneState& s) {
    return writeFileAtomic(path, sceneToJson(s));
}

} // namespace slerpviz
