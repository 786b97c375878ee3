// What one image shows, computed from SceneState without GL: the pure half of the renderer.
// buildFrame() turns the user's state into plain geometry (3D polylines and markers, the object's
// orientation, the ghosts, the 2D graph panel in pixels); Renderer::draw() only draws it. Tests
// use buildFrame() with camera.hpp to know where a tick must land on screen.
#pragma once

#include "camera.hpp"
#include "layout.hpp"
#include "scene/scene.hpp"

#include <glm/gtc/quaternion.hpp>
#include <glm/vec4.hpp>

#include <string>
#include <vector>

namespace slerpviz {

// Intervals of each trace polyline: 256 segments keep the chord error of a 180 degree arc below
// 1 - cos(pi/512) ~ 2e-5 of the radius, far under a pixel at 8192 px.
inline constexpr int kTraceSteps = 256;
// Tick marks: diameter at 720 px (the trace line is 2.6 px there), and how far above the sphere
// they sit so that the sphere's polygons never hide them (chord sag of 96 segments: 5e-4).
inline constexpr float kTickSizePx = 7.5f;
inline constexpr float kTickLift = 1.004f;
// Samples of each graph curve.
inline constexpr int kGraphSteps = 200;
// A sequence's trace has kTraceSteps intervals a segment, but at most kMaxTraceSteps in all
// (64 segments' worth: past that a segment is a few pixels long and the cost would be the
// rasteriser's, ~30 KB a key and method).
inline constexpr int kMaxTraceSteps = 64 * kTraceSteps;
// A long sequence's curves are sampled in proportion to the pixels they are drawn on, not to
// its keys (times the methods): at most this many samples a pixel of a plot's width (the graph,
// the component curves), and of a great circle's length on the sphere for a trace (pi times the
// image's height, which bounds the sphere's diameter) and the S^3 paths. Past a pixel apart
// samples show nothing more, while each costs the rasteriser its quad: 10^4 keys with all ten
// methods and every view drew 3.2 M segments in 25 s and 2.3 GB.
inline constexpr float kSamplesPerPx = 2.0f;

struct Polyline {
    std::vector<glm::vec3> points; // world units (3D) or pixels with z = 0 (2D)
    glm::vec4 color{1.0f};
    float widthPx = 1.0f;
    float backFade = 1.0f; // 3D only: alpha factor for points on the far side of the unit sphere
    bool operator==(const Polyline&) const = default;
};

struct Marker {
    glm::vec3 pos{0.0f};
    glm::vec4 color{1.0f};
    float sizePx = 4.0f; // diameter
    bool outlined = false;
    bool operator==(const Marker&) const = default;
};

enum class TextAlign { Left, Center, Right };

struct TextItem {
    std::string text; // UTF-8 (Latin-1 and Greek glyphs are baked)
    glm::vec2 pos{0.0f}; // x: left/centre/right edge per align; y: vertical middle of the line
    glm::vec4 color{1.0f};
    float sizePx = 14.0f;
    TextAlign align = TextAlign::Left;
    bool operator==(const TextItem&) const = default;
};

struct FilledRect {
    RectPx rect;
    glm::vec4 color{1.0f};
    bool operator==(const FilledRect&) const = default;
};

// 2D layer drawn last, in pixels.
struct Overlay2D {
    std::vector<FilledRect> rects;
    std::vector<Polyline> lines;
    std::vector<Marker> markers;
    std::vector<TextItem> texts;
};

struct ModelInstance {
    glm::quat orientation{1.0f, 0.0f, 0.0f, 0.0f}; // unit
    glm::vec3 position{0.0f};                      // world units
    float scale = 1.0f;
    float alpha = 1.0f;                            // < 1: a translucent ghost
    bool operator==(const ModelInstance&) const = default;
};

// One method's trace of the body axis tip on the unit sphere. A SQUAD sequence has one trace,
// whatever the methods (method: the first one; colour: squadColor(theme)).
struct MethodTrace {
    Method method = Method::Slerp;
    glm::vec4 color{1.0f};
    std::vector<glm::vec3> path;    // kTraceSteps + 1 points
    std::vector<double> tickH;      // ticks + 1 values of h (time for sequences), equal steps; none for ticks 0
    std::vector<glm::vec3> ticks;   // axis tip at each tickH
    glm::vec3 current{0.0f};        // axis tip at the current h
};

struct GraphLayout {
    bool visible = false;
    RectPx panel; // background
    RectPx plot;  // the axes' box
    double xMin = 0.0, xMax = 1.0; // in h (or seconds)
    double yMax = 1.0;             // in the shown unit
    std::string yUnit;             // "rad per unit h" or "deg/s"
    // Sequences: a vertical marker line at each key's time (x in seconds), labelled with its
    // number; empty for two keys.
    std::vector<double> keyMarkers;
};

// The S^3 view (FrameLayout::s3): unit quaternions stereographically projected into R^3 from a
// pole chosen for the keys (s3FrameFor), turned by the view's rotation of R^4, drawn by its own
// camera inside its own room, after the scene and over it. World units are those of R^3.
struct S3Drawing {
    bool visible = false;
    RectPx room;
    CameraMatrices camera;
    std::vector<Polyline> grid;   // the reference great 2-sphere (orthogonal to the pole): the unit sphere
    std::vector<Polyline> lines;  // the great circle through the first two keys, the reference, each method's path
    std::vector<Marker> markers;  // ticks, current-h dots, the keys and their negatives, +-1, +-i, +-j, +-k
    // Per shown method (shownMethods order): its equal-h ticks as projected (those in view).
    std::vector<std::vector<glm::vec3>> ticks;
    float sphereAlpha = 0.07f;
    bool operator==(const S3Drawing&) const = default;
};
// Points of the S^3 view farther than this from the origin (near the pole, whose image is at
// infinity) are left out, and a path through there is split: at most 6 radii of the framed
// sphere, and always in front of the eye.
inline constexpr float kS3FarRadius = 6.0f;

struct FrameData {
    int width = 1, height = 1;
    float pxScale = 1.0f;   // line widths and markers scale with the image height (1 at 720 px)
    float textScale = 1.0f; // texts: pxScale times the UI scale (FrameLayout)
    glm::vec4 background{0.11f, 0.12f, 0.15f, 1.0f};
    CameraMatrices camera;
    ModelInstance object;
    bool showObject = true; // the object and its axis triad
    std::vector<ModelInstance> ghosts; // one per key: a small copy beside its axis tip (keys whose
                                       // tips coincide are stacked outwards)
    bool showSphere = true;
    float sphereAlpha = 0.10f;
    glm::vec3 sphereGlass{0.50f, 0.62f, 0.85f}, sphereRim{0.70f, 0.80f, 1.00f}; // the theme's (palette.hpp)
    std::vector<Polyline> sphereGrid;  // drawn before the traces
    std::vector<Polyline> axes;        // body-axis triad of the object (opaque)
    std::vector<Polyline> lines3d;     // traces
    std::vector<Marker> markers3d;     // ticks, current-h markers, key tips
    std::vector<MethodTrace> traces;   // one per visible method, in SceneState::methods order
    GraphLayout graph;
    GraphLayout components; // the component curves (FrameLayout::components); yMax: the |component| range
    S3Drawing s3;
    Overlay2D overlay;
};

// Precondition: width, height >= 1. Never throws for a SceneState whose keys are unit quaternions.
FrameData buildFrame(const SceneState& s, int width, int height);

// The orientation the object shows: orientationAt() for the first visible method (SLERP when none
// is visible), normalised (raw LERP is not unit: its direction is the rotation shown).
Quatd displayedOrientation(const SceneState& s);

// Split a 2D polyline into dashes of dashPx with gaps of gapPx, measured along the curve.
std::vector<Polyline> dashed(const Polyline& line, float dashPx, float gapPx);

} // namespace slerpviz
