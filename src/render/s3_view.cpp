// The S^3 view of buildFrame() (FrameData::s3, frame.hpp's S3Drawing): the keys and each shown
// method's q(h) as unit quaternions, stereographically projected into R^3, with the view's labels
// and notes in the overlay. No GL here.
#include "frame_detail.hpp"

#include "core/measures.hpp"
#include "core/stereographic.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>

namespace slerpviz::frame_detail {
namespace {

// Points of R^4 into the S^3 view: the frame chosen for the keys, turned by the view's rotation;
// points past the far radius (near the pole) are left out.
struct S3Projector {
    S3Frame<double> frame;
    double far = kS3FarRadius;
    std::optional<glm::vec3> at(const Quatd& x) const {
        if (!(1.0 - dot4(x, frame.pole) > 1e-12)) return std::nullopt;
        const Vec3d y = stereographic(frame, x);
        if (!(glm::length(y) <= far)) return std::nullopt;
        return toVec3f(y);
    }
    // The polyline through the points, split where one is left out (a circle through the pole
    // is a line through infinity: two pieces).
    void addPath(std::vector<Polyline>& out, const std::vector<Quatd>& xs,
                 const Polyline& style) const {
        Polyline piece = style;
        auto flush = [&] {
            if (piece.points.size() >= 2) out.push_back(piece);
            piece.points.clear();
        };
        for (const Quatd& x : xs) {
            if (const auto y = at(x))
                piece.points.push_back(*y);
            else
                flush();
        }
        flush();
    }
};

// q(h) of method m at the S^2 trace's samples (traceHValues), raw (LERP's is not unit: the
// central projection draws its chord), each sample's sign against the one before (drawnPath).
DrawnPath pathOf(const SceneState& s, Method m, int heightPx) {
    return drawnPath(PreparedOrientation(s, m), traceHValues(s, heightPx));
}

// The S^3 view as it is built: the frame chosen for the keys (home, whose first two axes span
// the great circle of the first two keys) and the projection through the view's rotation. The
// steps below (addS3View) each add one part of the view.
struct S3Build {
    FrameData& f;
    const SceneState& s;
    const FrameLayout& lay;
    const ThemePalette& pal;
    S3Frame<double> home;
    S3Projector proj;
    std::vector<Method> shown;
    // The points' labels, emitted together by addS3Labels (the basis's first): a basis label
    // that would touch a key's is left out.
    std::vector<TextItem> basisLabels, keyLabels;
    // Keys the view does not show whole: past the far radius, or with their label outside the
    // room (the SQUAD lesson's key 3 lands at radius ~1.65, on the room's edge). Said in a note.
    std::vector<std::string> offView;
};

// Whether the layout has a room for the view; if so, the view's room and camera.
bool placeS3View(S3Drawing& v, const SceneState& s, const FrameLayout& lay) {
    v.visible = !lay.s3.empty() && lay.s3.width() > 8.0f && lay.s3.height() > 8.0f;
    if (!v.visible) return false;
    v.room = lay.s3;
    v.camera = cameraMatrices(s.s3View.camera, lay.width, lay.height, lay.s3CenterPx, lay.s3Zoom);
    return true;
}

S3Build startS3Build(FrameData& f, const SceneState& s, const FrameLayout& lay) {
    std::vector<Quatd> keys;
    for (const Keyframe& k : s.sequence.keys)
        keys.push_back(k.q);
    const S3Frame<double> home = s3FrameFor(keys);
    return {f,
            s,
            lay,
            themePalette(s.theme),
            home,
            {rotatedFrame(home, normalisedRotation(s.s3View.rotation)),
             std::min(double(kS3FarRadius), 0.8 * s.s3View.camera.distance)},
            shownMethods(s),
            {},
            {},
            {}};
}

// What the paths are seen against: the unit sphere (the image of the great 2-sphere orthogonal
// to the pole), the great circle through the first two keys (through p, q, -p and -q) and the
// reference (referenceScene), faint.
void addS3Reference(S3Build& b) {
    S3Drawing& v = b.f.s3;
    const float px = b.f.pxScale;
    v.grid = sphereGridLines(b.pal, px);
    std::vector<Quatd> circle;
    for (int i = 0; i <= 360; ++i) {
        const double t = 2.0 * M_PI * i / 360.0;
        circle.push_back(b.home.axes[0] * std::cos(t) + b.home.axes[1] * std::sin(t));
    }
    b.proj.addPath(v.lines, circle,
                   {{}, towardsWhite(b.pal.sphereEquator, 0.2f), 1.4f * px, 0.45f});
    if (const std::optional<SceneState> ref = referenceScene(b.s, nullptr)) {
        glm::vec4 c = methodColor(Method::Slerp, b.s.theme);
        c.a = 0.45f;
        b.proj.addPath(v.lines, pathOf(*ref, Method::Slerp, b.f.height).xs, {{}, c, 1.2f * px, 0.35f});
    }
}

// Each shown method's path and its ticks (those in view, also in v.ticks). Returns the dots at
// the current h, which go on top of every other marker.
std::vector<Marker> addS3Paths(S3Build& b) {
    S3Drawing& v = b.f.s3;
    const float px = b.f.pxScale;
    const std::vector<double> tickH = tickHValues(b.s);
    std::vector<Marker> current;
    for (Method m : b.shown) {
        const glm::vec4 c = curveColor(b.s, m);
        const DrawnPath path = pathOf(b.s, m, b.f.height);
        b.proj.addPath(v.lines, path.xs, {{}, c, 2.6f * px, 0.35f});
        // The ticks and the dot on the drawn path: each with the sign of its nearest sample.
        const PreparedOrientation at(b.s, m);
        v.ticks.emplace_back();
        for (double h : tickH)
            if (const auto y = b.proj.at(path.onPath(h, at.at(h)))) {
                v.markers.push_back({*y, c, kTickSizePx * px, false});
                v.ticks.back().push_back(*y);
            }
        if (const auto y = b.proj.at(path.onPath(b.s.h, at.at(b.s.h))))
            current.push_back({*y, c, 14.0f * px, true});
    }
    return current;
}

// A point's label just outside it (away from the origin), when that falls inside the room;
// whether it did.
bool addS3Label(const S3Build& b, std::vector<TextItem>& labels, const glm::vec3& at,
                const std::string& text, const glm::vec4& color, float px) {
    const float r = glm::length(at);
    const glm::vec3 out = r > 1e-3f ? at * (1.0f + 0.13f / r) : at + glm::vec3(0, 0, 0.13f);
    const glm::vec3 pix = projectToPixel(b.f.s3.camera, out);
    if (!b.lay.s3.contains(glm::vec2(pix.x, pix.y))) return false;
    labels.push_back({text, {pix.x, pix.y}, color, px, TextAlign::Center});
    return true;
}

} // namespace

// Whether two centred labels' boxes come closer than a fifth of their size: widths by the
// layout's estimate (estimatedTextWidthPx).
bool labelsTouch(const TextItem& a, const TextItem& b) {
    const auto halfWidth = [](const TextItem& t) { return 0.5f * estimatedTextWidthPx(t.text, t.sizePx); };
    const float gap = 0.2f * std::max(a.sizePx, b.sizePx);
    return std::abs(a.pos.x - b.pos.x) < halfWidth(a) + halfWidth(b) + gap &&
           std::abs(a.pos.y - b.pos.y) < 0.5f * (a.sizePx + b.sizePx) + gap;
}

// Key labels kept off each other ("-q" beside "p" read "-qp"): one that would touch a label
// placed before it moves away from that one's centre (down where they coincide) a fifth of its
// size at a time, at most 40 times, and stays inside the room.
void separateKeyLabels(std::vector<TextItem>& labels, const RectPx& room) {
    for (size_t i = 1; i < labels.size(); ++i) {
        TextItem& t = labels[i];
        const float halfW = 0.5f * estimatedTextWidthPx(t.text, t.sizePx);
        for (int step = 0; step < 40; ++step) {
            const auto hit = std::find_if(labels.begin(), labels.begin() + long(i),
                                          [&](const TextItem& k) { return labelsTouch(t, k); });
            if (hit == labels.begin() + long(i)) break;
            glm::vec2 away = t.pos - hit->pos;
            if (glm::length(away) < 1e-3f) away = {0.0f, 1.0f};
            t.pos += glm::normalize(away) * (0.2f * t.sizePx);
            t.pos.x = std::clamp(t.pos.x, std::min(room.x0 + halfW, room.x1), std::max(room.x1 - halfW, room.x0));
            t.pos.y = std::clamp(t.pos.y, std::min(room.y0 + 0.5f * t.sizePx, room.y1), std::max(room.y1 - 0.5f * t.sizePx, room.y0));
        }
    }
}

namespace {

// The labels, the basis's first (as before the keys were labelled over them); a basis label
// that would touch a key's is left out, its dim dot stays.
void addS3Labels(S3Build& b) {
    separateKeyLabels(b.keyLabels, b.lay.s3);
    for (const TextItem& t : b.basisLabels)
        if (std::none_of(b.keyLabels.begin(), b.keyLabels.end(),
                         [&](const TextItem& k) { return labelsTouch(t, k); }))
            b.f.overlay.texts.push_back(t);
    b.f.overlay.texts.insert(b.f.overlay.texts.end(), b.keyLabels.begin(), b.keyLabels.end());
}

// Whether a key or its negative is at x: its label wins over the basis's.
bool isKeyOrNegative(const SceneState& s, const Quatd& x) {
    for (size_t i : decoratedKeys(s))
        if (std::abs(dot4(x, s.sequence.keys[i].q)) > 0.9995) return true;
    return false;
}

// The basis 1, i, j, k and their negatives, dim and small, where no key is.
void addS3Basis(S3Build& b) {
    const float dimPx = 12.0f * b.f.textScale;
    const std::vector<std::pair<Quatd, const char*>> basis{{Quatd(1, 0, 0, 0), "1"},
                                                           {Quatd(0, 1, 0, 0), "i"},
                                                           {Quatd(0, 0, 1, 0), "j"},
                                                           {Quatd(0, 0, 0, 1), "k"}};
    for (const auto& [e, name] : basis)
        for (double sign : {1.0, -1.0})
            if (const auto y = isKeyOrNegative(b.s, e) ? std::nullopt : b.proj.at(e * sign)) {
                b.f.s3.markers.push_back({*y, b.pal.dimText, 5.0f * b.f.pxScale, false});
                addS3Label(b, b.basisLabels, *y, std::string(sign < 0 ? "\xE2\x88\x92" : "") + name,
                           b.pal.dimText,
                           dimPx); // U+2212 minus
            }
}

// Two keys: q and -q (p and -p) are inverse points on opposite sides, joined by a dashed
// segment: it passes through the origin, however the view is turned.
void addS3Antipodes(S3Build& b) {
    if (!b.s.isTwoKey()) return;
    for (const Quatd& k : {b.s.p(), b.s.q()})
        if (const auto y = b.proj.at(k), minus = b.proj.at(-k); y && minus) {
            const Polyline l{{*y, *minus},
                             glm::vec4(glm::vec3(b.pal.keyLabel), 0.30f),
                             1.0f * b.f.pxScale,
                             1.0f};
            for (Polyline& d : dashed(l, 0.05f, 0.04f))
                b.f.s3.lines.push_back(std::move(d));
        }
}

// The keys, labelled p and q (1, 2, 3... for sequences), and their negatives, labelled when
// there are at most 8 keys.
void addS3Keys(S3Build& b) {
    const SceneState& s = b.s;
    const float keyPx = 15.0f * b.f.textScale;
    for (size_t i : decoratedKeys(s)) {
        const std::string name = s.isTwoKey() ? (i == 0 ? "p" : "q") : std::to_string(i + 1);
        const Quatd& k = s.sequence.keys[i].q;
        const auto y = b.proj.at(k);
        if (y) b.f.s3.markers.push_back({*y, b.pal.keyLabel, 9.0f * b.f.pxScale, true});
        // Off view: past the far radius, or its label (just outside it) leaves the room.
        if (!y || !addS3Label(b, b.keyLabels, *y, name, b.pal.keyLabel, keyPx)) b.offView.push_back(name);
        if (const auto minus = b.proj.at(-k)) {
            b.f.s3.markers.push_back({*minus, b.pal.keyLabel, 7.0f * b.f.pxScale, false});
            if (s.sequence.keys.size() <= 8)
                addS3Label(b, b.keyLabels, *minus, "\xE2\x88\x92" + name, b.pal.keyLabel, keyPx);
        }
    }
}

// The room's margin for its notes.
float s3NoteMargin(const S3Build& b) {
    return 8.0f * b.f.pxScale;
}

// One note of the view at y, moving y on: as large as the room's width lets it be, shrunk to
// three quarters of px at most, then wrapped; `down` false stacks its lines upwards from y (the
// foot).
void addS3Note(const S3Build& b, const std::string& text, float px, float& y,
               const glm::vec4& color, bool down) {
    const float m = s3NoteMargin(b), roomW = b.lay.s3.width() - 2.0f * m;
    const float size = std::max(fittedTextPx(px, text, roomW), 0.75f * px);
    std::vector<std::string> lines = wrappedLines(text, size, roomW);
    if (!down) std::reverse(lines.begin(), lines.end());
    for (const std::string& l : lines) {
        b.f.overlay.texts.push_back({l, {b.lay.s3.x0 + m, y}, color, size, TextAlign::Left});
        y += (down ? 1.25f : -1.25f) * size;
    }
}

// What the view shows, in words, at the room's top-left.
void addS3Title(const S3Build& b) {
    const float font = kS3NotePx * b.f.textScale;
    const bool turned = !(b.s.s3View.rotation == Rotation4<double>{});
    float topY = b.lay.s3.y0 + s3NoteMargin(b) + 0.6f * font;
    addS3Note(b,
              turned ? "S\xC2\xB3, stereographic, turned in 4D (R resets)"
                     : "S\xC2\xB3, stereographic",
              font, topY, b.pal.text, true);
}

bool isShown(const S3Build& b, Method m) {
    return std::find(b.shown.begin(), b.shown.end(), m) != b.shown.end();
}

// Form 5's largest distance from the great circle of p and q: the S^3 angle, rad, from a point
// to its nearest on the circle (asin of its distance from the circle's plane).
double form5Departure(const S3Build& b) {
    double off = 0.0;
    for (const Quatd& x : pathOf(b.s, Method::Form5, b.f.height).xs) {
        const double a = dot4(x, b.home.axes[0]), c = dot4(x, b.home.axes[1]);
        off = std::max(off, std::sqrt(std::max(0.0, 1.0 - a * a - c * c)));
    }
    return std::asin(std::min(1.0, off));
}

// At the room's foot: the keys off view; for two keys how far raw LERP leaves S^3, and form 5
// the keys' great circle.
void addS3FootNotes(const S3Build& b) {
    const SceneState& s = b.s;
    const float font = kS3NotePx * b.f.textScale;
    float footY = b.lay.s3.y1 - s3NoteMargin(b) - 0.6f * font;
    if (!b.offView.empty()) {
        std::string names;
        for (size_t i = 0; i < b.offView.size() && i < 4; ++i) names += (i ? ", " : "") + b.offView[i];
        if (b.offView.size() > 4) names += ", ...";
        addS3Note(b, std::string(b.offView.size() == 1 ? "key " : "keys ") + names +
                         " off view (the wheel zooms out, a drag turns S\xC2\xB3)",
                  0.9f * font, footY, b.pal.dimText, false);
    }
    if (!s.isTwoKey()) return;
    char buf[128];
    if (isShown(b, Method::Lerp)) {
        const double mid = norm4(interpolate(Method::Lerp, s.p(), s.q(), 0.5, s.interpOptions()));
        std::snprintf(buf, sizeof buf, "raw LERP leaves S\xC2\xB3: |q(0.5)| = %.2f (a chord)", mid);
        addS3Note(b, buf, 0.9f * font, footY, curveColor(s, Method::Lerp), false);
    }
    if (isShown(b, Method::Form5)) {
        if (const double off = form5Departure(b); off > 1e-6) {
            std::snprintf(buf, sizeof buf, "form 5 leaves the great circle by up to %.3f rad of S\xC2\xB3 angle", off);
            addS3Note(b, buf, 0.9f * font, footY, curveColor(s, Method::Form5), false);
        }
    }
}

} // namespace

void addS3View(FrameData& f, const SceneState& s, const FrameLayout& lay) {
    if (!placeS3View(f.s3, s, lay)) return;
    S3Build b = startS3Build(f, s, lay);
    addS3Reference(b);
    const std::vector<Marker> current = addS3Paths(b);
    addS3Basis(b);
    addS3Antipodes(b);
    addS3Keys(b);
    addS3Labels(b);
    f.s3.markers.insert(f.s3.markers.end(), current.begin(), current.end()); // on top of the ticks
    addS3Title(b);
    addS3FootNotes(b);
}

} // namespace slerpviz::frame_detail
