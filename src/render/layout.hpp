// Where everything goes in a width x height window or image, derived once from the scene: the
// panels' rectangles, the graph's, the strip's, the free room the scene is framed in, and the
// camera that frames the sphere, its ghosts and labels inside that room. The renderer
// (buildFrame), the panels (drawPanels), arcball picking, the window and `slerpviz render` all
// take it from here. GL-free and ImGui-free (GLM only), so tests check it directly.
//
// Sizes: the layout is that of a 720 px high window, scaled. pxScale = height / 720 sizes lines
// and markers; textScale = pxScale * uiScale sizes every text (the panels' font is 16 px times
// it, the graph's 15 px). So UI scale 1 means the same picture at 720p, 1080p and 4K, and 2 is
// twice the text of 1. The panels' own scale stops growing where the window cannot hold their
// columns at their narrowest (kMinControlsEm, kMinReadoutsEm): past it they would clip.
#pragma once

#include "camera.hpp"
#include "scene/number_band.hpp"
#include "scene/scene.hpp"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <string>
#include <vector>

namespace slerpviz {

inline constexpr float kReferenceHeightPx = 720.0f;
// Radius of the default (and every loaded) model after normalisation, world units: the model sits
// inside the unit sphere with room for the axis triad (length 1) to reach the sphere.
inline constexpr float kModelRadius = 0.72f;
// Per-key decorations (ghost objects, key labels, the graph's key lines and numbers) are drawn
// for sequences of up to this many keys; longer ones show only the first and last key's: at that
// density they would be a smear, and every ghost is a draw of the whole model.
inline constexpr size_t kMaxDecoratedKeys = 64;
inline constexpr float kPanelFontPx = 16.0f; // ImGui's font at textScale 1
// The narrowest columns the panels are laid out for, in ems of their font.
inline constexpr float kMinControlsEm = 15.0f, kMinReadoutsEm = 17.0f;
// The panels' font at most (a 8192 px high image would ask for 182 px): ImGui bakes every glyph
// into one texture, which at that size would take hundreds of megabytes.
inline constexpr float kMaxPanelFontPx = 96.0f;
// The panels' font at least, and the height a panel needs (its title bar, a tab bar or header and
// a line), in ems of that font: a panel that would be smaller is left out and the scene takes its
// place. So every picture from 16x16 up has panels that can be drawn: below ~3 px ImGui's style
// sizes, which it floors to whole pixels, reach 0 (the scrollbar's 14 px at 1/16 of the size: its
// assertion aborted 64x64 renders), and text is no longer letters. 3 px keeps UI scale 0.5 at 240
// px high.
inline constexpr float kMinPanelFontPx = 3.0f, kMinPanelEm = 5.0f;

struct RectPx {
    float x0 = 0, y0 = 0, x1 = 0, y1 = 0; // pixels, origin top-left, y down
    float width() const { return x1 - x0; }
    float height() const { return y1 - y0; }
    bool empty() const { return !(x1 > x0 && y1 > y0); }
    bool contains(glm::vec2 p) const { return p.x >= x0 && p.x < x1 && p.y >= y0 && p.y < y1; }
    bool contains(const RectPx& r) const { return r.x0 >= x0 && r.x1 <= x1 && r.y0 >= y0 && r.y1 <= y1; }
    bool meets(const RectPx& r) const {
        return !empty() && !r.empty() && r.x0 < x1 && x0 < r.x1 && r.y0 < y1 && y0 < r.y1;
    }
    bool operator==(const RectPx&) const = default;
};

// One piece of the band of numbers as laid out: its text, where it goes (x its left edge, y the
// middle of its line, as TextItem's), the box its estimated width fills, and what colours it.
struct BandText {
    BandPiece piece;
    glm::vec2 pos{0.0f};
    RectPx box;
};

struct FrameLayout {
    int width = 1, height = 1;
    float pxScale = 1.0f;    // height / 720, at least 0.42: line widths and markers
    float textScale = 1.0f;  // pxScale * uiScale: the graph's and the scene's text
    float panelScale = 1.0f; // the panels' text: textScale, capped where their columns would not
                             // fit (at least kMinPanelFontPx / kPanelFontPx)
    RectPx controls;         // the controls panel (empty: hidden, or too small: kMinPanelFontPx)
    RectPx readouts;         // the readouts panel (empty: hidden, or too small)
    RectPx graph;            // the graph panel (empty: hidden)
    RectPx components;       // the component curves' panel (empty: hidden); shares the graph's place
    RectPx strip;            // the band of object copies below the sphere (empty: none)
    RectPx scene;            // the free room: the sphere, ghosts and labels are framed inside it
    RectPx slide;            // a lesson step's title band across the top (empty: no step)
    float slideTitlePx = 0, slideCaptionPx = 0; // its fonts
    // The caption's lines as drawn: its own, each wrapped at blanks where it would not fit the
    // band at kMinCaptionPx (a caption is never drawn smaller, nor cut).
    std::vector<std::string> slideCaption;
    // The band of numbers (SceneState::band, number_band.hpp) across the window under the slide's
    // band (empty: none): its font, sized by the window's height (kBandPx), and its pieces, each
    // inside it. The panels, the graph and the scene's room start below it.
    RectPx numbers;
    float numbersPx = 0;
    std::vector<BandText> numbersText;
    glm::vec2 sceneCenterPx{0.0f};
    float sceneZoom = 1.0f;  // the lens zoom that frames sceneRadius() at the default distance
    // The S^3 view's room (empty: hidden): beside the scene's (the room split in two along its
    // longer side), or all of it when the object and the sphere are hidden.
    RectPx s3;
    glm::vec2 s3CenterPx{0.0f};
    float s3Zoom = 1.0f;     // frames kS3Radius at the default distance
};

// The radius the S^3 view is framed to: the unit sphere (the great 2-sphere orthogonal to the
// pole, where the keys and their negatives lie by default) and the labels just outside it.
inline constexpr float kS3Radius = 1.25f;
// Its notes' font at textScale 1: a line at its top (what it shows) and at its foot (what leaves
// S^3), in bands the sphere is framed between.
inline constexpr float kS3NotePx = 13.0f;

// The layout of s at that size: its UI scale, its panels (showUi and views), its graph, its
// strip (SceneState::strip). Precondition: none (sizes below 1 count as 1).
FrameLayout frameLayout(const SceneState& s, int width, int height);
// The width of one line of text at px, estimated: DejaVu Sans averages ~0.55 em a character (a
// UTF-8 code point).
float estimatedTextWidthPx(const std::string& text, float px);
// The size, at most px, at which one line of text fits widthPx by that estimate (lines under 12
// characters count as 12).
float fittedTextPx(float px, const std::string& text, float widthPx);
// text broken at spaces into lines that fit widthPx at px (same estimate); a word longer than
// the width gets a line of its own.
std::vector<std::string> wrappedLines(const std::string& text, float px, float widthPx);
// A step's caption is drawn at 17 px at 720 px (times the text scale), shrunk to fit the width
// but never below this: 14 px at 720 px is read from the back of a lecture room on a projector
// (the panels' own text is 16 px). A line too long for the width there wraps onto more lines.
inline constexpr float kMinCaptionPx = 14.0f;

// The band of numbers' font at textScale 1 (720 px): 24 px, whose capitals (0.626 of the pixel
// size in DejaVu Sans) are 15 px, so that at UI scale 2 they are 1/25 of the window's height and
// more (45 px at 1080, 32 px at 768): what a student 15 m from a projector reads. Shrunk only
// where the rows would take more than kMaxBandShare of the height, or a piece the width.
inline constexpr float kBandPx = 24.0f;
inline constexpr float kMaxBandShare = 0.4f;
// The width of a band's text at px, by DejaVu Sans's advances (digits 0.55 of the pixel size,
// capitals up to 0.65, M and W 0.85, blanks and dots 0.28): never under what is drawn, so a
// piece's box holds its ink.
float bandTextWidthPx(const std::string& text, float px);

// The caption's lines (split at '\n'; none when empty).
std::vector<std::string> slideCaptionLines(const SlideText& t);
// Rows of the strip: 1 side by side (strip 1), else one per shown method up to kMaxStripRows.
int stripRows(const SceneState& s);
// The camera buildFrame() uses for s at that size: use it to hit-test or project in the same
// pixels as the image.
CameraMatrices sceneCamera(const SceneState& s, int width, int height);
// The S^3 view's camera (s.s3View.camera, framed in FrameLayout::s3).
CameraMatrices s3Camera(const SceneState& s, int width, int height);

// A key's mark on the sphere: the traced axis tip, its label ("p", "q", "1, 3") and the
// translucent copies of the object beside it (keys whose tips coincide share one mark, their
// ghosts side by side along the ring).
struct KeyMark {
    glm::vec3 tip{0.0f};
    std::string label;
    std::vector<glm::vec3> ghostPositions;
    std::vector<size_t> keys; // indices into s.sequence.keys, one per ghost
};
inline constexpr float kGhostScale = 0.36f; // of the model, whose radius is kModelRadius
std::vector<KeyMark> keyMarks(const SceneState& s);
// The keys that get a ghost, a label and a graph line: all, or the ends of a long sequence.
std::vector<size_t> decoratedKeys(const SceneState& s);
// The radius about the origin, in world units, that the scene's room is fitted to: the sphere
// (and the axis triad), the key labels and the ghosts (up to three keys on one tip; a fourth
// there sits further out). It depends on the views only, never on the keys.
float sceneRadius(const SceneState& s);

} // namespace slerpviz
