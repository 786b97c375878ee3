// damagedRects: item-by-item comparison, conservative footprints, greedy merging.
#include "damage.hpp"

#include "line_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <glm/common.hpp>
#include <limits>

namespace slerpviz {
namespace {

// A float box grown point by point, then rounded outwards to whole pixels.
struct Box {
    float x0 = std::numeric_limits<float>::max(), y0 = std::numeric_limits<float>::max();
    float x1 = std::numeric_limits<float>::lowest(), y1 = std::numeric_limits<float>::lowest();
    void add(float x, float y) {
        x0 = std::min(x0, x), y0 = std::min(y0, y), x1 = std::max(x1, x), y1 = std::max(y1, y);
    }
    PixelRect grown(float pad) const {
        if (x1 < x0) return {};
        auto lo = [](float v) { return int(std::max(-1e6f, std::floor(v))); };
        auto hi = [](float v) { return int(std::min(1e6f, std::ceil(v))); };
        return {lo(x0 - pad), lo(y0 - pad), hi(x1 + pad), hi(y1 + pad)};
    }
};

// Pixel position of a world point (y down), or nothing when it is on or behind the eye's plane.
std::optional<glm::vec2> toPixel(const FrameData& f, const glm::vec3& p) {
    const glm::vec4 clip = f.camera.proj * f.camera.view * glm::vec4(p, 1.0f);
    if (!(clip.w > 1e-6f)) return std::nullopt;
    const glm::vec2 ndc = glm::vec2(clip) / clip.w;
    return glm::vec2((ndc.x * 0.5f + 0.5f) * float(f.width), (0.5f - ndc.y * 0.5f) * float(f.height));
}

PixelRect unite(const PixelRect& a, const PixelRect& b) {
    if (a.empty()) return b;
    if (b.empty()) return a;
    return {std::min(a.x0, b.x0), std::min(a.y0, b.y0), std::max(a.x1, b.x1), std::max(a.y1, b.y1)};
}

PixelRect clipTo(const PixelRect& r, int width, int height) {
    const PixelRect c{std::max(r.x0, 0), std::max(r.y0, 0), std::min(r.x1, width), std::min(r.y1, height)};
    return c.empty() ? PixelRect{} : c;
}

// Collects the footprints of items that differ between two frames; `known` turns false when
// one cannot be bounded.
struct Collector {
    const FrameData& before;
    const FrameData& after;
    std::vector<PixelRect> rects;
    bool known = true;

    void add(const std::optional<PixelRect>& r) {
        if (!r) known = false;
        else if (!r->empty()) rects.push_back(*r);
    }
    // Items compared by position in their lists: a changed one counts in both frames, an item
    // only one frame has in that frame.
    template <class T, class Footprint> void compare(const std::vector<T>& a, const std::vector<T>& b, Footprint fp) {
        for (size_t i = 0; i < std::max(a.size(), b.size()); ++i) {
            if (i < a.size() && i < b.size() && a[i] == b[i]) continue;
            if (i < a.size()) add(fp(a[i], before));
            if (i < b.size()) add(fp(b[i], after));
        }
    }
};

// Merges rectangles that overlap or nearly touch (when the union adds little), then the pairs
// whose union adds least until at most kMaxDamageRects are left.
std::vector<PixelRect> merged(std::vector<PixelRect> rects) {
    auto waste = [](const PixelRect& a, const PixelRect& b) { return unite(a, b).area() - a.area() - b.area(); };
    std::vector<PixelRect> out;
    for (const PixelRect& r : rects) {
        PixelRect cur = r;
        // Fold into any kept rectangle the union with which costs under 64 px of waste, and
        // repeat with the grown one (it may now reach others).
        for (bool grew = true; grew;) {
            grew = false;
            for (size_t i = 0; i < out.size(); ++i) {
                if (waste(out[i], cur) <= 64) {
                    cur = unite(out[i], cur);
                    out.erase(out.begin() + std::ptrdiff_t(i));
                    grew = true;
                    break;
                }
            }
        }
        out.push_back(cur);
    }
    while (out.size() > size_t(kMaxDamageRects)) {
        size_t bi = 0, bj = 1;
        long long best = std::numeric_limits<long long>::max();
        for (size_t i = 0; i < out.size(); ++i)
            for (size_t j = i + 1; j < out.size(); ++j)
                if (const long long w = waste(out[i], out[j]); w < best) best = w, bi = i, bj = j;
        out[bi] = unite(out[bi], out[bj]);
        out.erase(out.begin() + std::ptrdiff_t(bj));
    }
    return out;
}

} // namespace

std::optional<PixelRect> footprint(const Polyline& line, bool is3d, const FrameData& f) {
    Box box;
    for (const glm::vec3& p : line.points) {
        if (!is3d) {
            box.add(p.x, p.y);
        } else if (const auto px = toPixel(f, p)) {
            box.add(px->x, px->y);
        } else {
            return std::nullopt;
        }
    }
    // Half the width each side, a square cap of half the width past each end, the coverage
    // fringe, and a pixel for rounding.
    return box.grown(line.widthPx + kLineFringePx + 1.0f);
}

std::optional<PixelRect> footprint(const Marker& m, bool is3d, const FrameData& f) {
    glm::vec2 c(m.pos);
    if (is3d) {
        const auto px = toPixel(f, m.pos);
        if (!px) return std::nullopt;
        c = *px;
    }
    Box box;
    box.add(c.x, c.y);
    return box.grown(0.5f * m.sizePx + 2.0f); // a point sprite of sizePx, rounded to whole pixels
}

namespace {

// The box of the projections of points placed by `place`.
template <class Place>
std::optional<PixelRect> pointsFootprint(const std::vector<glm::vec3>& points, const FrameData& f, Place place) {
    Box box;
    for (const glm::vec3& p : points) {
        const auto px = toPixel(f, place(p));
        if (!px) return std::nullopt;
        box.add(px->x, px->y);
    }
    return box.grown(2.0f);
}

} // namespace

std::vector<glm::vec3> ModelHull::cubeCorners(const glm::vec3& lo, const glm::vec3& hi) {
    std::vector<glm::vec3> c;
    for (int i = 0; i < 8; ++i) c.emplace_back(i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z);
    return c;
}

ModelHull hullOf(const std::vector<glm::vec3>& vertices) {
    ModelHull h;
    if (vertices.empty()) return h;
    std::vector<glm::vec3> v = vertices;
    auto less = [](const glm::vec3& a, const glm::vec3& b) {
        return a.x != b.x ? a.x < b.x : a.y != b.y ? a.y < b.y : a.z < b.z;
    };
    std::sort(v.begin(), v.end(), less);
    v.erase(std::unique(v.begin(), v.end()), v.end());
    if (v.size() <= kMaxHullPoints) {
        h.points = std::move(v);
        return h;
    }
    glm::vec3 lo = v.front(), hi = v.front();
    for (const glm::vec3& p : v) lo = glm::min(lo, p), hi = glm::max(hi, p);
    h.points = ModelHull::cubeCorners(lo, hi);
    return h;
}

std::optional<PixelRect> footprint(const ModelInstance& m, const FrameData& f, const ModelHull& hull) {
    return pointsFootprint(hull.points, f, [&](const glm::vec3& v) { return m.position + m.orientation * (m.scale * v); });
}

std::optional<PixelRect> ballFootprint(const glm::vec3& centre, float r, const FrameData& f) {
    static const std::vector<glm::vec3> unitCube = ModelHull::cubeCorners(glm::vec3(-1.0f), glm::vec3(1.0f));
    return pointsFootprint(unitCube, f, [&](const glm::vec3& v) { return centre + r * v; });
}

PixelRect footprint(const TextItem& t) {
    // No font here: every glyph is taken as 1.25 em wide (DejaVu Sans' widest advance is ~1 em)
    // and the line as 1 em either side of its middle.
    size_t codepoints = 0;
    for (unsigned char c : t.text) codepoints += (c & 0xc0) != 0x80;
    const float w = 1.25f * t.sizePx * float(codepoints);
    const float x0 = t.align == TextAlign::Left ? t.pos.x : t.align == TextAlign::Center ? t.pos.x - 0.5f * w : t.pos.x - w;
    Box box;
    box.add(x0, t.pos.y - t.sizePx);
    box.add(x0 + w, t.pos.y + t.sizePx);
    return box.grown(2.0f);
}

PixelRect footprint(const FilledRect& r) {
    Box box;
    box.add(r.rect.x0, r.rect.y0);
    box.add(r.rect.x1, r.rect.y1);
    return box.grown(1.0f);
}

std::optional<std::vector<PixelRect>> damagedRects(const FrameData& a, const FrameData& b, const ModelHull& modelHull) {
    // Every member of FrameData and of the lists of lists it holds, named once: a member added
    // there stops this file from compiling ("decomposes into N elements") until it is named here,
    // and this is where it is compared, below (or said not to be drawn). The items themselves
    // (Polyline, Marker, ModelInstance, TextItem, FilledRect) compare every member (= default).
    [[maybe_unused]] const auto& [width, height, pxScale, textScale /* in the texts' sizePx */, background, camera,
                                  object, showObject, ghosts, showSphere, sphereAlpha, sphereGlass, sphereRim,
                                  sphereGrid, axes, lines3d, markers3d, traces /* not drawn: readouts, tests */,
                                  graph /* drawn as overlay items */, components /* the same */, s3, overlay] = b;
    [[maybe_unused]] const auto& [overlayRects, overlayLines, overlayMarkers, overlayTexts] = b.overlay;
    [[maybe_unused]] const auto& [s3Visible, s3Room, s3Camera, s3Grid, s3Lines, s3Markers,
                                  s3Ticks /* not drawn: the tests' */, s3SphereAlpha] = b.s3;

    // Changes that reach everywhere (or nearly): draw the frame whole.
    if (a.width != b.width || a.height != b.height || a.pxScale != b.pxScale || a.background != b.background ||
        a.camera.view != b.camera.view || a.camera.proj != b.camera.proj || a.camera.eye != b.camera.eye ||
        a.showSphere != b.showSphere || a.sphereAlpha != b.sphereAlpha || a.sphereGlass != b.sphereGlass ||
        a.sphereRim != b.sphereRim || !(a.sphereGrid == b.sphereGrid))
        return std::nullopt;

    Collector c{a, b, {}};
    auto line3d = [](const Polyline& l, const FrameData& f) { return footprint(l, true, f); };
    auto line2d = [](const Polyline& l, const FrameData& f) { return footprint(l, false, f); };
    auto marker3d = [](const Marker& m, const FrameData& f) { return footprint(m, true, f); };
    auto marker2d = [](const Marker& m, const FrameData& f) { return footprint(m, false, f); };
    auto model = [&](const ModelInstance& m, const FrameData& f) { return footprint(m, f, modelHull); };
    auto text = [](const TextItem& t, const FrameData&) { return std::optional(footprint(t)); };
    auto rect = [](const FilledRect& r, const FrameData&) { return std::optional(footprint(r)); };

    // The object and its triad: as one item each, present only while shown.
    const std::vector<ModelInstance> objA = a.showObject ? std::vector{a.object} : std::vector<ModelInstance>{};
    const std::vector<ModelInstance> objB = b.showObject ? std::vector{b.object} : std::vector<ModelInstance>{};
    c.compare(objA, objB, model);
    c.compare(a.showObject ? a.axes : std::vector<Polyline>{}, b.showObject ? b.axes : std::vector<Polyline>{}, line3d);
    c.compare(a.ghosts, b.ghosts, model);
    c.compare(a.lines3d, b.lines3d, line3d);
    c.compare(a.markers3d, b.markers3d, marker3d);
    // The S^3 view is drawn in its room only (scissored), by its own camera: with the same room,
    // camera and reference, its lines and markers are compared as the scene's are (footprints
    // through its camera: a step of h moves only its current-h dots); else the room is redrawn.
    if (!(a.s3 == b.s3)) {
        const S3Drawing &va = a.s3, &vb = b.s3;
        if (va.visible && vb.visible && va.room == vb.room && va.camera == vb.camera && va.grid == vb.grid &&
            va.sphereAlpha == vb.sphereAlpha) {
            FrameData seen; // what the footprints read: the size and the S^3 view's camera
            seen.width = b.width;
            seen.height = b.height;
            seen.camera = vb.camera;
            Collector inRoom{seen, seen, {}};
            inRoom.compare(va.lines, vb.lines, line3d);
            inRoom.compare(va.markers, vb.markers, marker3d);
            const PixelRect room = footprint(FilledRect{vb.room, {}});
            for (const PixelRect& r : inRoom.rects) // clipped to the room: nothing is drawn outside it
                c.rects.push_back({std::max(r.x0, room.x0), std::max(r.y0, room.y0), std::min(r.x1, room.x1),
                                   std::min(r.y1, room.y1)});
            if (!inRoom.known) c.add(room);
        } else {
            for (const S3Drawing* v : {&va, &vb})
                if (v->visible) c.add(footprint(FilledRect{v->room, {}}));
        }
    }
    c.compare(a.overlay.rects, b.overlay.rects, rect);
    c.compare(a.overlay.lines, b.overlay.lines, line2d);
    c.compare(a.overlay.markers, b.overlay.markers, marker2d);
    c.compare(a.overlay.texts, b.overlay.texts, text);
    if (!c.known) return std::nullopt;

    return mergedDamage(c.rects, b.width, b.height);
}

std::optional<std::vector<PixelRect>> mergedDamage(const std::vector<PixelRect>& rects, int width, int height) {
    std::vector<PixelRect> inside;
    for (const PixelRect& r : rects)
        if (const PixelRect k = clipTo(r, width, height); !k.empty()) inside.push_back(k);
    std::vector<PixelRect> out = merged(std::move(inside));
    long long area = 0;
    for (const PixelRect& r : out) area += r.area();
    if (2 * area > (long long)width * height) return std::nullopt;
    return out;
}

} // namespace slerpviz
