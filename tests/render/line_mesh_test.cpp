// Lines built on the CPU (src/render/line_mesh): width, caps, the far-side fade, segments behind
// the eye, and the coverage rule, both as computed here and as the shader draws it.
#include "gl_env.hpp"

#include "render/line_mesh.hpp"

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace slerpviz::test {
namespace {

constexpr float kW = 200.0f, kH = 100.0f;

// Pixel coordinates (origin top-left) of a vertex built through orthoPx().
glm::vec2 toPx(const FlatVertex& v) {
    const glm::vec2 ndc = glm::vec2(v.clip) / v.clip.w;
    return {(ndc.x + 1.0f) * 0.5f * kW, (1.0f - ndc.y) * 0.5f * kH};
}
glm::mat4 orthoPx() { return glm::ortho(0.0f, kW, kH, 0.0f, -1.0f, 1.0f); }

TEST(LineMesh, ASegmentIsAQuadOfItsWidthPlusTheFringe) {
    Polyline l{{{50, 40, 0}, {150, 40, 0}}, {1, 1, 1, 0.5f}, 4.0f, 1.0f}; // translucent: no caps
    std::vector<FlatVertex> v;
    appendLine(v, l, orthoPx(), glm::vec3(0.0f), {kW, kH});
    ASSERT_EQ(v.size(), 6u);
    float xMin = 1e9f, xMax = -1e9f, yMin = 1e9f, yMax = -1e9f;
    for (const FlatVertex& x : v) {
        const glm::vec2 p = toPx(x);
        xMin = std::min(xMin, p.x), xMax = std::max(xMax, p.x), yMin = std::min(yMin, p.y), yMax = std::max(yMax, p.y);
        EXPECT_FLOAT_EQ(x.edge.y, 2.0f);                                  // half the width
        EXPECT_FLOAT_EQ(std::fabs(x.edge.x), 2.0f + kLineFringePx);       // the quad's edge
        EXPECT_NEAR(std::fabs(p.y - 40.0f), 2.0f + kLineFringePx, 1e-3f); // ...in pixels
        EXPECT_FLOAT_EQ(x.color.a, 0.5f);
    }
    EXPECT_NEAR(xMin, 50.0f, 1e-3f);
    EXPECT_NEAR(xMax, 150.0f, 1e-3f);
    EXPECT_NEAR(yMax - yMin, 4.0f + 2.0f * kLineFringePx, 1e-3f);
}

TEST(LineMesh, OpaqueLinesGetSquareCapsTranslucentOnesNone) {
    for (float alpha : {1.0f, 0.6f}) {
        Polyline l{{{50, 40, 0}, {150, 40, 0}}, {1, 0, 0, alpha}, 6.0f, 1.0f};
        std::vector<FlatVertex> v;
        appendLine(v, l, orthoPx(), glm::vec3(0.0f), {kW, kH});
        float xMin = 1e9f, xMax = -1e9f;
        for (const FlatVertex& x : v) xMin = std::min(xMin, toPx(x).x), xMax = std::max(xMax, toPx(x).x);
        const float cap = alpha == 1.0f ? 3.0f : 0.0f;
        EXPECT_NEAR(xMin, 50.0f - cap, 1e-3f) << alpha;
        EXPECT_NEAR(xMax, 150.0f + cap, 1e-3f) << alpha;
    }
}

TEST(LineMesh, FarSideOfTheSphereFadesAndSegmentsBehindTheEyeAreLeftOut) {
    const glm::vec3 eye(0, 0, 5);
    const glm::mat4 mvp = glm::perspective(glm::radians(40.0f), kW / kH, 0.1f, 20.0f) *
                          glm::lookAt(eye, glm::vec3(0.0f), glm::vec3(0, 1, 0));
    // From the near pole (0, 0, 1) to the far one (0, 0, -1) through (1, 0, 0).
    Polyline l{{{0, 0, 1}, {1, 0, 0.0f}, {0, 0, -1}}, {0, 1, 0, 1}, 2.0f, 0.25f};
    std::vector<FlatVertex> v;
    appendLine(v, l, mvp, eye, {kW, kH});
    ASSERT_EQ(v.size(), 12u);
    EXPECT_FLOAT_EQ(v[0].color.a, 1.0f);   // near pole: faces the eye
    EXPECT_FLOAT_EQ(v[11].color.a, 0.25f); // far pole: behind the sphere
    // A point behind the eye (w <= 0) drops both segments that touch it, keeps the other.
    Polyline behind{{{0, 0, 1}, {0, 0, 6}, {1, 0, 0}, {0, 1, 0}}, {0, 1, 0, 1}, 2.0f, 1.0f};
    v.clear();
    appendLine(v, behind, mvp, eye, {kW, kH});
    EXPECT_EQ(v.size(), 6u);
}

TEST(LineMesh, CoverageRule) {
    EXPECT_FLOAT_EQ(lineCoverage({0.0f, 0.0f}), 1.0f);  // a fill
    EXPECT_FLOAT_EQ(lineCoverage({9.0f, 0.0f}), 1.0f);
    EXPECT_FLOAT_EQ(lineCoverage({0.0f, 2.0f}), 1.0f);  // the middle of a 4 px line
    EXPECT_FLOAT_EQ(lineCoverage({2.0f, 2.0f}), 0.5f);  // its edge: half covered
    EXPECT_FLOAT_EQ(lineCoverage({-2.5f, 2.0f}), 0.0f); // half a pixel outside it
    EXPECT_FLOAT_EQ(lineCoverage({0.0f, 0.25f}), 0.75f); // thinner than a pixel: partial
}

// The shader draws what lineCoverage() says: a white horizontal line, 3 px wide, centred a
// quarter pixel off a row centre, over black, no multisampling; each row's grey level is the
// coverage at that row's distance from the centre line.
TEST(LineMesh, ShaderCoverageMatchesTheRule) {
    SLERPVIZ_REQUIRE_GL();
    FrameData f = buildFrame(SceneState{}, int(kW), int(kH));
    f.showObject = f.showSphere = false;
    f.lines3d.clear();
    f.markers3d.clear();
    f.ghosts.clear();
    f.overlay = {};
    f.background = {0, 0, 0, 1};
    const float y = 50.25f;
    f.overlay.lines.push_back({{{20, y, 0}, {180, y, 0}}, {1, 1, 1, 1}, 3.0f, 1.0f});
    OffscreenTarget target(f.width, f.height, 0);
    target.bind();
    sharedRenderer()->draw(f);
    const Image img = target.readback();
    for (int row = 45; row <= 56; ++row) {
        const float want = 255.0f * lineCoverage({float(row) + 0.5f - y, 1.5f});
        EXPECT_NEAR(float(pixel(img, 100, row).r), want, 3.0f) << "row " << row;
    }
}

} // namespace
} // namespace slerpviz::test
