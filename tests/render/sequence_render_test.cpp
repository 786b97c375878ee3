// Sequences in the rendered image (assets/lessons/squad_sequence.json and its piecewise twin):
// a ghost at every key, the graph's key markers at the key times, and omega drawn as a step at
// each key for piecewise SLERP but continuous for SQUAD. Geometry from buildFrame() and the
// camera, colours from the pixels; no goldens.
#include "gl_env.hpp"

#include "render/palette.hpp"
#include "scene/scene_io.hpp"

#include <cmath>

namespace slerpviz::test {
namespace {

constexpr int kW = 1280, kH = 720;

SceneState lesson(SequenceMethod kind) {
    SceneLoad l = loadSceneFile(std::string(SLERPVIZ_SOURCE_DIR) + "/assets/lessons/squad_sequence.json");
    EXPECT_TRUE(l.ok) << l.error;
    l.state.showUi = false;
    l.state.sequenceKind = kind;
    return l.state;
}

// Pixels within r of (x, y) whose largest channel differs by more than 40 levels.
int changedAround(const Image& a, const Image& b, glm::vec2 c, int r) {
    int n = 0;
    for (int y = int(c.y) - r; y <= int(c.y) + r; ++y)
        for (int x = int(c.x) - r; x <= int(c.x) + r; ++x) {
            if (x < 0 || y < 0 || x >= a.width || y >= a.height) continue;
            const RGB p = pixel(a, x, y), q = pixel(b, x, y);
            n += std::max({std::abs(p.r - q.r), std::abs(p.g - q.g), std::abs(p.b - q.b)}) > 40;
        }
    return n;
}

float graphX(const GraphLayout& g, double t) {
    return float(g.plot.x0 + (t - g.xMin) / (g.xMax - g.xMin) * g.plot.width());
}
float graphY(const GraphLayout& g, double degPerSec) {
    return float(g.plot.y1 - degPerSec / g.yMax * g.plot.height());
}

TEST(RenderSequence, AGhostAtEveryKeyBesideItsAxisTip) {
    SLERPVIZ_REQUIRE_GL();
    const SceneState s = lesson(SequenceMethod::Squad);
    const FrameData f = buildFrame(s, kW, kH);
    ASSERT_EQ(f.ghosts.size(), s.sequence.keys.size());
    FrameData without = f;
    without.ghosts.clear();
    const Image with = drawFrame(f), none = drawFrame(without);
    const Vec3d axis = s.traceAxis;
    for (size_t i = 0; i < s.sequence.keys.size(); ++i) {
        // The key's trace-axis tip, out along its radius: the ghost's centre; keys 1 and 3 share a
        // tip here, so key 3's ghost sits beside key 1's, a ghost's width along the ring (within
        // 25 degrees of the tip, and apart from key 1's).
        const Vec3d tip = rotateVector(s.sequence.keys[i].q, axis);
        const ModelInstance& g = f.ghosts[i];
        const glm::vec3 dir = glm::normalize(g.position);
        const float along = glm::dot(dir, glm::vec3(float(tip.x), float(tip.y), float(tip.z)));
        if (i == 2) {
            EXPECT_GT(along, std::cos(glm::radians(25.0f))) << i;
            EXPECT_GT(glm::length(g.position - f.ghosts[0].position), 2.0f * kGhostScale * kModelRadius * 0.9f)
                << "key 3's ghost lies on key 1's";
        } else {
            EXPECT_NEAR(along, 1.0f, 1e-5f) << i;
        }
        EXPECT_NEAR(rotationAngleBetween(Quatd(g.orientation.w, g.orientation.x, g.orientation.y, g.orientation.z),
                                         s.sequence.keys[i].q), 0.0, 1e-6) << i;
        const glm::vec3 px = projectToPixel(f.camera, g.position);
        ASSERT_TRUE(px.x > 0 && px.x < kW && px.y > 0 && px.y < kH) << "ghost " << i + 1 << " off screen";
        EXPECT_GE(changedAround(with, none, glm::vec2(px), 6), 20) << "no ghost drawn at key " << i + 1;
    }
}

TEST(RenderSequence, GraphMarksEveryKeyTime) {
    SLERPVIZ_REQUIRE_GL();
    const SceneState s = lesson(SequenceMethod::Piecewise);
    const FrameData f = buildFrame(s, kW, kH);
    const GraphLayout& g = f.graph;
    ASSERT_TRUE(g.visible);
    ASSERT_EQ(g.keyMarkers.size(), 4u);
    for (size_t i = 0; i < 4; ++i) EXPECT_EQ(g.keyMarkers[i], s.sequence.keys[i].time);
    FrameData unmarked = f;
    // The markers are the only grey dashed lines of alpha 0.5: take them out and compare.
    std::erase_if(unmarked.overlay.lines, [](const Polyline& l) { return l.color.a == 0.50f; });
    const Image img = drawFrame(f), bare = drawFrame(unmarked);
    // Along the top fifth of the plot (above the curves), at each interior key's x.
    for (size_t i = 1; i + 1 < 4; ++i) {
        const float x = graphX(g, s.sequence.keys[i].time);
        int changed = 0;
        for (float y = g.plot.y0 + 4; y < g.plot.y0 + 0.2f * g.plot.height(); y += 1.0f)
            changed += changedAround(img, bare, {x, y}, 0);
        EXPECT_GE(changed, 10) << "no marker at key " << i + 1;
    }
}

TEST(RenderSequence, PiecewiseSlerpStepsAtTheKeysAndSquadDoesNot) {
    SLERPVIZ_REQUIRE_GL();
    // Piecewise SLERP: 90 deg/s in segment 1, 120 deg/s in segment 2 (angles 90 and 120 degrees,
    // 1 s each). The step at t = 1 is vertical: its middle (105 deg/s) is on the curve.
    const SceneState pw = lesson(SequenceMethod::Piecewise);
    const FrameData f = buildFrame(pw, kW, kH);
    const Image img = drawFrame(f);
    const glm::vec2 mid(graphX(f.graph, 1.0), graphY(f.graph, 105.0));
    int teal = 0;
    for (int dx = -1; dx <= 1; ++dx)
        teal += colorDistance(pixel(img, int(mid.x) + dx, int(mid.y)), methodColor(Method::Slerp, Theme::Dark)) < 70;
    EXPECT_GE(teal, 1) << "the jump of omega at key 2 is not drawn as a step";
    // SQUAD through the same keys: no step anywhere. The largest jump between neighbouring
    // samples of its curve stays under 3 % of the plot height (the piecewise step is 15 %).
    const SceneState sq = lesson(SequenceMethod::Squad);
    const FrameData fs = buildFrame(sq, kW, kH);
    auto largestStep = [](const FrameData& fr, const glm::vec4& c) {
        float most = 0.0f;
        for (const Polyline& l : fr.overlay.lines) {
            if (l.color != c || l.points.size() < 50) continue;
            for (size_t i = 1; i < l.points.size(); ++i)
                most = std::max(most, std::abs(l.points[i].y - l.points[i - 1].y));
        }
        return most;
    };
    const float pwStep = largestStep(f, methodColor(Method::Slerp, Theme::Dark));
    const float sqStep = largestStep(fs, squadColor(Theme::Dark));
    EXPECT_GT(pwStep, 0.12f * f.graph.plot.height());
    EXPECT_LT(sqStep, 0.03f * fs.graph.plot.height());
    EXPECT_GT(sqStep, 0.0f) << "no SQUAD curve found";
}

} // namespace
} // namespace slerpviz::test
