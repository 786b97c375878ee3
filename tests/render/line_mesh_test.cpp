// Lines built on the CPU (src/render/line_mesh): width, caps, the far-side fade, segments behind
// the eye, and the coverage rule, both as computed here and as the shader draws it.
#include "gl_env.hpp"

#include "output/png.hpp"
#include "render/line_mesh.hpp"

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>
#include <libdeflate.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>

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

// The --frames path reads GL's rows as they are (bottomUp) and lets the encoder flip them and
// drop alpha: its PNG has the same pixels as the flipped readback's, and is RGB.
// The default lesson without panels at h, no MSAA, read back both ways.
struct TwoReadbacks {
    FrameData f;
    Image top, raw; // readback() (top-down) and readRawInto() (GL's rows)
};
TwoReadbacks drawDefaultLesson(int width, int height, double h) {
    SceneState s;
    s.showUi = false;
    s.h = h;
    TwoReadbacks r{buildFrame(s, width, height), {}, {}};
    OffscreenTarget target(width, height, 0);
    target.bind();
    sharedRenderer()->draw(r.f);
    r.top = target.readback();
    target.readRawInto(r.raw);
    return r;
}

TEST(RawReadback, EncodesToTheSamePixelsAsTheFlippedReadback) {
    SLERPVIZ_REQUIRE_GL();
    const auto [f, top, raw] = drawDefaultLesson(160, 90, SceneState{}.h);
    ASSERT_TRUE(raw.bottomUp);
    ASSERT_EQ(raw.rgba.size(), top.rgba.size());
    const size_t row = size_t(f.width) * 4;
    for (int yy = 0; yy < f.height; ++yy)
        for (size_t x = 0; x < row; x += 4)
            for (size_t c = 0; c < 3; ++c)
                ASSERT_EQ(raw.rgba[size_t(f.height - 1 - yy) * row + x + c], top.rgba[size_t(yy) * row + x + c]);
    const std::filesystem::path dir = std::filesystem::temp_directory_path();
    const std::string a = (dir / "slerpviz-raw-test-a.png").string(), b = (dir / "slerpviz-raw-test-b.png").string();
    ASSERT_EQ(writePngAtomic(a, raw), "");
    ASSERT_EQ(writePngAtomic(b, top), "");
    PngEncoder enc;
    const std::vector<std::uint8_t>& bytes = enc.encode(raw);
    ASSERT_GT(bytes.size(), 26u);
    EXPECT_EQ(bytes[25], 2); // IHDR colour type: RGB
    Image da, db;
    ASSERT_TRUE(loadPng(a, da));
    ASSERT_TRUE(loadPng(b, db));
    EXPECT_EQ(da.rgba, db.rgba);
    std::filesystem::remove(a);
    std::filesystem::remove(b);
}

// What a sequence writes: a 1920x1080 frame of the default lesson, PNG-encoded with the
// row-copy deflater, decodes to the frame, and is within 1.35x of what a general compressor at
// its fastest level makes of the same rows (measured: 1.2x; a broken row-above copy: ~2x).
TEST(RawReadback, AFullHdFrameDeflatesNearAGeneralCompressor) {
    SLERPVIZ_REQUIRE_GL();
    const auto [f, top, raw] = drawDefaultLesson(1920, 1080, 0.4);
    PngEncoder enc;
    const std::vector<std::uint8_t> png = enc.encode(raw);
    const std::filesystem::path file = std::filesystem::temp_directory_path() / "slerpviz-deflate-test.png";
    ASSERT_EQ(writeFileAtomic(file.string(), png), "");
    Image back;
    ASSERT_TRUE(loadPng(file.string(), back));
    std::filesystem::remove(file);
    ASSERT_EQ(back.rgba.size(), top.rgba.size());
    EXPECT_TRUE(back.rgba == top.rgba);

    const size_t row = size_t(f.width) * 3 + 1;
    std::vector<std::uint8_t> rows(row * size_t(f.height));
    for (size_t y = 0; y < size_t(f.height); ++y)
        for (size_t x = 0; x < size_t(f.width); ++x)
            std::memcpy(&rows[row * y + 1 + 3 * x], &top.rgba[(y * size_t(f.width) + x) * 4], 3);
    libdeflate_compressor* c = libdeflate_alloc_compressor(1);
    std::vector<std::uint8_t> general(libdeflate_zlib_compress_bound(c, rows.size()));
    const size_t generalSize = libdeflate_zlib_compress(c, rows.data(), rows.size(), general.data(), general.size());
    libdeflate_free_compressor(c);
    const size_t idat = png.size() - 8 - 25 - 12 - 12; // signature, IHDR, IDAT's frame, IEND
    EXPECT_LT(double(idat), 1.35 * double(generalSize)) << idat << " vs " << generalSize;
    std::printf("1920x1080 frame: deflated to %zu bytes, libdeflate level 1: %zu (%.2fx)\n", idat, generalSize,
                double(idat) / double(generalSize));
}

} // namespace
} // namespace slerpviz::test
