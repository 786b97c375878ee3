// Partial redraws for sequences: damagedRects() on its own (GL-free), and Renderer::drawOver()
// against whole draws, byte for byte, over the presets, a keyframe sequence, two sizes, with and
// without multisampling, through steps of h and random jumps.
#include "gl_env.hpp"

#include "render/damage.hpp"
#include "scene/presets.hpp"
#include "scene/scene_io.hpp"

#include <glm/common.hpp>
#include <glm/vector_relational.hpp>

#include <random>

namespace slerpviz::test {
namespace {

SceneState noPanels(SceneState s) {
    s.showUi = false;
    return s;
}

std::vector<SceneState> lessons() {
    std::vector<SceneState> out{noPanels(SceneState{})};
    for (int i = 0; i < kPresetCount; ++i) out.push_back(noPanels(presetScene(i)));
    SceneLoad seq = loadSceneFile(std::string(SLERPVIZ_SOURCE_DIR) + "/assets/lessons/squad_sequence.json");
    EXPECT_TRUE(seq.ok) << seq.error;
    out.push_back(noPanels(seq.state));
    return out;
}

// The h values a sequence runs through (time for keyframe sequences).
double hAt(const SceneState& s, double u) { return s.isTwoKey() ? u : s.tMin() + (s.tMax() - s.tMin()) * u; }

TEST(ModelHull, TheVerticesThemselvesOrTheirBox) {
    std::vector<glm::vec3> few = {{0, 0, 0}, {1, 2, 3}, {1, 2, 3}, {-1, 0.5f, 2}};
    const ModelHull h = hullOf(few);
    EXPECT_EQ(h.points.size(), 3u); // distinct points
    std::mt19937 rng(2);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    std::vector<glm::vec3> many;
    for (size_t i = 0; i < kMaxHullPoints + 1; ++i) many.emplace_back(u(rng), 2.0f * u(rng), 0.5f * u(rng));
    const ModelHull box = hullOf(many);
    ASSERT_EQ(box.points.size(), 8u); // the corners of their box
    glm::vec3 lo(1e9f), hi(-1e9f);
    for (const glm::vec3& p : box.points) lo = glm::min(lo, p), hi = glm::max(hi, p);
    for (const glm::vec3& p : many) EXPECT_TRUE(glm::all(glm::lessThanEqual(lo, p)) && glm::all(glm::lessThanEqual(p, hi)));
    EXPECT_GT(hi.y - lo.y, 3.5f);
    EXPECT_EQ(hullOf({}).points.size(), 8u); // nothing known: the ball's cube
}

TEST(DamagedRects, NoneForTheSameFrame) {
    const FrameData f = buildFrame(noPanels(SceneState{}), 640, 360);
    const auto r = damagedRects(f, f);
    ASSERT_TRUE(r.has_value());
    EXPECT_TRUE(r->empty());
}

TEST(DamagedRects, ChangesThatReachEverywhereRedrawTheWhole) {
    SceneState s = noPanels(SceneState{});
    const FrameData f = buildFrame(s, 640, 360);
    EXPECT_FALSE(damagedRects(f, buildFrame(s, 640, 480)).has_value()); // size
    SceneState turned = s;
    turned.camera.yawDeg += 5.0;
    EXPECT_FALSE(damagedRects(f, buildFrame(turned, 640, 360)).has_value()); // camera
    FrameData other = f;
    other.background.r += 0.1f;
    EXPECT_FALSE(damagedRects(f, other).has_value());
    other = f;
    other.sphereAlpha *= 2.0f;
    EXPECT_FALSE(damagedRects(f, other).has_value());
    other = f;
    other.showSphere = false;
    EXPECT_FALSE(damagedRects(f, other).has_value());
}

// One step of a 60-frame sequence of the default lesson at 1080p, the airplane's own hull: a few
// rectangles inside the image, a small part of it (measured: ~9 %).
TEST(DamagedRects, AStepOfHDamagesASmallPart) {
    SceneState s = noPanels(SceneState{});
    s.h = 0.30;
    const FrameData a = buildFrame(s, 1920, 1080);
    s.h = 0.30 + 1.0 / 59.0;
    const FrameData b = buildFrame(s, 1920, 1080);
    const ModelLoad model = loadObjModel(defaultModelPath());
    ASSERT_TRUE(model.ok) << model.error;
    std::vector<glm::vec3> positions;
    for (const MeshVertex& v : model.mesh.vertices) positions.push_back(v.pos);
    const auto r = damagedRects(a, b, hullOf(positions));
    ASSERT_TRUE(r.has_value());
    ASSERT_FALSE(r->empty());
    EXPECT_LE(r->size(), size_t(kMaxDamageRects));
    long long area = 0;
    for (const PixelRect& p : *r) {
        EXPECT_FALSE(p.empty());
        EXPECT_GE(p.x0, 0);
        EXPECT_GE(p.y0, 0);
        EXPECT_LE(p.x1, 1920);
        EXPECT_LE(p.y1, 1080);
        area += p.area();
    }
    EXPECT_LT(double(area), 0.2 * 1920 * 1080);
}

// The footprint of a model (from its hull points) holds every pixel of it: the object
// drawn alone, at random orientations, leaves the background everywhere outside.
TEST(DamagedRects, TheObjectStaysInsideItsFootprint) {
    SLERPVIZ_REQUIRE_GL();
    std::mt19937 rng(5);
    std::normal_distribution<float> n;
    SceneState s = noPanels(SceneState{});
    for (int trial = 0; trial < 8; ++trial) {
        FrameData f = buildFrame(s, 320, 240);
        f.showSphere = false;
        f.axes.clear();
        f.ghosts.clear();
        f.lines3d.clear();
        f.markers3d.clear();
        f.overlay = {};
        f.object.orientation = glm::normalize(glm::quat(n(rng), n(rng), n(rng), n(rng)));
        const Image img = drawFrame(f);
        const auto fp = footprint(f.object, f, sharedRenderer()->modelHull());
        ASSERT_TRUE(fp.has_value());
        const RGB bg = pixel(img, 0, 0);
        int outside = 0, inside = 0;
        for (int y = 0; y < img.height; ++y)
            for (int x = 0; x < img.width; ++x) {
                const RGB p = pixel(img, x, y);
                const bool drawn = p.r != bg.r || p.g != bg.g || p.b != bg.b;
                const bool in = x >= fp->x0 && x < fp->x1 && y >= fp->y0 && y < fp->y1;
                outside += drawn && !in;
                inside += drawn && in;
            }
        EXPECT_EQ(outside, 0) << "trial " << trial;
        EXPECT_GT(inside, 500) << "trial " << trial; // the object is there at all
    }
}

// The heart of it: a frame drawn over its predecessor is the frame drawn whole, byte for byte
// (multisampled targets: drawn whole, and the same).
TEST(DrawOver, GivesTheWholeDrawsBytes) {
    SLERPVIZ_REQUIRE_GL();
    Renderer& r = *sharedRenderer();
    std::mt19937 rng(17);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    int partial = 0, frames = 0;
    for (const SceneState& lesson : lessons()) {
        for (auto [w, h, msaa] : {std::tuple{320, 240, 0}, std::tuple{1280, 720, 0}, std::tuple{640, 360, 4}}) {
            OffscreenTarget over(w, h, msaa), whole(w, h, msaa);
            SceneState s = lesson;
            s.h = hAt(s, 0.0);
            FrameData previous = buildFrame(s, w, h);
            over.bind();
            r.draw(previous);
            // Steps of a 12-frame sequence, then random jumps.
            std::vector<double> steps;
            for (int i = 1; i < 12; ++i) steps.push_back(double(i) / 11.0);
            for (int i = 0; i < 3; ++i) steps.push_back(u(rng));
            for (double step : steps) {
                s.h = hAt(s, step);
                FrameData next = buildFrame(s, w, h);
                over.bind();
                const auto redrawn = r.drawOver(&previous, next);
                partial += redrawn.has_value();
                if (msaa > 1) {
                    EXPECT_FALSE(redrawn.has_value()) << "multisampled frames are drawn whole";
                }
                const Image got = over.readback();
                whole.bind();
                r.draw(next);
                const Image want = whole.readback();
                ++frames;
                ASSERT_TRUE(got.rgba == want.rgba) << w << "x" << h << " msaa " << msaa << " h " << s.h
                                                   << ": max channel difference " << compareImages(got, want).maxChannel;
                previous = std::move(next);
            }
        }
    }
    EXPECT_GT(partial, frames / 2) << "most steps should redraw only a part";
}

// An image that holds the frame before, read back only inside the rectangles that changed, is
// the new frame read back whole.
TEST(DrawOver, ReadingBackWhatChangedBringsAnImageUpToDate) {
    SLERPVIZ_REQUIRE_GL();
    Renderer& r = *sharedRenderer();
    SceneState s = noPanels(SceneState{});
    OffscreenTarget target(640, 360, 0);
    s.h = 0.2;
    FrameData previous = buildFrame(s, 640, 360);
    target.bind();
    r.draw(previous);
    Image kept;
    target.readRawInto(kept);
    for (double h : {0.25, 0.3, 0.9}) {
        s.h = h;
        const FrameData next = buildFrame(s, 640, 360);
        target.bind();
        const auto changed = r.drawOver(&previous, next);
        ASSERT_TRUE(changed.has_value());
        target.readRawInto(kept, &*changed);
        Image whole;
        target.readRawInto(whole);
        EXPECT_TRUE(kept.rgba == whole.rgba) << "h " << h;
        previous = next;
    }
}

} // namespace
} // namespace slerpviz::test
