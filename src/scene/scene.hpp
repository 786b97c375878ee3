// The one plain struct that holds what the user set: keys, methods, h, options, camera. The app's
// panels edit it, the scene file stores it, and the renderer draws a frame built from it, so the
// window, `slerpviz render --scene` and the tests all see the same thing. No GL here.
#pragma once

#include "core/interpolate.hpp"
#include "core/sequence.hpp"
#include "core/stereographic.hpp"
#include "theme.hpp"

#include <optional>
#include <string>
#include <vector>

namespace slerpviz {

enum class PlayMode { Once, Loop, PingPong };
// What the graph plots against h: the angular speed, the progress (the S^3 angle from p as a
// share of the whole, SLERP's straight line against NLERP's S-curve; two keys only), or both
// side by side.
enum class GraphMode { Omega, Progress, Both };

struct CameraState {
    double yawDeg = 35.0;    // orbit about world +z (up), degrees
    double pitchDeg = 20.0;  // elevation above the xy plane, degrees
    double distance = 6.0;   // eye distance from the origin, world units
    double fovYDeg = 35.0;
    bool operator==(const CameraState&) const = default;
};

// Which views and panels a frame shows. A lesson step hides some of them until a reveal stage
// shows them ("predict, then reveal"); H still hides all panels (SceneState::showUi).
struct ViewSet {
    bool object = true;   // the object and its axis triad
    bool sphere = true;   // the unit sphere, the traces, key tips and ghosts
    bool graph = true;    // the angular-velocity (or progress) graph
    bool controls = true; // the controls panel (left)
    bool readouts = true; // the readouts panel (Live, Equivalence, Homework)
    bool s3 = false;      // the quaternion sphere S^3, stereographically projected (README: The S3 view)
    bool components = false; // w, x, y, z of each method's q(h) against h
    bool operator==(const ViewSet&) const = default;
};

// The names views go by in --views, a scene file's view.views and a deck's show lists: "scene"
// is the object and the unit sphere together; "controls" and "readouts" (the panels) only in
// decks. One table, so that flags, files, messages and README say the same.
struct ViewName {
    enum Kind { Main, Part, Panel }; // Main: a checkbox in the panels; Part: of "scene"
    const char* name;
    bool ViewSet::*member;
    bool ViewSet::*alsoMember; // null for a single view
    Kind kind;
    bool panel() const { return kind == Panel; }
};
const std::vector<ViewName>& viewNames();
// "scene, object, sphere, s3, graph, components" (and ", controls, readouts" withPanels).
std::string viewNameList(bool withPanels);
// Turns on the views `name` stands for; false when there is no such name (or a panel where
// panels are not allowed).
bool turnOnView(ViewSet& v, const std::string& name, bool withPanels);
// Every view on in `more` turned on in `into`.
void addViews(ViewSet& into, const ViewSet& more);
bool anyView(const ViewSet& v);
// The views (not panels) that are on, by name, shortest first ("scene" for object and sphere).
std::vector<std::string> shownViewNames(const ViewSet& v);
// --views "scene,s3" or a file's list: exactly these views on, the others off, the panels as in
// `base`. An unknown or empty list gives nullopt and says why in error.
std::optional<ViewSet> viewsFromNames(const std::vector<std::string>& names, const ViewSet& base,
                                      std::string& error);
// "a, b,c" -> {"a", "b", "c"}: split at commas, blanks about each name trimmed (an empty name
// stays, for the caller to refuse).
std::vector<std::string> commaSeparated(const std::string& commaList);
std::optional<ViewSet> viewsFromList(const std::string& commaList, const ViewSet& base, std::string& error);

// The S^3 view's own state: the rotation of R^4 a drag applies before projecting (identity: the
// default frame, s3FrameFor the keys) and its camera (orbit and zoom as in the S^2 view).
struct S3ViewState {
    Rotation4<double> rotation;
    CameraState camera;
    bool operator==(const S3ViewState&) const = default;
};

// A lesson step's words (window --deck and render --deck): drawn in a band across the top of the
// window, above the panels and the scene. No title: no band. Not part of scene files.
struct SlideText {
    std::string title;   // one line
    std::string counter; // "3 / 14"
    std::string caption; // up to two lines, '\n' between them
    bool large = false;  // the unattended mode (--auto): the title big, for across a room
    bool operator==(const SlideText&) const = default;
};

// A number the presenter's band of numbers can show (number_band.hpp holds the table: each one's
// name in decks and flags, its symbol and how it is computed and printed).
enum class Readout {
    H, CosArc, Arc, Theta, Weights, Speed, SpeedRatio, Kappa, Norm, Symmetry, NormError, Form5,
    Form5Kappa, Arcs
};

struct SceneState {
    // Keys in time order. Two keys are p (keys[0]) and q (keys[1]) with times 0 and 1, so that h
    // and time agree; more keys make a sequence (issue: keyframe sequences).
    Sequence sequence{{{0.0, fromAxisAngleDeg({0, 0, 1}, 0.0)},
                       {1.0, fromAxisAngleDeg({0.3, 0.2, 1.0}, 170.0)}}};
    std::vector<Method> methods{Method::Slerp, Method::Nlerp}; // shown, overlaid, in this order
    SequenceMethod sequenceKind = SequenceMethod::Piecewise;   // with > 2 keys: piecewise or SQUAD
    bool signAlign = true;
    Path path = Path::Shortest;
    EulerOrder eulerOrder = EulerOrder::XYZ;

    double h = 0.35;           // current parameter (time for sequences), in [hMin, hMax]
    bool extrapolate = false;  // h slider over [-0.5, 1.5] instead of [0, 1]
    int ticks = 20;            // equal-h tick marks on each trace
    Vec3d traceAxis{1, 0, 0};  // body-fixed unit vector whose tip is traced on the sphere

    double durationSec = 0.0;  // 0: graph in rad per unit h; > 0: h runs over this many seconds, deg/s
    bool playing = false;
    PlayMode playMode = PlayMode::PingPong;
    double playSpeed = 1.0;

    bool showUi = true;        // H: all panels shown or hidden
    ViewSet views;
    double uiScale = 1.0;      // room settings (README: Room settings): window.json, flags,
    Theme theme = Theme::Dark; // or a scene file that sets them explicitly
    GraphMode graphMode = GraphMode::Omega;
    // Copies of the object below the sphere: 0 none; 1 one per shown method, side by side, each
    // turned by its own method at h; N >= 2 a strip of N copies at equal h from the first key to
    // the last, one row per method (at most kMaxStripRows), for slides and handouts.
    int strip = 0;
    CameraState camera;
    S3ViewState s3View;
    std::string modelPath;     // empty: the default model in assets/
    // A motion file the lesson reduces (README: Scene files, "motion"): `report --scene` and
    // `sample --scene` run its keyframe reduction; the window does not draw it yet.
    struct Motion {
        std::string file;          // as the scene file writes it
        std::string path;          // what is read: file, relative to the scene file's folder
        std::string joint;         // empty: every joint (report), the first (sample)
        int every = 0;             // > 0: keep every N-th frame, else
        double toleranceDeg = 0.0; // keys within this many degrees
    };
    std::optional<Motion> motion;
    int selectedKey = 0;       // key edited in the panels (UI only, not saved)
    SlideText slide;           // a lesson step's title band (not saved)
    // The band of numbers drawn large across the picture (number_band.hpp), in this order; empty:
    // none. A deck step names its own; --numbers and N show them outside a deck (not saved).
    std::vector<Readout> band;

    const Quatd& p() const { return sequence.keys.front().q; }
    const Quatd& q() const { return sequence.keys.back().q; }
    bool isTwoKey() const { return sequence.keys.size() == 2; }
    double tMin() const { return sequence.keys.front().time; }
    double tMax() const { return sequence.keys.back().time; }
    InterpOptions interpOptions() const { return {path, eulerOrder}; }
};

// The range h moves over: [0, 1] for two keys ([-0.5, 1.5] when extrapolating), the key times
// of a sequence otherwise. The slider, playback and the drawn traces and graph all use it.
void hRange(const SceneState& s, double& hMin, double& hMax);

inline constexpr int kMaxStrip = 12, kMaxStripRows = 4;
inline constexpr int kMaxTicks = 1000; // tick marks a trace (0: none)

// A SQUAD sequence: more than two keys and sequenceKind Squad.
bool isSquad(const SceneState& s);
// The methods drawn: the scene's, or only the first for SQUAD, which ignores the method (one
// curve). Frame, strip and layout use it.
std::vector<Method> shownMethods(const SceneState& s);
// How angular speed is shown for s, the graph and the readouts alike: rad per unit h, or deg/s
// when h runs over a duration (two keys) or for a sequence (its key times are seconds).
struct SpeedUnit {
    double perRad = 1.0;              // shown value = omega (rad per unit h, or rad/s) * perRad
    // Never "rad/h", which reads as per hour; no short form: a narrow place names the unit apart.
    const char* name = "rad per unit h";
};
SpeedUnit speedUnit(const SceneState& s);

// The traced body axis as a unit vector ((1, 0, 0) when it has no direction).
Vec3d unitTraceAxis(const SceneState& s);

// How the scene's keys are interpolated by method m: its sequence kind (piecewise for two keys),
// sign alignment and path option. The one place that says it (frame, readouts, CSV).
SequenceOptions sequenceOptions(const SceneState& s, Method m);

// Orientation of the object for method m at parameter h (time for sequences). Each call on a
// sequence of n keys costs O(n) (sign alignment); loops use PreparedOrientation.
Quatd orientationAt(const SceneState& s, Method m, double h);

// orientationAt(s, m, h) for many h, bit for bit: a sequence is prepared once (sign alignment,
// SQUAD's control points), so N points over n keys cost O(n + N log n), not O(n N). It copies
// what it needs: later changes to s are not seen.
class PreparedOrientation {
public:
    PreparedOrientation(const SceneState& s, Method m);
    Quatd at(double h) const;

private:
    Method method_;
    InterpOptions interp_;
    Quatd p_, q_;                              // two keys
    double t0_ = 0.0, t1_ = 1.0;               // their times
    std::optional<PreparedSequence> sequence_; // more than two keys
};

// A curve of q as the S^3 view and the component curves draw it: q at each h of hs (ascending),
// each sample's sign against the one before it (continueSigns), so that the drawn path is
// continuous for every method and sequence.
struct DrawnPath {
    std::vector<double> hs;
    std::vector<Quatd> xs;
    // q(h) (a tick, the current dot) with the sign of the drawn sample nearest h: on the path.
    Quatd onPath(double h, const Quatd& q) const;
};
DrawnPath drawnPath(const PreparedOrientation& at, std::vector<double> hs);

} // namespace slerpviz
