// JSON reading and writing of SceneState with nlohmann::json.
#include "scene_io.hpp"

#include "scene_io_json.hpp"
#include "scene_rules.hpp"

#include "io/files.hpp"
#include "io/quote.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>
#include <sys/stat.h>
#include <unistd.h>

namespace slerpviz {

using nlohmann::json;

namespace strict {

[[noreturn]] void fail(const std::string& where, const std::string& what) {
    throw FieldError{where + ": " + what};
}

void check(const std::string& where, const std::string& problem) {
    if (!problem.empty()) fail(where, problem);
}

std::string jsonString(const std::string& v) {
    std::string out(1, '"');
    out += clipped(v);
    out += '"';
    return out;
}

// Never a dump of a nested or huge value: that could be megabytes, or recurse 10^5 deep.
std::string shown(const json& j) {
    if (j.is_string()) return jsonString(j.get_ref<const std::string&>());
    if (j.is_primitive()) return clipped(j.dump());
    return std::string("an ") + (j.is_array() ? "array" : "object");
}

namespace {
const char* typeName(const json& j) { return j.type_name(); }
} // namespace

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

// An unknown field that is the start of known ones ("angle" of "angle_deg", "angle_rad") names
// them: the unit a field's name carries is the usual thing left out.
void rejectUnknown(const json& obj, const std::set<std::string>& known, const std::string& where) {
    for (auto it = obj.begin(); it != obj.end(); ++it) {
        if (known.count(it.key())) continue;
        std::vector<std::string> like;
        for (const std::string& k : known)
            if (!it.key().empty() && k.rfind(it.key() + "_", 0) == 0) like.push_back(jsonString(k));
        std::string hint;
        for (size_t i = 0; i < like.size(); ++i)
            hint += (i == 0 ? " (did you mean " : i + 1 == like.size() ? " or " : ", ") + like[i];
        fail(where.empty() ? clipped(it.key()) : where + "." + clipped(it.key()),
             "unknown field" + (hint.empty() ? "" : hint + "?)"));
    }
}

Method method(const json& j, const std::string& where) {
    const std::string name = string(j, where);
    const auto m = parseMethod(name);
    if (!m)
        fail(where, "unknown method " + jsonString(name) + " (lerp, nlerp, slerp, euler, form1..form5, nlerp-retimed)");
    return *m;
}

PlayChange play(const json& j, const std::string& where) {
    const json& p = object(j, where);
    rejectUnknown(p, {"playing", "mode", "speed"}, where);
    PlayChange c;
    if (p.contains("playing")) c.playing = boolean(p["playing"], where + ".playing");
    if (p.contains("mode"))
        c.mode = choice<PlayMode>(p["mode"], where + ".mode",
                                  {{"once", PlayMode::Once}, {"loop", PlayMode::Loop}, {"pingpong", PlayMode::PingPong}});
    if (p.contains("speed")) {
        c.speed = number(p["speed"], where + ".speed");
        check(where + ".speed", checkPlaySpeed(*c.speed));
    }
    return c;
}

void checkFormat(const json& root, const char* format, int version) {
    const std::string expected = std::string("\"") + format + "\"";
    if (!root.contains("format")) fail("format", "missing (expected " + expected + ")");
    if (string(root["format"], "format") != format)
        fail("format", "expected " + expected + ", got " + shown(root["format"]));
    if (!root.contains("version")) fail("version", "missing (expected " + std::to_string(version) + ")");
    if (!root["version"].is_number_integer() || root["version"].get<long long>() != version)
        fail("version", "unsupported version " + shown(root["version"]) + " (this build reads " +
                            std::to_string(version) + ")");
}

} // namespace strict

namespace {

using namespace strict;

std::vector<double> numbers(const json& j, size_t n, const std::string& where) {
    if (!j.is_array() || j.size() != n)
        fail(where, "expected an array of " + std::to_string(n) + " numbers");
    std::vector<double> out;
    for (size_t i = 0; i < n; ++i) out.push_back(number(j[i], where + "[" + std::to_string(i) + "]"));
    return out;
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
        // An angle beside a quaternion would be silently ignored: refused, as the schema does.
        for (const char* angle : {"angle_deg", "angle_rad"})
            if (k.contains(angle))
                fail(where + "." + angle, "goes with \"axis\", not with \"quat\"");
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

void readCamera(const json& j, const std::string& where, CameraState& cam) {
    const json& c = object(j, where);
    rejectUnknown(c, {"yaw_deg", "pitch_deg", "distance", "fov_y_deg"}, where);
    auto field = [&](const char* name, double& out, std::string (*rule)(double)) {
        if (!c.contains(name)) return;
        out = number(c[name], where + "." + name);
        check(where + "." + name, rule(out));
    };
    field("yaw_deg", cam.yawDeg, checkYaw);
    field("pitch_deg", cam.pitchDeg, checkPitch);
    field("distance", cam.distance, checkDistance);
    field("fov_y_deg", cam.fovYDeg, checkFov);
}

json quatJson(const Quatd& q) { return {q.w, q.x, q.y, q.z}; }

json cameraJson(const CameraState& c) {
    return {{"yaw_deg", c.yawDeg}, {"pitch_deg", c.pitchDeg}, {"distance", c.distance}, {"fov_y_deg", c.fovYDeg}};
}

const char* pathName(Path p) { return p == Path::Shortest ? "shortest" : "as-given"; }
const char* playModeName(PlayMode m) {
    return m == PlayMode::Once ? "once" : m == PlayMode::Loop ? "loop" : "pingpong";
}

} // namespace

namespace {

// "motion": {"file", "joint", and one of "every" and "tolerance_deg"}, the ranges of the command
// line's --every and --tolerance (motion/reduction.hpp's kMinToleranceDeg, kMaxToleranceDeg).
SceneState::Motion readMotion(const json& j) {
    object(j, "motion");
    rejectUnknown(j, {"file", "joint", "every", "tolerance_deg"}, "motion");
    SceneState::Motion m;
    if (!j.contains("file")) fail("motion.file", "missing (expected the motion file's name)");
    m.file = string(j["file"], "motion.file");
    if (m.file.empty()) fail("motion.file", "expected a non-empty file name");
    m.path = m.file;
    if (j.contains("joint")) {
        m.joint = string(j["joint"], "motion.joint");
        if (m.joint.empty()) fail("motion.joint", "expected a joint's name");
    }
    if (j.contains("every") == j.contains("tolerance_deg"))
        fail("motion", "expected one of every and tolerance_deg");
    if (j.contains("every")) {
        const json& e = j["every"];
        if (!e.is_number_integer() || e.get<long long>() < 1 || e.get<long long>() > 1000000000)
            fail("motion.every", "expected an integer from 1 to 1000000000");
        m.every = e.get<int>();
    } else {
        m.toleranceDeg = number(j["tolerance_deg"], "motion.tolerance_deg");
        if (!(m.toleranceDeg >= 1e-6 && m.toleranceDeg <= 180.0))
            fail("motion.tolerance_deg", "must be in [1e-06, 180] degrees");
    }
    return m;
}

} // namespace

SceneState strict::readScene(const json& root, RoomFields* room) {
    RoomFields set;
    object(root, "(document)");
    rejectUnknown(root,
                  {"format", "version", "keys", "methods", "sequence", "sign_align", "path",
                   "euler_order", "h", "extrapolate", "ticks", "trace_axis", "duration_s", "play",
                   "view", "camera", "s3", "model", "motion"},
                  "");
    checkFormat(root, kSceneFormat, kSceneVersion);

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
        check(where + ".time", checkKeyTime(kf.time));
        if (i > 0) check(where + ".time", checkKeyGap(s.sequence.keys.back().time, kf.time));
        kf.q = readKeyRotation(k, where);
        s.sequence.keys.push_back(kf);
    }
    s.h = s.tMin() + 0.35 * (s.tMax() - s.tMin());

    if (root.contains("methods")) {
        const json& ms = root["methods"];
        if (!ms.is_array() || ms.empty()) fail("methods", "expected a non-empty array of method names");
        s.methods.clear();
        for (size_t i = 0; i < ms.size(); ++i) {
            const std::string where = "methods[" + std::to_string(i) + "]";
            const Method m = method(ms[i], where);
            // A method named twice is shown once.
            if (std::find(s.methods.begin(), s.methods.end(), m) == s.methods.end()) s.methods.push_back(m);
        }
    }
    if (root.contains("sequence"))
        s.sequenceKind = choice<SequenceMethod>(root["sequence"], "sequence",
                                                {{"piecewise", SequenceMethod::Piecewise}, {"squad", SequenceMethod::Squad}});
    if (root.contains("sign_align")) s.signAlign = boolean(root["sign_align"], "sign_align");
    if (root.contains("path"))
        s.path = choice<Path>(root["path"], "path", {{"shortest", Path::Shortest}, {"as-given", Path::AsGiven}});
    if (root.contains("euler_order")) {
        const std::string v = string(root["euler_order"], "euler_order");
        const auto o = parseEulerOrder(v);
        if (!o) fail("euler_order", "expected one of XYZ XZY YXZ YZX ZXY ZYX, got " + jsonString(v));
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
        if (!t.is_number_integer()) fail("ticks", "expected an integer from 0 to 1000");
        check("ticks", checkTicks(t.get<long long>()));
        s.ticks = t.get<int>();
    }
    if (root.contains("trace_axis")) {
        const auto a = numbers(root["trace_axis"], 3, "trace_axis");
        if (a[0] == 0.0 && a[1] == 0.0 && a[2] == 0.0) fail("trace_axis", "zero-length axis");
        s.traceAxis = unitAxis(a);
    }
    if (root.contains("duration_s")) {
        s.durationSec = number(root["duration_s"], "duration_s");
        check("duration_s", checkDuration(s.durationSec));
    }
    if (root.contains("play")) {
        applyPlay(play(root["play"], "play"), s);
    }
    if (root.contains("view")) {
        const json& v = object(root["view"], "view");
        rejectUnknown(v, {"show_ui", "ui_scale", "theme", "high_contrast", "graph", "strip", "views"}, "view");
        if (v.contains("views")) {
            const json& list = v["views"];
            if (!list.is_array()) fail("view.views", "expected an array of view names (" + viewNameList(false) + ")");
            std::vector<std::string> names;
            for (size_t i = 0; i < list.size(); ++i)
                names.push_back(string(list[i], "view.views[" + std::to_string(i) + "]"));
            std::string error;
            const std::optional<ViewSet> views = viewsFromNames(names, s.views, error);
            if (!views) fail("view.views", error);
            s.views = *views;
        }
        if (v.contains("strip")) {
            if (!v["strip"].is_number_integer()) fail("view.strip", "expected an integer from 0 to 12");
            check("view.strip", checkStrip(v["strip"].get<long long>()));
            s.strip = v["strip"].get<int>();
        }
        if (v.contains("graph"))
            s.graphMode = choice<GraphMode>(v["graph"], "view.graph",
                                            {{"omega", GraphMode::Omega}, {"progress", GraphMode::Progress}, {"both", GraphMode::Both}});
        if (v.contains("show_ui")) s.showUi = boolean(v["show_ui"], "view.show_ui");
        // The field before themes: true is the high-contrast theme; false, which every scene
        // saved then wrote, says nothing (it was the default, not a choice of the file).
        if (v.contains("high_contrast") && boolean(v["high_contrast"], "view.high_contrast")) {
            s.theme = Theme::HighContrast;
            set.theme = s.theme;
        }
        if (v.contains("theme")) {
            const std::string name = string(v["theme"], "view.theme");
            const std::optional<Theme> t = parseTheme(name);
            if (!t) fail("view.theme", "expected " + themeNameList("\"") + ", got " + jsonString(name));
            s.theme = *t;
            set.theme = s.theme;
        }
        if (v.contains("ui_scale")) {
            s.uiScale = number(v["ui_scale"], "view.ui_scale");
            check("view.ui_scale", checkUiScale(s.uiScale));
            set.uiScale = s.uiScale;
        }
    }
    if (root.contains("camera")) readCamera(root["camera"], "camera", s.camera);
    if (root.contains("s3")) {
        const json& v = object(root["s3"], "s3");
        rejectUnknown(v, {"left", "right", "camera"}, "s3");
        // The view's rotation of R^4, x -> left x right: two non-zero quaternions, normalised.
        auto unitQuat = [&](const char* name, Quatd& out) {
            if (!v.contains(name)) return;
            const std::string where = std::string("s3.") + name;
            const auto q = numbers(v[name], 4, where);
            const auto unit = safeNormalize(Quatd(q[0], q[1], q[2], q[3]));
            if (!unit) fail(where, "zero-length quaternion");
            out = *unit;
        };
        unitQuat("left", s.s3View.rotation.left);
        unitQuat("right", s.s3View.rotation.right);
        if (v.contains("camera")) readCamera(v["camera"], "s3.camera", s.s3View.camera);
    }
    if (root.contains("model")) s.modelPath = string(root["model"], "model");
    if (root.contains("motion")) s.motion = readMotion(root["motion"]);
    if (room) *room = set;
    return s;
}

namespace {

// The JSON parser keeps the last of two equal keys; a strict loader refuses them. A SAX pass
// before the real parse tracks where it is (objects' keys, arrays' indices) to name the
// duplicate's path. As a SAX handler rather than a parse callback: the callback parser made
// reading a 100,000-key scene 8x slower (2.05 s vs 0.26 s); this pass adds ~0.1 s. The same pass
// refuses what would cost out of proportion before the document is built: nesting past
// kMaxJsonDepth, arrays past their limits.
class DocumentCheck : public nlohmann::json_sax<json> {
public:
    explicit DocumentCheck(std::initializer_list<ArrayLimit> limits) : limits_(limits) {}
    std::string found; // "keys[1].time: duplicate key (given twice)"; empty: none

    bool null() override { return value(); }
    bool boolean(bool) override { return value(); }
    bool number_integer(number_integer_t) override { return value(); }
    bool number_unsigned(number_unsigned_t) override { return value(); }
    bool number_float(number_float_t, const string_t&) override { return value(); }
    bool string(string_t&) override { return value(); }
    bool binary(binary_t&) override { return value(); }
    bool start_object(std::size_t) override { return open(true); }
    bool key(string_t& k) override {
        Frame& f = frames_.back();
        // Objects in a scene have a handful of keys: a linear search beats a set.
        if (std::find(f.keys.begin(), f.keys.end(), k) != f.keys.end()) {
            f.keys.push_back(k);
            found = path() + ": duplicate key (given twice)";
            return false; // stops the parse
        }
        f.keys.push_back(k);
        return true;
    }
    bool end_object() override { return end(); }
    bool start_array(std::size_t) override { return open(false); }
    bool end_array() override { return end(); }
    bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) override {
        return false; // the real parse reports it, with its position
    }

private:
    struct Frame {
        bool object;
        std::vector<std::string> keys; // objects: keys so far, the current one last
        size_t index;                   // arrays: the current element
        const ArrayLimit* limit;        // arrays: the limit on its elements, if any
    };
    bool open(bool object) {
        if (frames_.size() >= size_t(kMaxJsonDepth)) {
            found = clipped(path()) + ": nested more than " + std::to_string(kMaxJsonDepth) +
                    " deep (a scene or deck nests at most 7 levels)";
            return false;
        }
        const ArrayLimit* limit = object ? nullptr : limitHere();
        frames_.push_back({object, {}, 0, limit});
        return true;
    }
    // The limit on an array starting here: its path, indices as [], against the limits'.
    const ArrayLimit* limitHere() const {
        if (limits_.size() == 0) return nullptr;
        std::string p;
        for (const Frame& f : frames_) {
            if (f.object) {
                if (!p.empty()) p += '.';
                p += f.keys.back();
            } else {
                p += "[]";
            }
        }
        for (const ArrayLimit& l : limits_)
            if (p == l.path) return &l;
        return nullptr;
    }
    bool value() {
        if (frames_.empty() || frames_.back().object) return true;
        Frame& f = frames_.back();
        if (++f.index > (f.limit ? f.limit->max : SIZE_MAX)) {
            found =
                arrayPath() + ": more than " + std::to_string(f.limit->max) + " " + f.limit->what;
            return false;
        }
        return true;
    }
    bool end() {
        frames_.pop_back();
        return value();
    }
    // The path of the array being read (the innermost frame), without its element's index.
    std::string arrayPath() const {
        std::string p = path(frames_.size() - 1);
        return p.empty() ? "(document)" : p;
    }
    std::string path(size_t depth) const {
        std::string p;
        for (size_t i = 0; i < depth; ++i) {
            const Frame& f = frames_[i];
            if (f.object) {
                if (!p.empty()) p += '.';
                p += clipped(f.keys.back());
            } else {
                p += '[';
                p += std::to_string(f.index);
                p += ']';
            }
        }
        return p;
    }
    std::string path() const {
        const std::string p = path(frames_.size());
        return p.empty() ? "(document)" : p;
    }
    std::initializer_list<ArrayLimit> limits_;
    std::vector<Frame> frames_;
};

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

// nlohmann's message, its echo of the input clipped and escaped: it quotes the last token read
// ("...; last read: '...'[; expected ...]") or a number too large ("number overflow parsing
// '...'") raw, whole (100 KB of digits) and with C1 controls (CSI) as they are; it escapes only
// those below 0x20.
std::string parserMessage(const std::string& what) {
    for (const std::string echo : {"last read: '", "parsing '"}) {
        const size_t at = what.find(echo);
        if (at == std::string::npos) continue;
        const size_t from = at + echo.size();
        size_t to = what.rfind("'; expected ");
        if (to == std::string::npos || to < from) to = what.rfind('\'');
        if (to == std::string::npos || to < from) to = what.size();
        return clipped(what.substr(0, at), at) + echo.substr(0, echo.size() - 1) +
               quotedValue(what.substr(from, to - from)) +
               clipped(what.substr(std::min(to + 1, what.size())), what.size());
    }
    return clipped(what, what.size());
}

} // namespace

std::string strict::parseJson(const std::string& text, json& root,
                              std::initializer_list<ArrayLimit> limits) {
    try {
        DocumentCheck check(limits);
        json::sax_parse(text, &check, nlohmann::detail::input_format_t::json, /*strict=*/true,
                        /*ignore_comments=*/false);
        if (!check.found.empty()) return check.found;
        root = json::parse(text);
    } catch (const json::parse_error& e) {
        // e.what() is "[json.exception.parse_error.101] parse error at line 3, column 5: ..."
        std::string what = e.what();
        const size_t colon = what.find("] ");
        std::string error =
            "invalid JSON: " +
            parserMessage(colon == std::string::npos ? what : what.substr(colon + 2));
        if (what.find("line") == std::string::npos) error += " (" + lineColumn(text, e.byte) + ")";
        return error;
    } catch (const json::exception& e) {
        // e.g. out_of_range.406 "number overflow parsing '1e999'": not a parse_error, no position.
        const std::string what = e.what();
        const size_t colon = what.find("] ");
        return "invalid JSON: " +
               parserMessage(colon == std::string::npos ? what : what.substr(colon + 2));
    }
    return {};
}

void applyPlay(const PlayChange& c, SceneState& s) {
    if (c.playing) s.playing = *c.playing;
    if (c.mode) s.playMode = *c.mode;
    if (c.speed) s.playSpeed = *c.speed;
}

SceneLoad parseScene(const std::string& text) {
    return strict::readDocument<SceneLoad>(
        text, "scene", {{"keys", kMaxKeys, "keys (the most a scene may have)"}},
        [](const json& root, SceneLoad& out) { out.state = strict::readScene(root, &out.room); });
}

void takeLesson(const SceneLoad& load, SceneState& s) {
    const double uiScale = s.uiScale;
    const Theme theme = s.theme;
    s = load.state;
    if (!load.room.uiScale) s.uiScale = uiScale;
    if (!load.room.theme) s.theme = theme;
}

SceneLoad loadSceneFile(const std::string& path) {
    SceneLoad l = strict::loadDocumentFile<SceneLoad>(path, parseScene);
    // A motion's file is relative to the scene file's folder, as a lesson ships them together.
    if (l.ok && l.state.motion && l.state.motion->file.front() != '/') {
        const size_t slash = path.find_last_of('/');
        if (slash != std::string::npos) l.state.motion->path = path.substr(0, slash + 1) + l.state.motion->file;
    }
    return l;
}

std::string sceneToJson(const SceneState& s, RoomFields room) {
    json root;
    root["format"] = kSceneFormat;
    root["version"] = kSceneVersion;
    json keys = json::array();
    for (const Keyframe& k : s.sequence.keys)
        keys.push_back({{"time", k.time}, {"quat", quatJson(k.q)}});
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
    root["view"] = {{"show_ui", s.showUi},
                    {"graph", s.graphMode == GraphMode::Progress ? "progress" : s.graphMode == GraphMode::Both ? "both" : "omega"},
                    {"strip", s.strip},
                    {"views", shownViewNames(s.views)}};
    if (room.uiScale) root["view"]["ui_scale"] = s.uiScale;
    if (room.theme) root["view"]["theme"] = themeName(s.theme);
    root["camera"] = cameraJson(s.camera);
    root["s3"] = {{"left", quatJson(s.s3View.rotation.left)},
                  {"right", quatJson(s.s3View.rotation.right)},
                  {"camera", cameraJson(s.s3View.camera)}};
    root["model"] = s.modelPath;
    if (s.motion) {
        json m{{"file", s.motion->file}};
        if (!s.motion->joint.empty()) m["joint"] = s.motion->joint;
        if (s.motion->every > 0) m["every"] = s.motion->every;
        else m["tolerance_deg"] = s.motion->toleranceDeg;
        root["motion"] = m;
    }
    return root.dump(2) + "\n";
}

std::string saveSceneFile(const std::string& path, const SceneState& s, RoomFields room) {
    return writeFileAtomic(path, sceneToJson(s, room));
}

} // namespace slerpviz
