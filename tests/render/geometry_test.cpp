// Geometry of the rendered image, independent of goldens: the core's tick positions projected with
// the renderer's camera must carry the method's colour, NLERP and SLERP ticks part where they
// should and meet where they should, and h = 0 shows the object at p.
#include "gl_env.hpp"

#include "render/layout.hpp"
#include "render/palette.hpp"
#include "scene/deck.hpp"

#include <glm/geometric.hpp>

#include <cmath>

namespace slerpviz::test {
namespace {

constexpr int kW = 1280, kH = 720; // ticks are 6 px wide here, the trace line 2.6 px

SceneState twoKeyScene(Method m) {
    SceneState s;
    s.sequence.keys[0].q = fromAxisAngleDeg({0, 0, 1}, 0.0);
    s.sequence.keys[1].q = fromAxisAngleDeg({0.3, 0.2, 1.0}, 170.0);
    s.methods = {m};
    s.showUi = false;
    s.h = 0.0;
    return s;
}

// A point 2.2 px beside tick i, across the trace: inside the 7.5 px tick disc but outside the
// 2.6 px line, so only the tick itself can colour it.
// The trace's path runs over h in [h0, h1] (hRange: [-0.5, 1.5] when extrapolating) in
// kTraceSteps steps; the direction across it is taken at the tick's h.
glm::vec2 besideTick(const FrameData& f, const MethodTrace& t, size_t i, double h0 = 0.0, double h1 = 1.0) {
    const glm::vec3 c = projectToPixel(f.camera, t.ticks[i] * kTickLift);
    const double along = (t.tickH[i] - h0) / (h1 - h0);
    const size_t k = std::min<size_t>(size_t(std::lround(along * kTraceSteps)), t.path.size() - 2);
    const glm::vec3 a = projectToPixel(f.camera, t.path[k]), b = projectToPixel(f.camera, t.path[k + 1]);
    glm::vec2 d = glm::normalize(glm::vec2(b - a));
    return glm::vec2(c) + 2.2f * f.pxScale * glm::vec2(-d.y, d.x);
}

// Well on the near side (not faded, not at the limb where the disc is foreshortened).
bool facesCamera(const FrameData& f, const glm::vec3& p) { return glm::dot(p, f.camera.eye) > 1.5f; }

// The traces and ticks alone: the object and its axes would hide some ticks, the graph none.
FrameData tracesOnly(FrameData f) {
    f.showObject = false;
    f.ghosts.clear();
    f.overlay = {};
    return f;
}

// A step's caption at its longest (two lines of kMaxCaptionLineChars characters) is never drawn
// below kMinCaptionPx (times the text scale): where it does not fit the band's width there, its
// lines wrap at blanks, and every word is still drawn (it shrank to 3 px at a 5 MB caption, and
// to 8 px for these at 4:3 and UI scale 2).
TEST(RenderGeometry, ALongCaptionWrapsAtTheLeastLegibleSizeAndLosesNoWord) {
    std::string line; // kMaxCaptionLineChars characters: words of 9 letters, then a blank
    for (size_t i = 0; line.size() + 10 < kMaxCaptionLineChars; ++i)
        line += "word" + std::to_string(10000 + i) + " ";
    line += std::string(kMaxCaptionLineChars - line.size(), 'x');
    struct Size {
        int w, h;
        double uiScale;
    };
    for (const Size z :
         {Size{1280, 720, 1.0}, Size{960, 720, 2.0}, Size{720, 1280, 1.5}, Size{1920, 1080, 4.0}}) {
        SceneState s;
        s.uiScale = z.uiScale;
        s.slide = {"A step", "1 / 1", line + "\n" + line, false};
        const FrameLayout lay = frameLayout(s, z.w, z.h);
        SCOPED_TRACE(std::to_string(z.w) + "x" + std::to_string(z.h) + " scale " +
                     std::to_string(z.uiScale));
        EXPECT_GE(lay.slideCaptionPx, kMinCaptionPx * lay.textScale - 1e-3f);
        std::string drawn;
        for (const std::string& l : lay.slideCaption) {
            EXPECT_LE(estimatedTextWidthPx(l, lay.slideCaptionPx), float(z.w)) << l;
            drawn += (drawn.empty() ? "" : " ") + l;
        }
        EXPECT_EQ(drawn, line + " " + line); // every word, in order
        EXPECT_LE(lay.slide.y1, 0.45f * float(z.h));
    }
}

TEST(RenderGeometry, TicksCarryTheMethodColour) {
    SLERPVIZ_REQUIRE_GL();
    // Also with extrapolation on (the trace runs over h in [-0.5, 1.5]): the ticks stay at equal
    // h over [0, 1], where the core puts the traced axis (x: traceAxis's default) at that h.
    for (const bool extrapolate : {false, true})
    for (Method m : {Method::Slerp, Method::Nlerp}) {
        SceneState s = twoKeyScene(m);
        s.extrapolate = extrapolate;
        const FrameData f = tracesOnly(buildFrame(s, kW, kH));
        const Image img = drawFrame(f);
        const MethodTrace& t = f.traces.at(0);
        ASSERT_EQ(t.ticks.size(), size_t(s.ticks) + 1);
        for (size_t i = 0; i < t.ticks.size(); ++i) {
            const double h = double(i) / double(s.ticks);
            EXPECT_NEAR(t.tickH[i], h, 1e-15) << "tick " << i << (extrapolate ? " extrapolating" : "");
            const Vec3d want = rotateVector(interpolate(m, s.p(), s.q(), h), {1, 0, 0});
            // float geometry: 1e-6 is a few ulps of a unit vector's components.
            EXPECT_LT(glm::length(glm::dvec3(t.ticks[i]) - want), 1e-6) << "tick " << i;
        }
        if (extrapolate) { // the trace itself does run past the keys
            const Vec3d before = rotateVector(interpolate(m, s.p(), s.q(), -0.5), {1, 0, 0});
            EXPECT_LT(glm::length(glm::dvec3(t.path.front()) - before), 1e-6);
        }
        int checked = 0;
        for (size_t i = 1; i + 1 < t.ticks.size(); ++i) {
            if (!facesCamera(f, t.ticks[i])) continue; // far side: faded on purpose
            double h0 = 0, h1 = 1;
            hRange(s, h0, h1);
            const glm::vec2 p = besideTick(f, t, i, h0, h1);
            // 60/255: the glass sphere and the rim tint the disc a little (measured <= 35).
            EXPECT_LE(colorDistance(pixel(img, int(std::lround(p.x - 0.5f)), int(std::lround(p.y - 0.5f))), methodColor(m, Theme::Dark)), 60)
                << methodName(m) << " tick " << i << " at " << p.x << "," << p.y;
            ++checked;
        }
        EXPECT_GE(checked, 8) << "too few ticks on the visible side to mean anything";
    }
}

TEST(RenderGeometry, NlerpAndSlerpTicksPartInsideAndMeetAtEndsAndMiddle) {
    SLERPVIZ_REQUIRE_GL();
    const FrameData fs = tracesOnly(buildFrame(twoKeyScene(Method::Slerp), kW, kH));
    const FrameData fn = tracesOnly(buildFrame(twoKeyScene(Method::Nlerp), kW, kH));
    const MethodTrace &ts = fs.traces.at(0), &tn = fn.traces.at(0);
    const Image is = drawFrame(fs), in = drawFrame(fn);
    const size_t mid = ts.ticks.size() / 2; // h = 0.5 with 20 ticks
    for (size_t i = 0; i < ts.ticks.size(); ++i) {
        const glm::vec3 a = projectToPixel(fs.camera, ts.ticks[i]), b = projectToPixel(fn.camera, tn.ticks[i]);
        const float apart = glm::length(glm::vec2(a - b));
        if (i == 0 || i == mid || i + 1 == ts.ticks.size()) {
            EXPECT_LT(apart, 0.5f) << "tick " << i << " (h = " << ts.tickH[i] << ") must coincide";
        } else if (i == 5 || i == 15) {
            EXPECT_GT(apart, 6.0f) << "tick " << i << ": NLERP runs ahead/behind SLERP";
        }
    }
    // In the pixels: beside SLERP's tick 5 the SLERP image has its tick and the NLERP image none;
    // beside the middle tick both images have theirs.
    for (size_t i : {size_t(5), mid}) {
        if (!facesCamera(fs, ts.ticks[i])) continue;
        const glm::vec2 p = besideTick(fs, ts, i);
        EXPECT_LE(colorDistance(pixel(is, int(std::lround(p.x - 0.5f)), int(std::lround(p.y - 0.5f))), methodColor(Method::Slerp, Theme::Dark)), 60) << "tick " << i;
        const int dn = colorDistance(pixel(in, int(std::lround(p.x - 0.5f)), int(std::lround(p.y - 0.5f))), methodColor(Method::Nlerp, Theme::Dark));
        if (i == mid) EXPECT_LE(dn, 60) << "middle tick shared by NLERP";
        else EXPECT_GT(dn, 90) << "NLERP has no tick at SLERP's tick 5";
    }
}

// Only the object and its axes: no traces, ghosts, sphere, graph (those depend on q by design).
FrameData objectOnly(FrameData f) {
    f.ghosts.clear();
    f.lines3d.clear();
    f.markers3d.clear();
    f.sphereGrid.clear();
    f.showSphere = false;
    f.overlay = {};
    return f;
}

TEST(RenderGeometry, AtHZeroTheObjectIsAtP) {
    SLERPVIZ_REQUIRE_GL();
    SceneState a = twoKeyScene(Method::Slerp);
    SceneState b = a;
    b.sequence.keys[1].q = fromAxisAngleDeg({1, 0, 0}, 120.0);
    const Image ia = drawFrame(objectOnly(buildFrame(a, 640, 360)));
    const Image ib = drawFrame(objectOnly(buildFrame(b, 640, 360)));
    EXPECT_EQ(compareImages(ia, ib).maxChannel, 0) << "h = 0 must not depend on q";
    SceneState c = a;
    c.h = 0.5;
    const Image ic = drawFrame(objectOnly(buildFrame(c, 640, 360)));
    EXPECT_GT(compareImages(ia, ic).maxChannel, 100) << "the object must move with h";

    // A known face: the top of the left wing (orange) seen from above at p = identity.
    const ModelLoad m = loadObjModel(defaultModelPath());
    ASSERT_TRUE(m.ok) << m.error;
    const glm::vec3 orange{1.00f, 0.55f, 0.10f};
    const FrameData f = buildFrame(a, 640, 360);
    int hits = 0;
    for (size_t i = 0; i + 2 < m.mesh.vertices.size(); i += 3) {
        const MeshVertex& v = m.mesh.vertices[i];
        if (glm::length(v.color - orange) > 0.02f || v.normal.z < 0.9f) continue;
        const glm::vec3 centroid = (v.pos + m.mesh.vertices[i + 1].pos + m.mesh.vertices[i + 2].pos) / 3.0f;
        const glm::vec3 px = projectToPixel(f.camera, f.object.orientation * centroid);
        const RGB col = pixel(ia, int(px.x), int(px.y));
        EXPECT_GT(col.r, 150) << "left wing top at " << px.x << "," << px.y;
        EXPECT_GT(col.r, col.g + 40);
        EXPECT_GT(col.g, col.b + 30);
        ++hits;
    }
    EXPECT_GE(hits, 2);

    // Which method turns the object: the first one listed. At h = 0.5 Euler LERP and SLERP put it
    // in different places (the keys here differ by 170 deg about a tilted axis); with both shown
    // the object is where Euler LERP has it, in the frame and in the pixels.
    SceneState euler = a, slerp = a, both = a;
    euler.h = slerp.h = both.h = 0.5;
    euler.methods = {Method::EulerLerp};
    both.methods = {Method::EulerLerp, Method::Slerp};
    const Quatd wantEuler = interpolate(Method::EulerLerp, a.p(), a.q(), 0.5);
    const Quatd wantSlerp = interpolate(Method::Slerp, a.p(), a.q(), 0.5);
    ASSERT_GT(rotationAngleBetween(wantEuler, wantSlerp), 0.3) << "the two methods must part here";
    const FrameData fb = buildFrame(both, 640, 360);
    const glm::quat ob = fb.object.orientation;
    EXPECT_LT(rotationAngleBetween(Quatd(ob.w, ob.x, ob.y, ob.z), wantEuler), 1e-6);
    const Image iBoth = drawFrame(objectOnly(fb));
    EXPECT_EQ(compareImages(iBoth, drawFrame(objectOnly(buildFrame(euler, 640, 360)))).maxChannel, 0);
    EXPECT_GT(compareImages(iBoth, drawFrame(objectOnly(buildFrame(slerp, 640, 360)))).maxChannel, 100);
}

} // namespace
} // namespace slerpviz::test

namespace slerpviz {
namespace {

// q vs -q: with p.q < 0 both arcs are drawn, the shown one and, thin, the other (SLERP with the
// other path option), and the graph names it; with p.q > 0 there is no second arc.
TEST(RenderGeometry, BothArcsOfQVersusMinusQ) {
    SceneState s;
    s.methods = {Method::Slerp};
    s.sequence.keys = {{0.0, Quatd(1, 0, 0, 0)}, {1.0, fromAxisAngleDeg({0, 0, 1}, 300.0)}};
    s.traceAxis = {1, 0, 0};
    for (Path path : {Path::Shortest, Path::AsGiven}) {
        s.path = path;
        const FrameData f = buildFrame(s, 640, 360);
        SceneState other = s;
        other.path = path == Path::Shortest ? Path::AsGiven : Path::Shortest;
        // The midpoint of the other arc: the x axis turned by SLERP the other way at h = 1/2.
        const Vec3d mid = rotateVector(orientationAt(other, Method::Slerp, 0.5), {1, 0, 0});
        bool found = false;
        for (const Polyline& l : f.lines3d)
            if (l.color.a < 0.5f && l.points.size() > 100)
                found |= glm::length(l.points[l.points.size() / 2] - glm::vec3(mid)) < 1e-3f;
        EXPECT_TRUE(found) << "no faint trace along the other arc";
        const char* name = path == Path::Shortest ? "SLERP, long way (q)" : "SLERP, short way (-q)";
        bool labelled = false;
        for (const TextItem& t : f.overlay.texts) labelled |= t.text == name;
        EXPECT_TRUE(labelled) << name;
    }
    s.sequence.keys.back().q = fromAxisAngleDeg({0, 0, 1}, 60.0); // p.q > 0: one arc only
    for (const Polyline& l : buildFrame(s, 640, 360).lines3d) EXPECT_GE(l.color.a, 0.5f);
}

// The progress graph: SLERP's share of the whole angle is h itself (the plot's diagonal), NLERP's
// an S-curve below it before h = 1/2 and above after; the title says what is plotted.
TEST(RenderGeometry, ProgressGraphIsTheDiagonalForSlerpAndAnSCurveForNlerp) {
    SceneState s;
    s.methods = {Method::Slerp, Method::Nlerp};
    s.sequence.keys = {{0.0, Quatd(1, 0, 0, 0)}, {1.0, fromAxisAngleDeg({0, 0, 1}, 160.0)}};
    s.graphMode = GraphMode::Progress;
    s.showUi = false;
    const FrameData f = buildFrame(s, 1280, 720);
    const RectPx& p = f.graph.plot;
    EXPECT_DOUBLE_EQ(f.graph.yMax, 1.0);
    // Plot coordinates of a pixel: x in h, y as the share (0 at the bottom).
    auto share = [&](const glm::vec3& px) { return glm::vec2((px.x - p.x0) / p.width(), (p.y1 - px.y) / p.height()); };
    const glm::vec4 slerpColor = methodColor(Method::Slerp, Theme::Dark), nlerpColor = methodColor(Method::Nlerp, Theme::Dark);
    int slerpPoints = 0, nlerpBelow = 0, nlerpAbove = 0;
    for (const Polyline& l : f.overlay.lines) {
        if (l.points.size() < 100) continue; // the curves have kGraphSteps + 1 points
        for (const glm::vec3& pt : l.points) {
            const glm::vec2 v = share(pt);
            if (l.color == slerpColor) {
                EXPECT_NEAR(v.y, v.x, 2e-3) << "SLERP off the diagonal at h = " << v.x;
                ++slerpPoints;
            } else if (l.color == nlerpColor && v.x > 0.05f && v.x < 0.45f) {
                nlerpBelow += v.y < v.x - 1e-3f;
            } else if (l.color == nlerpColor && v.x > 0.55f && v.x < 0.95f) {
                nlerpAbove += v.y > v.x + 1e-3f;
            }
        }
    }
    EXPECT_GT(slerpPoints, 100);
    EXPECT_GT(nlerpBelow, 50);
    EXPECT_GT(nlerpAbove, 50);
    bool titled = false;
    for (const TextItem& t : f.overlay.texts) titled |= t.text.find("progress") != std::string::npos;
    EXPECT_TRUE(titled);
    // Both: omega on the left (the frame's graph), the progress beside it, each titled.
    s.graphMode = GraphMode::Both;
    const FrameData b = buildFrame(s, 1280, 720);
    const FrameLayout lay = frameLayout(s, 1280, 720);
    EXPECT_LT(b.graph.panel.x1, lay.graph.x0 + 0.6f * lay.graph.width());
    int omegaTitle = 0, progressTitle = 0;
    for (const TextItem& t : b.overlay.texts) {
        omegaTitle += t.text.rfind("angular speed", 0) == 0;
        progressTitle += t.text.rfind("progress", 0) == 0 && t.pos.x > b.graph.panel.x1;
    }
    EXPECT_EQ(omegaTitle, 1);
    EXPECT_EQ(progressTitle, 1);
}

// The strip: N copies a method at equal h, each turned by its own method there, drawn inside the
// strip's band and off the sphere; side by side (strip 1) one per method at h. The arcball and
// the drawn sphere move together (both take sceneCamera).
TEST(RenderGeometry, StripCopiesAreEachMethodAtEqualH) {
    SceneState s;
    s.methods = {Method::Slerp, Method::Nlerp};
    s.sequence.keys = {{0.0, Quatd(1, 0, 0, 0)}, {1.0, fromAxisAngleDeg({0.3, 0.2, 1.0}, 170.0)}};
    for (bool ui : {false, true})
        for (int strip : {1, 5}) {
            s.showUi = ui;
            s.strip = strip;
            const FrameData f = buildFrame(s, 1280, 720);
            const FrameLayout lay = frameLayout(s, 1280, 720);
            ASSERT_GT(lay.strip.width(), 10.0f);
            std::vector<ModelInstance> copies;
            for (const ModelInstance& g : f.ghosts)
                if (g.alpha == 1.0f) copies.push_back(g);
            ASSERT_EQ(copies.size(), strip == 1 ? 2u : 10u);
            const glm::vec3 c = projectToPixel(f.camera, glm::vec3(0.0f));
            const float sphereR = std::abs(projectToPixel(f.camera, glm::vec3(f.camera.view[0][0], f.camera.view[1][0], f.camera.view[2][0])).x - c.x);
            for (size_t i = 0; i < copies.size(); ++i) {
                const Method m = s.methods[strip == 1 ? i : i / 5];
                const double h = strip == 1 ? s.h : double(i % 5) / 4.0;
                const Quatd want = safeNormalize(orientationAt(s, m, h)).value_or(Quatd(1, 0, 0, 0));
                const glm::quat& got = copies[i].orientation;
                EXPECT_LT(rotationAngleBetween(Quatd(got.w, got.x, got.y, got.z), want), 1e-6) << i;
                const glm::vec3 px = projectToPixel(f.camera, copies[i].position);
                EXPECT_GE(px.x, lay.strip.x0);
                EXPECT_LE(px.x, lay.strip.x1);
                EXPECT_GE(px.y, lay.strip.y0);
                EXPECT_LE(px.y, lay.strip.y1);
                EXPECT_GT(glm::length(glm::vec2(px) - glm::vec2(c)), sphereR) << "a copy on the sphere";
            }
        }
}

// Issue 12: the graph's text follows the UI scale in the pixels drawn, not only in the sizes asked
// for: the x axis's title "h" is twice as tall at UI scale 2 as at scale 1 (same 1280x720 image).
TEST(RenderGeometry, GraphGlyphsAtScaleTwoAreTwiceAsTall) {
    SLERPVIZ_REQUIRE_GL();
    auto glyphHeight = [](double uiScale) {
        SceneState s;
        s.showUi = false;
        s.uiScale = uiScale;
        const FrameData f = buildFrame(s, 1280, 720);
        const Image img = test::drawFrame(f);
        const TextItem* title = nullptr;
        for (const TextItem& t : f.overlay.texts)
            if (t.text == "h" && t.pos.x > f.graph.plot.x0 && t.pos.y > f.graph.plot.y1) title = &t;
        if (!title) return -1;
        // Rows around the title's middle that hold pixels of the text's colour.
        int top = 1 << 30, bottom = -1;
        // (The box holds the one glyph and nothing else: the tick labels are dimmer and above it.)
        const int x0 = int(title->pos.x - 0.5f * title->sizePx), x1 = int(title->pos.x + 0.5f * title->sizePx);
        const int y0 = int(title->pos.y - 0.7f * title->sizePx), y1 = int(title->pos.y + 0.7f * title->sizePx);
        for (int y = std::max(y0, 0); y <= std::min(y1, 719); ++y)
            for (int x = std::max(x0, 0); x <= std::min(x1, 1279); ++x)
                if (test::colorDistance(test::pixel(img, x, y), title->color) < 40) {
                    top = std::min(top, y);
                    bottom = std::max(bottom, y);
                }
        return bottom >= top ? bottom - top + 1 : 0;
    };
    const int one = glyphHeight(1.0), two = glyphHeight(2.0);
    ASSERT_GT(one, 5) << "no title glyph found at scale 1";
    // +-1 px of antialiasing on a glyph ~9 px tall.
    EXPECT_NEAR(double(two) / double(one), 2.0, 0.3) << one << " px at scale 1, " << two << " px at scale 2";
}

} // namespace
} // namespace slerpviz
