// frameLayout(), sceneCamera() and the key marks: the one place that says where things go.
#include "layout.hpp"

#include "core/measures.hpp"

#include <algorithm>
#include <glm/geometric.hpp>
#include <cmath>
#include <string_view>

namespace slerpviz {

namespace {

// Ghosts sit this far out along their tip. Keys sharing a tip (within ~3 degrees) put their
// ghosts beside the first one, one to each side along the ring (kGhostAside: a ghost's width),
// and only a fourth and later further out: the room is fitted to the three.
constexpr float kGhostOut = 1.30f, kGhostAside = 0.55f, kGhostStep = 0.30f;

// Where the k-th ghost at a tip goes (k = 0 the first key there).
glm::vec3 ghostPosition(const glm::vec3& tip, size_t k) {
    if (k == 0) return tip * kGhostOut;
    if (k <= 2) {
        // Along the ring: perpendicular to the tip, in the plane of the tip and world z (x when
        // the tip is near z), so the pair sits side by side from most views.
        const glm::vec3 ref = std::abs(tip.z) < 0.9f ? glm::vec3(0, 0, 1) : glm::vec3(1, 0, 0);
        const glm::vec3 aside = glm::normalize(glm::cross(tip, ref));
        return tip * kGhostOut + aside * (k == 1 ? kGhostAside : -kGhostAside);
    }
    return tip * (kGhostOut + kGhostStep * float(k - 2));
}
// The lens zoom is fitted at the default camera distance: the wheel still zooms in and out.
constexpr double kFitDistance = CameraState{}.distance;

glm::vec3 toVec3f(const Vec3d& v) { return {float(v.x), float(v.y), float(v.z)}; }

float sanitisedUiScale(double s) { return std::isfinite(s) ? float(std::clamp(s, 0.5, 4.0)) : 1.0f; }

// The lens zoom that makes a sphere of radius r at the origin fill `fraction` of the room's
// smaller side, seen from kFitDistance through the scene's field of view. The silhouette of a
// sphere seen from distance d spans the angle asin(r / d) off the view axis.
float fittedZoom(const CameraState& cam, const RectPx& room, int height, float r, float fraction) {
    const double fov = std::clamp(cam.fovYDeg, 5.0, 120.0) * M_PI / 180.0;
    const double a = std::asin(std::min(double(r) / kFitDistance, 0.95));
    const double radiusAtZoom1 = 0.5 * double(height) * std::tan(a) / std::tan(0.5 * fov);
    const double want = 0.5 * fraction * std::min(room.width(), room.height());
    return want > 0.0 ? float(want / radiusAtZoom1) : 0.05f;
}

} // namespace

std::vector<size_t> decoratedKeys(const SceneState& s) {
    const size_t n = s.sequence.keys.size();
    if (n > kMaxDecoratedKeys) return {0, n - 1};
    std::vector<size_t> all(n);
    for (size_t i = 0; i < n; ++i) all[i] = i;
    return all;
}

std::vector<KeyMark> keyMarks(const SceneState& s) {
    std::vector<KeyMark> marks;
    const Vec3d axis = unitTraceAxis(s);
    for (size_t i : decoratedKeys(s)) {
        const glm::vec3 tip = toVec3f(rotateVector(s.sequence.keys[i].q, axis));
        const std::string name = s.isTwoKey() ? (i == 0 ? "p" : "q") : std::to_string(i + 1);
        auto same = std::find_if(marks.begin(), marks.end(), [&](const KeyMark& k) {
            return glm::length(k.tip - tip) <= 0.05f; // 0.05: ~3 degrees
        });
        if (same == marks.end()) {
            marks.push_back({tip, name, {}, {}});
            same = marks.end() - 1;
        } else {
            same->label += ", " + name;
        }
        same->ghostPositions.push_back(ghostPosition(tip, same->keys.size()));
        same->keys.push_back(i);
    }
    return marks;
}

float sceneRadius(const SceneState& s) {
    if (!s.views.sphere) return 1.0f; // the object's axis triad (length 1)
    // The ghosts' ring with up to three keys on one tip (one beside the other: ghostPosition),
    // whatever the keys: the zoom stays put while a key is dragged. The key labels sit at 1.10,
    // inside the ring.
    return std::sqrt(kGhostOut * kGhostOut + kGhostAside * kGhostAside) + kGhostScale * kModelRadius;
}

namespace {
size_t codepoints(const std::string& text) {
    size_t n = 0;
    for (unsigned char c : text) n += (c & 0xc0) != 0x80;
    return n;
}
} // namespace

float estimatedTextWidthPx(const std::string& text, float px) {
    return 0.55f * px * float(codepoints(text));
}

float bandTextWidthPx(const std::string& text, float px) {
    // DejaVu Sans's advances in its pixel size (stb_truetype's scale for the ascent - descent),
    // a little over: a piece's box must hold its ink.
    float em = 0.0f;
    for (size_t i = 0; i < text.size();) {
        const unsigned char c = static_cast<unsigned char>(text[i]);
        if (c < 0x80) {
            em += c == ' ' || c == '.' || c == ',' || c == ':' || c == ';' || c == '\'' ? 0.28f
                  : std::string_view("()[]|/-").find(char(c)) != std::string_view::npos ? 0.34f
                  : c >= '0' && c <= '9'                               ? 0.56f
                  : c == 'M'                                           ? 0.75f
                  : c == 'W'                                           ? 0.86f
                  : c >= 'A' && c <= 'Z'                               ? 0.66f
                  : c == 'm'                                           ? 0.84f
                  : c == 'w'                                           ? 0.70f
                  : c == 'i' || c == 'j' || c == 'l'                   ? 0.25f
                  : c == 'f' || c == 't' || c == 'r'                   ? 0.36f
                  : c == 'c' || c == 's' || c == 'z'                   ? 0.48f
                  : c >= 'a' && c <= 'z'                               ? 0.55f
                                                                       : 0.73f;
            ++i;
            continue;
        }
        const size_t len = c >= 0xF0 ? 4 : c >= 0xE0 ? 3 : 2;
        const std::string_view cp(text.data() + i, std::min(len, text.size() - i));
        em += cp == "\xC2\xB7"                        ? 0.28f  // middle dot
              : cp == "\xC2\xB0" || cp == "\xC2\xB3" ? 0.44f  // degree, superscript 3
              : len == 2                              ? 0.73f  // Greek: omega 0.72, Omega 0.66
                                                      : 0.84f; // signs: minus, not equal, infinity
        i += len;
    }
    return em * px;
}

float fittedTextPx(float px, const std::string& text, float widthPx) {
    const float atOnePx = estimatedTextWidthPx(text, 1.0f);
    return std::min(px, std::max(widthPx, 0.0f) / std::max(atOnePx, 0.55f * 12.0f));
}

std::vector<std::string> wrappedLines(const std::string& text, float px, float widthPx) {
    auto width = [&](const std::string& t) { return estimatedTextWidthPx(t, px); };
    std::vector<std::string> lines;
    std::string cur;
    for (size_t a = 0; a < text.size();) {
        const size_t b = std::min(text.find(' ', a), text.size());
        const std::string word = text.substr(a, b - a);
        if (!cur.empty() && width(cur + " " + word) > widthPx) {
            lines.push_back(cur);
            cur = word;
        } else {
            cur += (cur.empty() ? "" : " ") + word;
        }
        a = b + 1;
    }
    if (!cur.empty()) lines.push_back(cur);
    return lines;
}

std::vector<std::string> slideCaptionLines(const SlideText& t) {
    std::vector<std::string> lines;
    for (size_t a = 0; !t.caption.empty() && a <= t.caption.size();) {
        const size_t b = std::min(t.caption.find('\n', a), t.caption.size());
        lines.push_back(t.caption.substr(a, b - a));
        a = b + 1;
    }
    return lines;
}

int stripRows(const SceneState& s) {
    if (s.strip <= 0) return 0;
    if (s.strip == 1) return 1;
    return std::clamp(int(shownMethods(s).size()), 1, kMaxStripRows);
}

namespace {

// The band's rows at px across [x0, x1], flowing: a readout goes on the line before it when all
// of it fits there (two ems after it), else it starts a line; its label always goes with its
// first value, and a later value that would pass x1 starts a line of its own, indented by an
// em, without the dot before it. Returns the lines used; the pieces' y is the line's index until
// bandLayout places them.
int placeBandRows(const std::vector<BandRow>& rows, float px, float x0, float x1,
                  std::vector<BandText>& out) {
    out.clear();
    const float gap = 0.3f * px, readoutGap = 2.0f * px;
    int line = 0;
    float x = x0;
    bool lineEmpty = true;
    auto width = [&](const std::vector<const BandPiece*>& pieces, bool withSeparator) {
        float w = 0.0f;
        for (const BandPiece* p : pieces)
            if (withSeparator || p->kind != BandPiece::Separator) w += bandTextWidthPx(p->text, px) + gap;
        return w - gap;
    };
    for (const BandRow& row : rows) {
        // Units that never break: the label with the first value, then each (dot, value).
        std::vector<std::vector<const BandPiece*>> units{{}};
        std::vector<const BandPiece*> all;
        for (const BandPiece& p : row) {
            if (p.kind == BandPiece::Separator && !units.back().empty() &&
                units.back().back()->kind == BandPiece::Value)
                units.emplace_back();
            units.back().push_back(&p);
            all.push_back(&p);
        }
        if (!lineEmpty && x + readoutGap + width(all, true) > x1) {
            ++line;
            x = x0;
            lineEmpty = true;
        }
        for (size_t u = 0; u < units.size(); ++u) {
            const float lead = lineEmpty ? 0.0f : u == 0 ? readoutGap : gap;
            bool separator = u > 0 && !lineEmpty;
            if (!lineEmpty && x + lead + width(units[u], separator) > x1) {
                ++line;
                x = u == 0 ? x0 : x0 + px;
                lineEmpty = true;
                separator = false;
            } else {
                x += lead;
            }
            for (const BandPiece* p : units[u]) {
                if (p->kind == BandPiece::Separator && !separator) continue;
                const float w = bandTextWidthPx(p->text, px);
                out.push_back({*p, {x, float(line)}, {x, 0, x + w, 0}});
                x += w + gap;
            }
            x -= gap;
            lineEmpty = false;
        }
    }
    return lineEmpty ? line : line + 1;
}

// The band of numbers below `top`: its rows at kBandPx times the text scale, smaller only where
// they would take more than kMaxBandShare of the height or a piece would not fit the width.
// Returns the band's bottom.
float bandLayout(const SceneState& s, FrameLayout& l, float top, float m) {
    const std::vector<BandRow> rows = bandRows(s);
    if (rows.empty()) return top;
    const float w = float(l.width), h = float(l.height);
    const float x0 = 2.0f * m, x1 = w - 2.0f * m;
    // The widest unit that never breaks fits the width at px: a label with its first value, or a
    // later value on a wrapped line (indented by an em); at 1 px.
    float widest = 0.0f;
    for (const BandRow& row : rows) {
        float first = 0.0f;
        bool firstValue = true;
        for (const BandPiece& p : row) {
            if (p.kind == BandPiece::Separator) continue;
            const float pw = bandTextWidthPx(p.text, 1.0f);
            if (firstValue) first += pw + (p.kind == BandPiece::Value ? 0.0f : 0.3f);
            widest = std::max(widest, firstValue ? first : pw + 1.0f);
            if (p.kind == BandPiece::Value) firstValue = false;
        }
    }
    // 160 px at most: the renderer bakes a font size into one atlas of up to 4096 px a side.
    float px = std::min({kBandPx * l.textScale, (x1 - x0) / widest, 160.0f});
    const float lineH = 1.25f;
    int lines = placeBandRows(rows, px, x0, x1, l.numbersText);
    for (int i = 0; i < 20 && lineH * px * float(lines) + m > kMaxBandShare * h; ++i)
        lines = placeBandRows(rows, px *= 0.92f, x0, x1, l.numbersText);
    l.numbersPx = px;
    const float y0 = top + 0.5f * m;
    for (BandText& t : l.numbersText) {
        const float mid = y0 + (t.pos.y + 0.5f) * lineH * px;
        t.pos.y = mid;
        // The ink of a line: the renderer puts the baseline 0.36 of the size below the middle;
        // DejaVu's tallest glyphs reach 0.76 above it, its descenders 0.24 below.
        t.box.y0 = mid - 0.5f * px;
        t.box.y1 = mid + 0.6f * px;
    }
    const float bottom = y0 + lineH * px * float(lines) + 0.5f * m;
    l.numbers = {0.0f, top, w, bottom};
    return bottom;
}

} // namespace

FrameLayout frameLayout(const SceneState& s, int width, int height) {
    FrameLayout l;
    l.width = std::max(width, 1);
    l.height = std::max(height, 1);
    const float w = float(l.width), h = float(l.height);
    l.pxScale = std::max(h / kReferenceHeightPx, 0.42f);
    l.textScale = l.pxScale * sanitisedUiScale(s.uiScale);
    const float m = 8.0f * l.pxScale;
    const bool editable = s.sequence.keys.size() >= 2;
    const bool controls = s.showUi && s.views.controls && editable;
    const bool readouts = s.showUi && s.views.readouts && editable;
    const bool graph = s.views.graph, components = s.views.components;
    const bool plots = graph || components;
    const bool landscape = w >= 1.15f * h;

    // The columns: landscape, the controls on the left and a right column of 0.38 w with the
    // readouts above the graph; portrait, both panels above the graph, which spans the bottom.
    const float rightW = landscape ? 0.38f * w : 0.30f * w;
    const float controlsCap = landscape ? 0.34f * w : 0.30f * w;
    float fitScale = l.textScale;
    if (controls) fitScale = std::min(fitScale, controlsCap / (kMinControlsEm * kPanelFontPx));
    if (readouts) fitScale = std::min(fitScale, (rightW - m) / (kMinReadoutsEm * kPanelFontPx));
    fitScale = std::min(fitScale, kMaxPanelFontPx / kPanelFontPx);
    // Half-pixel steps of the font: a window being resized does not rebuild the atlas every frame.
    // kMinPanelFontPx is a whole number of them: a fit of at least it is never rounded below it.
    const float minScale = kMinPanelFontPx / kPanelFontPx;
    l.panelScale = std::max(std::floor(fitScale * 32.0f) / 32.0f, minScale);
    const float em = kPanelFontPx * l.panelScale;
    const float controlsW = std::min(20.0f * em, controlsCap);

    // A lesson step's band across the top: its title (large in the unattended mode) and caption,
    // each line at most as large as fits the width (~0.55 em a character of DejaVu Sans).
    float top = 0.0f;
    if (!s.slide.title.empty()) {
        auto fit = [&](float px, const std::string& text) { return fittedTextPx(px, text, w - 2.0f * m); };
        const std::vector<std::string> lines = slideCaptionLines(s.slide);
        l.slideTitlePx = fit((s.slide.large ? 40.0f : 24.0f) * l.textScale, s.slide.title + "    " + s.slide.counter);
        float caption = 17.0f * l.textScale;
        for (const std::string& line : lines) caption = fit(caption, line);
        caption = std::max(caption, kMinCaptionPx * l.textScale);
        l.slideCaptionPx = lines.empty() ? 0.0f : caption;
        for (const std::string& line : lines)
            for (std::string& part : wrappedLines(line, caption, w - 2.0f * m))
                l.slideCaption.push_back(std::move(part));
        // Wrapped lines may take more of the height than two would (0.3 of it).
        const float cap = (l.slideCaption.size() > lines.size() ? 0.45f : 0.3f) * h;
        top = std::min(m + 1.35f * l.slideTitlePx +
                           1.3f * l.slideCaptionPx * float(l.slideCaption.size()) + m,
                       cap);
        l.slide = {0.0f, 0.0f, w, top};
    }
    top = bandLayout(s, l, top, m);

    const float graphTop = top + (landscape ? 0.5f : 0.64f) * (h - top);
    // The plots' place: the angular-velocity graph and the component curves share it, stacked in
    // the landscape column, side by side across the portrait foot.
    if (plots) {
        const RectPx place = landscape ? RectPx{w - rightW, graphTop, w - m, h - m} : RectPx{m, graphTop, w - m, h - m};
        if (graph && components) {
            const float midY = 0.5f * (place.y0 + place.y1), midX = 0.5f * (place.x0 + place.x1);
            l.graph = landscape ? RectPx{place.x0, place.y0, place.x1, midY - 0.5f * m}
                                : RectPx{place.x0, place.y0, midX - 0.5f * m, place.y1};
            l.components = landscape ? RectPx{place.x0, midY + 0.5f * m, place.x1, place.y1}
                                     : RectPx{midX + 0.5f * m, place.y0, place.x1, place.y1};
        } else {
            (graph ? l.graph : l.components) = place;
        }
    }
    // Panels that cannot be drawn at kMinPanelFontPx are left out (both: their widths are fitted
    // together), as is one shorter than kMinPanelEm; what the rest gets follows as if hidden.
    const bool panelsFit = fitScale >= minScale;
    const float panelsTop = top + m, minPanelH = kMinPanelEm * em;
    const float controlsBottom = landscape ? h - m : graphTop - m;
    const float readoutsBottom = landscape && !plots ? h - m : graphTop - m;
    const bool showControls = controls && panelsFit && controlsBottom - panelsTop >= minPanelH;
    const bool showReadouts = readouts && panelsFit && readoutsBottom - panelsTop >= minPanelH;
    if (showControls) l.controls = {m, panelsTop, m + controlsW, controlsBottom};
    if (showReadouts) l.readouts = {w - rightW, panelsTop, w - m, readoutsBottom};

    // The scene's room: between the panels (and beside the graph's column in landscape).
    l.scene.x0 = showControls ? l.controls.x1 + m : 0.0f;
    l.scene.x1 = landscape ? (plots || showReadouts ? w - rightW - m : w)
                           : (showReadouts ? l.readouts.x0 - m : w);
    l.scene.y0 = top;
    l.scene.y1 = landscape || !plots ? h : graphTop - m;
    // The strip's band: 0.12 h a row (one row alone 0.17 h), at most 0.36 h, at the room's foot.
    const int rows = stripRows(s);
    if (rows > 0) {
        const float band = (rows == 1 ? 0.17f : std::min(0.36f, 0.12f * float(rows))) * h;
        l.strip = {l.scene.x0 + m, l.scene.y1 - band, l.scene.x1 - m, l.scene.y1 - m};
        l.scene.y1 -= band;
    }
    l.scene.x1 = std::max(l.scene.x1, l.scene.x0);
    l.scene.y1 = std::max(l.scene.y1, l.scene.y0);
    if (s.views.s3) {
        // Beside the S^2 scene along the room's longer side, or the whole room without it.
        const RectPx room = l.scene;
        if (s.views.object || s.views.sphere) {
            const bool sideBySide = room.width() >= room.height();
            const float midX = 0.5f * (room.x0 + room.x1), midY = 0.5f * (room.y0 + room.y1);
            l.scene = sideBySide ? RectPx{room.x0, room.y0, midX, room.y1} : RectPx{room.x0, room.y0, room.x1, midY};
            l.s3 = sideBySide ? RectPx{midX, room.y0, room.x1, room.y1} : RectPx{room.x0, midY, room.x1, room.y1};
        } else {
            l.s3 = room;
        }
        // Framed between a note's band at the top and at the foot (when the room is tall enough).
        const float band = std::min(1.6f * kS3NotePx * l.textScale, 0.15f * l.s3.height());
        const RectPx framed{l.s3.x0, l.s3.y0 + band, l.s3.x1, l.s3.y1 - band};
        l.s3CenterPx = {0.5f * (framed.x0 + framed.x1), 0.5f * (framed.y0 + framed.y1)};
        l.s3Zoom = fittedZoom(s.s3View.camera, framed, l.height, kS3Radius, 0.96f);
    }
    l.sceneCenterPx = {0.5f * (l.scene.x0 + l.scene.x1), 0.5f * (l.scene.y0 + l.scene.y1)};
    l.sceneZoom = fittedZoom(s.camera, l.scene, l.height, sceneRadius(s), 0.96f);
    return l;
}

CameraMatrices sceneCamera(const SceneState& s, int width, int height) {
    const FrameLayout lay = frameLayout(s, width, height);
    return cameraMatrices(s.camera, lay.width, lay.height, lay.sceneCenterPx, lay.sceneZoom);
}

CameraMatrices s3Camera(const SceneState& s, int width, int height) {
    const FrameLayout lay = frameLayout(s, width, height);
    return cameraMatrices(s.s3View.camera, lay.width, lay.height, lay.s3CenterPx, lay.s3Zoom);
}

} // namespace slerpviz
