// The S^3 view: what buildFrame puts in it (GL-free: ticks on the circle, LERP's chord, form 5
// leaving it), where its markers land in the image (the core's projection through the view's
// camera), and partial redraws that keep it exact.
#include "gl_env.hpp"

#include "core/stereographic.hpp"
#include "render/palette.hpp"
#include "scene/scene_io.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <random>

namespace slerpviz::test {
namespace {

SceneState s3Scene(std::vector<Method> methods) {
    SceneState s;
    s.views = {};
    s.views.object = s.views.sphere = s.views.graph = false;
    s.views.s3 = true;
    s.methods = std::move(methods);
    s.showUi = false;
    s.h = 0.5;
    return s;
}

S3Frame<double> viewFrame(const SceneState& s) {
    std::vector<Quatd> keys;
    for (const Keyframe& k : s.sequence.keys) keys.push_back(k.q);
    return rotatedFrame(s3FrameFor(keys), s.s3View.rotation);
}

// Every point of a frame's lines (the traces, the S^3 paths, the graph and component curves,
// grids and dashes): what the rasteriser pays for, a quad each.
size_t linePoints(const FrameData& f) {
    size_t n = 0;
    for (const auto* lines : {&f.lines3d, &f.overlay.lines, &f.s3.lines, &f.sphereGrid, &f.axes})
        for (const Polyline& l : *lines)
            n += l.points.size();
    return n;
}

// A long sequence's curves are sampled by the pixel (kSamplesPerPx), not by the key: with all ten
// methods and every view at 1280x720, 10^5 keys draw no more points than 10^4, both under 40 a
// column of the image and method (measured: 133,402 points for either; before, 3.7 M and 34 M,
// 80,000 and 800,000 component samples a method: 10^4 keys rendered in 25 s and 2.3 GB).
TEST(S3View, ALongSequencesCurvesCostThePixelsNotTheKeys) {
    auto frameOf = [](size_t n) {
        SceneState s;
        s.sequence.keys.clear();
        for (size_t i = 0; i < n; ++i)
            s.sequence.keys.push_back(
                {0.01 * double(i), fromAxisAngleDeg({0.3, 0.2, 1.0}, 40.0 * double(i))});
        s.methods.assign(kMethods.begin(), kMethods.end());
        s.views = {};
        s.views.s3 = s.views.components = true; // scene and graph are on by default
        s.h = 0.5 * s.tMax();
        return buildFrame(s, 1280, 720);
    };
    const size_t tenThousand = linePoints(frameOf(10000));
    const size_t hundredThousand = linePoints(frameOf(100000));
    EXPECT_LE(hundredThousand, tenThousand + tenThousand / 20) << tenThousand;
    EXPECT_LE(tenThousand, size_t(40 * 1280 * kMethods.size())) << hundredThousand;
}

TEST(S3View, SlerpAndNlerpTicksShareTheUnitCircleAndOnlyNlerpsBunch) {
    const SceneState s = s3Scene({Method::Slerp, Method::Nlerp});
    const FrameData f = buildFrame(s, 1280, 720);
    ASSERT_TRUE(f.s3.visible);
    ASSERT_EQ(f.s3.ticks.size(), 2u);
    std::vector<double> gaps[2];
    for (size_t m = 0; m < 2; ++m) {
        const auto& t = f.s3.ticks[m];
        ASSERT_EQ(t.size(), size_t(s.ticks) + 1);
        for (size_t i = 0; i < t.size(); ++i) {
            EXPECT_NEAR(glm::length(t[i]), 1.0f, 1e-5f); // on the unit circle of the xy plane
            EXPECT_NEAR(t[i].z, 0.0f, 1e-5f);
            if (i) gaps[m].push_back(glm::length(t[i] - t[i - 1]));
        }
    }
    const auto [sMin, sMax] = std::minmax_element(gaps[0].begin(), gaps[0].end());
    const auto [nMin, nMax] = std::minmax_element(gaps[1].begin(), gaps[1].end());
    EXPECT_LT(*sMax - *sMin, 1e-5) << "SLERP's ticks are equally spaced";
    // NLERP at 170 degrees: its middle steps are ~1.6x its end steps (bunched at the ends).
    EXPECT_GT(*nMax / *nMin, 1.5);
    // Both start at p = (1, 0, 0) and end at the same q.
    EXPECT_LT(glm::length(f.s3.ticks[0].front() - glm::vec3(1, 0, 0)), 1e-5f);
    EXPECT_LT(glm::length(f.s3.ticks[0].back() - f.s3.ticks[1].back()), 1e-5f);
}

// ticks: 0 is "no tick marks" (the scene file's and --ticks' 0), on S^2 and S^3 alike; 1 marks
// the two ends. Before, 0 was drawn as 1.
TEST(S3View, ZeroTicksDrawNoTickMarks) {
    SceneState s = s3Scene({Method::Slerp, Method::Nlerp});
    s.views.sphere = true; // the S^2 traces beside the S^3 view
    for (const int ticks : {0, 1, 7}) {
        s.ticks = ticks;
        const FrameData f = buildFrame(s, 1280, 720);
        const size_t want = ticks == 0 ? 0 : size_t(ticks) + 1;
        ASSERT_EQ(f.traces.size(), 2u);
        ASSERT_EQ(f.s3.ticks.size(), 2u);
        for (size_t m = 0; m < 2; ++m) {
            EXPECT_EQ(f.traces[m].ticks.size(), want) << "ticks " << ticks;
            EXPECT_EQ(f.traces[m].tickH.size(), want) << "ticks " << ticks;
            EXPECT_EQ(f.s3.ticks[m].size(), want) << "ticks " << ticks; // all in view here
        }
    }
}

TEST(S3View, RawLerpIsTheChordInsideAndSaysSo) {
    const SceneState s = s3Scene({Method::Lerp});
    const FrameData f = buildFrame(s, 1280, 720);
    const auto& t = f.s3.ticks.at(0);
    const glm::vec3 a = t.front(), b = t.back();
    for (size_t i = 1; i + 1 < t.size(); ++i) {
        EXPECT_LT(glm::length(t[i]), 1.0f - 1e-3f) << "inside the unit sphere";
        const glm::vec3 d = glm::normalize(b - a);
        EXPECT_LT(glm::length((t[i] - a) - d * glm::dot(t[i] - a, d)), 1e-5f) << "on the chord";
    }
    bool said = false;
    for (const TextItem& x : f.overlay.texts) said |= x.text.find("LERP leaves S") != std::string::npos;
    EXPECT_TRUE(said);
}

TEST(S3View, Form5LeavesTheCircleOnlyWhenTheKeysDoNotCommute) {
    SceneState s = s3Scene({Method::Form5});
    auto offCircle = [](const FrameData& f) {
        double worst = 0.0;
        for (const glm::vec3& y : f.s3.ticks.at(0)) worst = std::max(worst, double(std::abs(y.z)) + std::abs(glm::length(y) - 1.0));
        return worst;
    };
    s.sequence.keys = {{0.0, fromAxisAngleDeg({1, 0, 0}, 90)}, {1.0, fromAxisAngleDeg({0, 1, 0}, 90)}};
    EXPECT_GT(offCircle(buildFrame(s, 1280, 720)), 0.05);
    s.sequence.keys = {{0.0, fromAxisAngleDeg({0, 0, 1}, 20)}, {1.0, fromAxisAngleDeg({0, 0, 1}, 150)}};
    EXPECT_LT(offCircle(buildFrame(s, 1280, 720)), 1e-5);
}

TEST(S3View, ItsRoomSitsBesideTheSceneAndNeverMeetsIt) {
    SceneState s = s3Scene({Method::Slerp});
    s.views.object = s.views.sphere = s.views.graph = true;
    s.showUi = true;
    for (auto [w, h] : {std::pair{1920, 1080}, std::pair{1024, 768}, std::pair{1280, 720}}) {
        const FrameLayout l = frameLayout(s, w, h);
        EXPECT_FALSE(l.s3.empty());
        EXPECT_FALSE(l.s3.meets(l.scene)) << w << "x" << h;
        for (const RectPx& r : {l.controls, l.readouts, l.graph}) EXPECT_FALSE(l.s3.meets(r)) << w << "x" << h;
        // The framed unit sphere's outline fits the room (kS3Radius with labels).
        for (const glm::vec2& p : sphereOutlinePx(s3Camera(s, w, h), glm::vec3(0.0f), 1.0f))
            EXPECT_TRUE(l.s3.contains(p)) << w << "x" << h;
    }
}

// A dim basis label (1, i, j, k and their negatives) never sits on a key's label (p, q, -p, -q):
// over 300 turns of the view at classroom sizes and UI scales, no two such boxes meet (widths by
// DejaVu Sans' ~0.55 em a character); and basis labels are still drawn where there is room.
TEST(S3View, BasisLabelsNeverSitOnAKeysLabel) {
    std::mt19937 rng(4242);
    std::normal_distribution<double> g;
    const std::string minus = "\xE2\x88\x92";
    const auto isKey = [&](const std::string& t) {
        return t == "p" || t == "q" || t == minus + "p" || t == minus + "q";
    };
    const auto chars = [](const std::string& t) {
        return float(std::count_if(t.begin(), t.end(), [](char c) { return (static_cast<unsigned char>(c) & 0xC0) != 0x80; }));
    };
    int basisDrawn = 0;
    for (int trial = 0; trial < 300; ++trial) {
        SceneState s = s3Scene({Method::Slerp});
        s.views.sphere = s.views.graph = s.views.readouts = s.views.controls = true;
        s.showUi = trial % 2 == 0;
        s.uiScale = trial % 3 == 0 ? 2.0 : 1.0;
        const S3Frame<double> home = viewFrame(s);
        s.s3View.rotation = planeRotation(home.pole, home.axes[trial % 3], 0.7 * g(rng))
                                .then(planeRotation(home.axes[0], home.axes[1 + trial % 2], g(rng)));
        const int w = trial % 2 ? 1024 : 1920, h = trial % 2 ? 768 : 1080;
        const FrameData f = buildFrame(s, w, h);
        if (!f.s3.visible) continue;
        std::vector<TextItem> keys, basis;
        for (const TextItem& t : f.overlay.texts) {
            if (!f.s3.room.contains(t.pos)) continue;
            if (isKey(t.text)) keys.push_back(t);
            else if (chars(t.text) <= 2 && t.text.find_first_of("1ijk") != std::string::npos)
                basis.push_back(t);
        }
        basisDrawn += int(basis.size());
        for (const TextItem& b : basis)
            for (const TextItem& k : keys) {
                const bool meet = std::abs(b.pos.x - k.pos.x) < 0.275f * (b.sizePx * chars(b.text) + k.sizePx * chars(k.text)) &&
                                  std::abs(b.pos.y - k.pos.y) < 0.5f * (b.sizePx + k.sizePx);
                EXPECT_FALSE(meet) << "trial " << trial << ": \"" << b.text << "\" at (" << b.pos.x << ", " << b.pos.y
                                   << ") on \"" << k.text << "\" at (" << k.pos.x << ", " << k.pos.y << ")";
            }
    }
    EXPECT_GT(basisDrawn, 300) << "basis labels are drawn where there is room";
}

// The keys and their negatives land where the core's projection and the view's camera say.
TEST(S3View, KeyMarkersLandAtThePredictedPixels) {
    SLERPVIZ_REQUIRE_GL();
    SceneState s = s3Scene({Method::Slerp});
    s.ticks = 4; // ticks only at h = 0, 1/4, ... (p and q hidden under their own markers)
    for (int turned = 0; turned < 2; ++turned) {
        if (turned) {
            const S3Frame<double> home = viewFrame(s);
            s.s3View.rotation = planeRotation(home.pole, home.axes[2], 0.5).then(planeRotation(home.pole, home.axes[1], -0.3));
        }
        const FrameData f = buildFrame(s, 1280, 720);
        const Image img = drawFrame(f);
        const S3Frame<double> frame = viewFrame(s);
        const glm::vec4 keyColor = themePalette(s.theme).keyLabel;
        int checked = 0;
        for (const Quatd& k : {s.p(), s.q(), Quatd(-s.p()), Quatd(-s.q())}) {
            const Vec3d y = stereographic(frame, k);
            const glm::vec3 at(float(y.x), float(y.y), float(y.z));
            if (glm::dot(at, f.s3.camera.eye) < glm::dot(at, at)) continue; // far side: faded on purpose
            const glm::vec3 px = projectToPixel(f.s3.camera, at);
            ASSERT_TRUE(f.s3.room.contains(glm::vec2(px.x, px.y)));
            EXPECT_LT(colorDistance(pixel(img, int(px.x), int(px.y)), keyColor), 40)
                << (turned ? "turned " : "") << "key at " << px.x << ", " << px.y;
            ++checked;
        }
        EXPECT_GE(checked, 2);
        // And 3 px beside the marker's 7-9 px disc, it is not the key's colour (the test can fail).
        const Vec3d y = stereographic(frame, Quatd(-s.q()));
        const glm::vec3 px = projectToPixel(f.s3.camera, glm::vec3(float(y.x), float(y.y), float(y.z)));
        EXPECT_GT(colorDistance(pixel(img, int(px.x) + 12, int(px.y) + 12), keyColor), 60);
    }
}

TEST(S3View, PartialRedrawsGiveTheWholeDrawsBytes) {
    SLERPVIZ_REQUIRE_GL();
    Renderer& r = *sharedRenderer();
    SceneState s = s3Scene({Method::Slerp, Method::Nlerp, Method::Lerp});
    s.views.object = s.views.sphere = s.views.graph = true;
    s.sequence.keys = {{0.0, fromAxisAngleDeg({0, 0, 1}, 0)}, {1.0, fromAxisAngleDeg({0, 1, 0}, 90)},
                       {2.0, fromAxisAngleDeg({1, 0, 1}, 150)}};
    const int w = 960, h = 540;
    OffscreenTarget over(w, h, 0), whole(w, h, 0);
    s.h = 0.0;
    FrameData previous = buildFrame(s, w, h);
    over.bind();
    r.draw(previous);
    int partial = 0;
    for (int i = 1; i <= 8; ++i) {
        s.h = 2.0 * i / 8.0;
        FrameData next = buildFrame(s, w, h);
        over.bind();
        const auto redrawn = r.drawOver(&previous, next);
        partial += redrawn.has_value();
        if (redrawn) {
            // Inside the S3 room only what moved is redrawn (its current-h dots), not the room.
            const RectPx& room = next.s3.room;
            double inRoom = 0.0;
            for (const PixelRect& d : *redrawn) {
                const double dw = std::min<double>(d.x1, room.x1) - std::max<double>(d.x0, room.x0);
                const double dh = std::min<double>(d.y1, room.y1) - std::max<double>(d.y0, room.y0);
                if (dw > 0 && dh > 0) inRoom += dw * dh;
            }
            EXPECT_LT(inRoom, 0.25 * room.width() * room.height()) << "h " << s.h;
        }
        const Image got = over.readback();
        whole.bind();
        r.draw(next);
        const Image want = whole.readback();
        ASSERT_TRUE(got.rgba == want.rgba) << "h " << s.h << ": max channel difference " << compareImages(got, want).maxChannel;
        previous = std::move(next);
    }
    EXPECT_GE(partial, 6) << "a step of h redraws the S3 room and the moving parts, not the whole";
}


// Every key the view draws is in its room with its label, or a note says which is not: the SQUAD
// lesson's key 3 projects to radius ~1.65, its dot on the room's edge and its label past it, with
// the panels at 1280x720.
TEST(S3View, AKeyOffViewIsSaid) {
    SceneLoad l = loadSceneFile(std::string(SLERPVIZ_SOURCE_DIR) + "/assets/lessons/squad_sequence.json");
    ASSERT_TRUE(l.ok) << l.error;
    SceneState s = l.state;
    s.views.s3 = true; // beside the lesson's scene, graph and panels, as a student turns it on
    const FrameData f = buildFrame(s, 1280, 720);
    ASSERT_TRUE(f.s3.visible);
    const S3Frame<double> frame = viewFrame(s);
    std::vector<std::string> off;
    for (size_t i = 0; i < s.sequence.keys.size(); ++i) {
        const Vec3d yd = stereographic(frame, s.sequence.keys[i].q);
        const glm::vec3 y(float(yd.x), float(yd.y), float(yd.z));
        const glm::vec3 px = projectToPixel(f.s3.camera, y * (1.0f + 0.13f / glm::length(y))); // its label
        if (!f.s3.room.contains(glm::vec2(px.x, px.y))) off.push_back(std::to_string(i + 1));
    }
    bool said = false;
    for (const TextItem& t : f.overlay.texts) said |= t.text.find("off view") != std::string::npos;
    ASSERT_FALSE(off.empty()) << "the lesson's key 3 is in view now: this test shows nothing";
    EXPECT_TRUE(said) << "key " << off.front() << " is off view and nothing says so";
    for (const TextItem& t : f.overlay.texts) {
        if (t.text.find("off view") != std::string::npos) {
            EXPECT_NE(t.text.find(off.front()), std::string::npos) << t.text;
        }
    }
    // The lesson's two-key default: every key in view, no note.
    SceneState d;
    d.views = s.views;
    for (const TextItem& t : buildFrame(d, 1280, 720).overlay.texts)
        EXPECT_EQ(t.text.find("off view"), std::string::npos) << t.text;
}

// The Euler LERP pair as the component curves draw it: no step between consecutive points
// of a curve larger than a tenth of a row (the sign chosen against p jumped +0.95 -> -0.95, 0.8 of
// a row).
TEST(S3View, EulerLerpsComponentCurvesHaveNoJump) {
    SceneState s;
    s.sequence.keys = {{0, *safeNormalize(Quatd(0.340739, 0.743957, 0.124132, -0.561263))},
                       {1, *safeNormalize(Quatd(-0.375292, 0.626626, 0.079456, -0.678368))}};
    s.methods = {Method::EulerLerp};
    s.views = {};
    s.views.s3 = s.views.components = true;
    s.showUi = false;
    const FrameData f = buildFrame(s, 1280, 720);
    const glm::vec4 c = methodColor(Method::EulerLerp, s.theme);
    int curves = 0;
    for (const Polyline& l : f.overlay.lines) {
        if (l.color != c || l.points.size() < 50) continue;
        ++curves;
        float worst = 0;
        for (size_t i = 1; i < l.points.size(); ++i) worst = std::max(worst, std::abs(l.points[i].y - l.points[i - 1].y));
        EXPECT_LT(worst, 0.1f * f.components.plot.height() / 4.0f) << "curve " << curves;
    }
    EXPECT_GE(curves, 4); // w, x, y, z (and any other curve of its colour)
    // The S^3 path: no segment across the room.
    for (const Polyline& l : f.s3.lines) {
        if (l.color.r != c.r || l.color.g != c.g || l.color.b != c.b) continue;
        for (size_t i = 1; i < l.points.size(); ++i) EXPECT_LT(glm::length(l.points[i] - l.points[i - 1]), 0.2f);
    }
}

} // namespace
} // namespace slerpviz::test
