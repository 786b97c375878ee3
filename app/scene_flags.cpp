// The shared scene flags (see scene_flags.hpp).
#include "scene_flags.hpp"

#include "io/quote.hpp"
#include "scene/number_band.hpp"
#include "scene/scene_rules.hpp"

#include <cmath>
#include <cstdio>

namespace slerpviz {
namespace {

// The default scene's rotations as a user would type them, for the help ("0.282,0.188,0.941@170").
std::string rotationText(const Quatd& q) {
    const AxisAngle a = toAxisAngle(q);
    if (a.angleRad == 0.0) return "1,0,0,0";
    char buf[96];
    std::snprintf(buf, sizeof buf, "%.3g,%.3g,%.3g@%.4g", a.axis.x, a.axis.y, a.axis.z,
                  a.angleRad * 180.0 / M_PI);
    return buf;
}

std::string num(double v) { return numberText(v); }

std::vector<std::string> tabNames() {
    std::vector<std::string> names;
    for (ReadoutsTab t : kReadoutsTabs)
        names.emplace_back(readoutsTabName(t));
    return names;
}

constexpr const char* kLessonFlags[] = {"--scene",    "--p",        "--q",     "--h",    "--method",
                                        "--shortest", "--as-given", "--strip", "--views",
                                        "--numbers"};

// The range h may take in s: [0, 1] for two keys, with [-0.5, 1.5] allowed (extrapolating), the
// key times for a sequence.
std::string checkH(SceneState& s, double h) {
    if (s.isTwoKey()) {
        if (h >= 0.0 && h <= 1.0) return {};
        if (h >= -0.5 && h <= 1.5) {
            s.extrapolate = true;
            return {};
        }
        return "must be in [0, 1], or [-0.5, 1.5] to extrapolate (got " + num(h) + ")";
    }
    double lo, hi;
    hRange(s, lo, hi);
    if (h >= lo && h <= hi) return {};
    return "must be a time in [" + num(lo) + ", " + num(hi) + "], the scene's key times (got " +
           num(h) + ")";
}

} // namespace

void addSceneFlags(CLI::App& app, SceneFlags& f, const SceneFlagSet& set) {
    const SceneState d; // the defaults, said once (SceneState)
    std::string methods;
    for (Method m : d.methods)
        methods += std::string(methods.empty() ? "" : " ") + methodName(m);
    app.add_option("--scene", f.scenePath, "scene file (JSON); the flags given override it");
    app.add_option("--p", f.pText,
                   "start rotation p, the first key (default: the scene's, else " +
                       rotationText(d.p()) + ")");
    app.add_option("--q", f.qText,
                   "end rotation q, the last key (default: the scene's, else " +
                       rotationText(d.q()) + "); on a sequence the keys between stay");
    if (set.h)
        app.add_option(
            "--h", f.h,
            "interpolation parameter in [0, 1] ([-0.5, 1.5] extrapolates); for a sequence "
            "a time within its keys' (default: the scene's, else " +
                num(d.h) + ")");
    app.add_option("--method", f.methodNames,
                   "method shown, repeatable, the first turns the object: " + methodNameList() +
                       " (default: the scene's, else " + (set.methodsDefault ? set.methodsDefault : methods) + ")");
    auto* sh =
        app.add_flag("--shortest", f.shortest, "short arc: flip q when p.q < 0 (the default)");
    app.add_flag("--as-given", f.asGiven, "use q as given (the long way round when p.q < 0)")
        ->excludes(sh);
    if (!set.size) return;
    f.sizeRule = set.size;
    app.add_option("--size", f.sizeText, sizeFlagHelp(*set.size));
    app.add_option("--theme", f.themeName,
                   "colours: " + themeNameList() + " (default: the scene's, else dark)");
    app.add_option("--ui-scale", f.uiScale,
                   "size of every text, relative to a 720 px high picture, 0.5 to 4");
    app.add_option("--tab", f.tabName, "readouts tab shown: " + orList(tabNames()));
    app.add_option("--strip", f.strip,
                   "copies of the object below the sphere: 1 one per method side by side, "
                   "N (2 to 12) a strip of N at equal h per method, 0 none");
    app.add_option("--views", f.viewsText,
                   "views shown, comma-separated: " + viewNameList(false) + " (default: the scene's, else scene,graph)");
    app.add_option("--numbers", f.numbersText,
                   "the band of numbers drawn large across the picture, comma-separated: " +
                       readoutNameList() + "; or default (each shown method's omega, max/min, kappa)");
}

int checkSceneFlags(const char* cmd, const CLI::App& app, SceneFlags& f) {
    std::string err;
    if (!f.methodNames.empty() && !parseMethodFlags(f.methodNames, f.methods, err))
        return fail(cmd, kExitUsage, err);
    if (f.h && !std::isfinite(*f.h)) return fail(cmd, kExitUsage, "--h must be a finite number");
    if (!f.sizeRule) return -1;
    f.width = f.sizeRule->defaultW;
    f.height = f.sizeRule->defaultH;
    if (app.count("--size"))
        if (std::string e = parseSizeFlag(f.sizeText, *f.sizeRule, f.width, f.height); !e.empty())
            return fail(cmd, kExitUsage, e);
    if (app.count("--theme")) {
        Theme t{};
        if (std::string e = parseThemeFlag(f.themeName, t); !e.empty())
            return fail(cmd, kExitUsage, e);
        f.theme = t;
    }
    if (app.count("--tab")) {
        f.tab = readoutsTabNamed(f.tabName);
        if (!f.tab)
            return fail(cmd, kExitUsage,
                        "--tab " + quotedValue(f.tabName) + ": expected " + orList(tabNames()));
    }
    if (f.uiScale)
        if (std::string e = checkUiScale(*f.uiScale); !e.empty())
            return fail(cmd, kExitUsage, "--ui-scale " + e);
    if (f.strip)
        if (std::string e = checkStrip(*f.strip); !e.empty())
            return fail(cmd, kExitUsage, "--strip " + e);
    if (app.count("--views")) {
        ViewSet v; // the views only: buildScene keeps the scene's panels
        if (std::string e = parseViewsFlag(f.viewsText, v); !e.empty()) return fail(cmd, kExitUsage, e);
        f.views = v;
    }
    if (app.count("--numbers")) {
        std::string e;
        f.band = f.numbersText == "default" ? std::vector<Readout>{} : readoutsFromList(f.numbersText, e);
        if (!f.band) return fail(cmd, kExitUsage, "--numbers " + quotedValue(f.numbersText) + ": " + e);
    }
    return -1;
}

void applyRoomFlags(const SceneFlags& f, SceneState& s) {
    if (f.theme) s.theme = *f.theme;
    if (f.uiScale) s.uiScale = *f.uiScale;
}

int buildScene(const char* cmd, const CLI::App& app, const SceneFlags& f, SceneState& s,
               RoomFields* room) {
    if (!f.scenePath.empty()) {
        setActivity("reading the scene");
        SceneLoad load = loadSceneFile(f.scenePath);
        if (!load.ok) return fail(cmd, load.exitCode, load.error);
        takeLesson(load, s);
        if (room) *room = load.room;
    }
    std::string err;
    if (app.count("--p") && !parseRotationFlag(cmd, "--p", f.pText, s.sequence.keys.front().q, err))
        return fail(cmd, kExitDataErr, err);
    if (app.count("--q") && !parseRotationFlag(cmd, "--q", f.qText, s.sequence.keys.back().q, err))
        return fail(cmd, kExitDataErr, err);
    if (!f.methods.empty()) s.methods = f.methods;
    if (f.asGiven) s.path = Path::AsGiven;
    if (f.shortest) s.path = Path::Shortest;
    if (f.h) {
        if (std::string e = checkH(s, *f.h); !e.empty()) return fail(cmd, kExitUsage, "--h " + e);
        s.h = *f.h;
    }
    if (f.strip) s.strip = *f.strip;
    if (f.views)
        for (const ViewName& n : viewNames())
            if (!n.panel()) s.views.*n.member = (*f.views).*n.member;
    if (f.band) {
        s.band = f.band->empty() ? defaultBand(s) : *f.band;
        for (Readout r : s.band)
            if (readoutInfo(r).twoKeys && !s.isTwoKey())
                return fail(cmd, kExitUsage,
                            std::string("--numbers ") + readoutInfo(r).name +
                                " is about two keys p and q; the scene has " +
                                std::to_string(s.sequence.keys.size()) + " keys");
    }
    applyRoomFlags(f, s);
    return -1;
}

const char* lessonFlagGiven(const CLI::App& app) {
    for (const char* flag : kLessonFlags)
        if (app.get_option_no_throw(flag) && app.count(flag)) return flag;
    return nullptr;
}

} // namespace slerpviz
