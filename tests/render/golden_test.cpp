// Golden images: fixed scenes at 320x240 (no ImGui panels: those belong to the ui tests and change
// with them) compared with tests/golden/*.png under a measured tolerance.
//
// Bless new goldens: SLERPVIZ_BLESS=1 ctest -L golden (or run render_gl_tests with it set); the
// files are rewritten in the source tree, review them with an image viewer before committing.
// On failure the rendered image and a diff image (|a - b| x 8) are written to the build directory.
#include "gl_env.hpp"

#include "output/png.hpp"
#include "scene/deck.hpp"

#include <cstdlib>
#include <filesystem>
#include <string>

#ifndef SLERPVIZ_GOLDEN_DIR
#error "SLERPVIZ_GOLDEN_DIR must point at tests/golden"
#endif
#ifndef SLERPVIZ_TEST_OUT_DIR
#error "SLERPVIZ_TEST_OUT_DIR must point into the build tree"
#endif

namespace slerpviz::test {
namespace {

// Tolerances, measured: these scenes rendered under EGL (surfaceless, llvmpipe) and OSMesa
// (llvmpipe), three runs each, plus LP_NUM_THREADS=1 and LP_NATIVE_VECTOR_WIDTH=128 (llvmpipe's
// SSE path, as on a CPU without AVX2), Mesa 22.3.6 / LLVM 15, x86-64: max 0 and mean 0.0000
// channel levels every time (all drive the same deterministic rasteriser). For scale, 19 ticks
// instead of 20 gives max 222 / mean 0.17, h 0.35 -> 0.36 max 242 / mean 0.84 at 320x240.
// The margins allow another Mesa's rounding of antialiased edges (isolated pixels, < 1/4 MSAA
// coverage step ~ 48 levels on a bright line) while still catching a single moved tick.
constexpr int kMaxChannelTolerance = 48;
constexpr double kMeanChannelTolerance = 0.05;

struct GoldenCase {
    std::string name;
    SceneState scene;
    int width = 320, height = 240;
    // 4: the window's and a single image's 4x MSAA target; 0: the target of a sequence on a CPU
    // rasteriser (render --frames), where the object's edges are not antialiased.
    int samples = 4;
    std::string error = {}; // set when the case could not be built (its test then fails with it)
};

SceneState base() {
    SceneState s;
    s.showUi = false;
    return s;
}

std::vector<GoldenCase> cases() {
    std::vector<GoldenCase> c;
    c.push_back({"default_slerp_nlerp", base()});
    SceneState lerpEuler = base();
    lerpEuler.methods = {Method::Lerp, Method::EulerLerp, Method::Slerp};
    lerpEuler.sequence.keys[1].q = fromAxisAngleDeg({1, 1, 0}, 120.0);
    lerpEuler.h = 0.7;
    lerpEuler.durationSec = 2.0;
    c.push_back({"lerp_euler_deg_per_s", lerpEuler});
    SceneState seq = base();
    seq.sequence.keys = {{0.0, fromAxisAngleDeg({0, 0, 1}, 0)},
                         {1.0, fromAxisAngleDeg({0, 1, 0}, 90)},
                         {2.5, fromAxisAngleDeg({1, 0, 1}, 150)}};
    seq.methods = {Method::Slerp};
    seq.h = 1.4;
    c.push_back({"sequence_three_keys", seq});
    // The light theme (slides, bright rooms): dark ink on white, the methods' darker colours.
    SceneState light = base();
    light.theme = Theme::Light;
    c.push_back({"light_default_slerp_nlerp", light});
    SceneState lightSeq = seq;
    lightSeq.theme = Theme::Light;
    c.push_back({"light_sequence_three_keys", lightSeq});
    // Two steps of the shipped lecture deck with their title band, as the window and
    // `render --deck` show them (panels left out, as everywhere here), dark and light: step 1 with
    // its graph revealed, and step 7 (q vs -q), both arcs.
    const DeckLoad lecture = loadDeckFile(SLERPVIZ_SOURCE_DIR "/assets/lessons/lecture.json");
    if (!lecture.ok) c.push_back({"lecture_deck", base(), 320, 240, 4, lecture.error});
    else for (const DeckCursor at : {DeckCursor{0, 1}, DeckCursor{6, 0}})
        for (const Theme theme : {Theme::Dark, Theme::Light}) {
            const DeckView v = deckViewAt(lecture.deck, at);
            SceneState step = v.scene;
            step.slide = slideText(v);
            step.showUi = false;
            step.theme = theme;
            c.push_back({std::string(theme == Theme::Dark ? "deck" : "light_deck") + "_step" +
                             std::to_string(at.step + 1) + "_stage" + std::to_string(at.stage + 1),
                         step});
        }
    // The S^3 view: SLERP, NLERP and raw LERP's chord; q vs -q beside the S^2 scene, both arcs;
    // form 5 leaving the great circle for keys that do not commute, with the component curves.
    SceneState s3 = base();
    s3.views.object = s3.views.sphere = s3.views.graph = false;
    s3.views.s3 = true;
    s3.methods = {Method::Slerp, Method::Nlerp, Method::Lerp};
    c.push_back({"s3_slerp_nlerp_lerp", s3, 480, 360});
    SceneState qVsMinusQ = base();
    qVsMinusQ.views.graph = false;
    qVsMinusQ.views.s3 = true;
    qVsMinusQ.methods = {Method::Slerp};
    qVsMinusQ.path = Path::AsGiven;
    qVsMinusQ.sequence.keys = {{0.0, Quatd(1, 0, 0, 0)}, {1.0, fromAxisAngleDeg({0, 0, 1}, 300.0)}};
    c.push_back({"s3_q_vs_minus_q", qVsMinusQ, 640, 360});
    SceneState form5 = s3;
    form5.views.components = true;
    form5.methods = {Method::Slerp, Method::Form5};
    form5.sequence.keys = {{0.0, fromAxisAngleDeg({1, 0, 0}, 90)}, {1.0, fromAxisAngleDeg({0, 1, 0}, 150)}};
    c.push_back({"s3_form5_departs", form5, 640, 360});
    // Without multisampling, as `render --frames` draws a sequence on llvmpipe (render_command:
    // msaa 0 there): the two-key default, the three-key sequence, and the S^3 view.
    c.push_back({"nomsaa_default_slerp_nlerp", base(), 320, 240, 0});
    c.push_back({"nomsaa_sequence_three_keys", seq, 320, 240, 0});
    c.push_back({"nomsaa_s3_slerp_nlerp_lerp", s3, 480, 360, 0});
    return c;
}

Image diffImage(const Image& a, const Image& b) {
    Image d = a;
    for (size_t i = 0; i < d.rgba.size(); ++i) {
        if (i % 4 == 3) continue;
        d.rgba[i] = std::uint8_t(std::min(255, 8 * std::abs(int(a.rgba[i]) - int(b.rgba[i]))));
    }
    return d;
}

// One test per golden, so that each image passes or fails on its own.
class RenderGolden : public ::testing::TestWithParam<GoldenCase> {};

TEST_P(RenderGolden, MatchesItsGolden) {
    SLERPVIZ_REQUIRE_GL();
    const GoldenCase& gc = GetParam();
    ASSERT_TRUE(gc.error.empty()) << gc.error;
    const bool bless = std::getenv("SLERPVIZ_BLESS") && std::string(std::getenv("SLERPVIZ_BLESS")) == "1";
    const std::string backend = headlessBackendName(testBackend());
    const Image img = renderScene(gc.scene, gc.width, gc.height, gc.samples);
    const std::string golden = std::string(SLERPVIZ_GOLDEN_DIR) + "/" + gc.name + ".png";
    if (bless) {
        ASSERT_EQ(writePngAtomic(golden, img), "");
        return;
    }
    Image want;
    ASSERT_TRUE(loadPng(golden, want)) << "missing golden " << golden << " (bless with SLERPVIZ_BLESS=1)";
    const ImageDiff d = compareImages(img, want);
    std::printf("golden %s [%s]: max %d, mean %.4f\n", gc.name.c_str(), backend.c_str(), d.maxChannel, d.meanChannel);
    if (d.maxChannel > kMaxChannelTolerance || d.meanChannel > kMeanChannelTolerance) {
        const std::string out = std::string(SLERPVIZ_TEST_OUT_DIR) + "/" + gc.name + "." + backend;
        std::filesystem::create_directories(SLERPVIZ_TEST_OUT_DIR);
        writePngAtomic(out + ".actual.png", img);
        if (d.sameSize) writePngAtomic(out + ".diff.png", diffImage(img, want));
        ADD_FAILURE() << gc.name << ": max channel difference " << d.maxChannel << " (tolerance "
                      << kMaxChannelTolerance << "), mean " << d.meanChannel << " (tolerance "
                      << kMeanChannelTolerance << "); see " << out << ".{actual,diff}.png";
    }
}

INSTANTIATE_TEST_SUITE_P(Cases, RenderGolden, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<GoldenCase>& i) { return i.param.name; });

TEST(RenderDeterminism, RepeatedRendersAreIdentical) {
    SLERPVIZ_REQUIRE_GL();
    const SceneState s = base();
    const ImageDiff d = compareImages(renderScene(s, 320, 240), renderScene(s, 320, 240));
    EXPECT_EQ(d.maxChannel, 0);
}

} // namespace
} // namespace slerpviz::test
