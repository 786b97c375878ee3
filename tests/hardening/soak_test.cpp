// Soak: one process draws 2,000 headless frames (500 under the sanitizers) (scene and ImGui panels) while h and the visible
// methods change every frame. Resident memory must not grow past a small bound after warm-up, and
// GL must raise no error. What a teacher's hour-long session in front of a class does, compressed.
#include "context/context.hpp"
#include "headless/frame_sequence.hpp"
#include "output/frame_writer.hpp"
#include "output/png.hpp"
#include "headless/imgui_overlay.hpp"
#include "render/offscreen.hpp"
#include "render/frame.hpp"
#include "render/model.hpp"
#include "render/renderer.hpp"
#include "scene/presets.hpp"
#include "skip_report.hpp" // skipped runs show as skipped in CTest

#include <glad/gl.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace slerpviz {
namespace {

// Resident set size in KiB, from /proc/self/statm (pages).
long residentKiB() {
    std::ifstream in("/proc/self/statm");
    long size = 0, resident = 0;
    in >> size >> resident;
    return resident * (sysconf(_SC_PAGESIZE) / 1024);
}

bool onCi() {
    const char* ci = std::getenv("CI");
    return ci && std::string(ci) == "true";
}

#if defined(__SANITIZE_ADDRESS__)
// Under ASan the memory bounds are not asserted (its quarantine grows RSS by design; LSan checks
// leaks at exit), so what the frames buy there is every preset, method and pair drawn under the
// sanitizers: 500 frames draw each preset twice and each method alone and in pairs, in a quarter of
// the 116 s the 2,000 took (the longest test of the ASan run).
constexpr int kFrames = 500;
#else
constexpr int kFrames = 2000;
#endif
constexpr int kW = 320, kH = 240, kWarmup = 200;
// A new preset every kFrames / 20 frames: each one twice in either run.
constexpr int kPresetPeriod = kFrames / 20;
static_assert(kFrames / kPresetPeriod >= 2 * kPresetCount, "every preset drawn twice");

// A context and a renderer of the default model; skipped (failed on CI) without a context.
class Soak : public ::testing::Test {
protected:
    void SetUp() override {
        ctx = createHeadlessContext(HeadlessBackend::Auto);
        if (!ctx.context) {
            if (onCi()) FAIL() << "no headless GL context on CI: " << ctx.error;
            GTEST_SKIP() << "no headless GL context: " << ctx.error;
        }
        const ModelLoad model = loadObjModel(defaultModelPath());
        ASSERT_TRUE(model.ok) << model.error;
        renderer = std::make_unique<Renderer>(RendererConfig{}, model.mesh);
    }
    void TearDown() override { renderer.reset(); }
    ContextResult ctx;
    std::unique_ptr<Renderer> renderer;
};

TEST_F(Soak, FramesWithPanelsWithoutGrowthOrGlError) {
    OffscreenTarget target(kW, kH, 4);
    SceneState scene = presetScene(1);
    HeadlessUi ui(scene, "");

    long afterWarmup = 0, peak = 0;
    for (int i = 0; i < kFrames; ++i) {
        // h sweeps back and forth; the method set cycles through every single method and pairs,
        // and every kPresetPeriod frames a different preset (keys, path, options) comes in.
        if (i % kPresetPeriod == 0) scene = presetScene((i / kPresetPeriod) % kPresetCount);
        scene.h = 0.5 + 0.5 * std::sin(i * 0.05);
        const Method m = kMethods[size_t(i) % kMethods.size()];
        const Method m2 = kMethods[size_t(i / 9) % kMethods.size()];
        scene.methods = m == m2 ? std::vector<Method>{m} : std::vector<Method>{m, m2};
        scene.showUi = (i % 3) != 0;

        target.bind();
        renderer->draw(buildFrame(scene, kW, kH));
        if (scene.showUi) ui.draw(scene, kW, kH);
        const Image img = target.readback();
        ASSERT_EQ(img.rgba.size(), size_t(kW) * kH * 4);
        const GLenum err = glGetError();
        ASSERT_EQ(err, GLenum(GL_NO_ERROR)) << "GL error 0x" << std::hex << err << " at frame " << std::dec << i;

        const long rss = residentKiB();
        if (i == kWarmup) afterWarmup = rss;
        if (i > kWarmup) peak = std::max(peak, rss);
    }
    std::printf("soak: RSS after %d warm-up frames %ld KiB, peak over the next %d frames %ld KiB "
                "(+%ld KiB)\n",
                kWarmup, afterWarmup, kFrames - kWarmup, peak, peak - afterWarmup);
#if defined(__SANITIZE_ADDRESS__)
    // Under ASan freed memory sits in the quarantine (up to 256 MiB by default), so RSS grows by
    // design; LeakSanitizer checks for leaks at exit instead.
    GTEST_LOG_(INFO) << "ASan build: RSS bound not asserted (quarantine); leaks checked by LSan";
#else
    // 2 MiB: measured growth after warm-up is ~0.4 MiB (allocator and driver noise); a leak of
    // 1.2 KiB a frame (one small vector) would add 2.1 MiB over the 1,800 frames, one image a
    // frame (300 KiB) 500 MiB.
    EXPECT_LE(peak - afterWarmup, 2 * 1024) << "resident memory grew after warm-up";
#endif
}

// The path `render --frames` takes, for as long: FrameSequence (drawOver: only what changed is
// redrawn, the panels' changes too; partial readback into recycled images) and the FrameWriter
// (PNG encoding on a worker, atomic writes). Memory stays flat, GL raises no error, and the last
// frame written equals a whole draw of the same scene.
TEST_F(Soak, SequenceFramesThroughTheFrameWriter) {
    OffscreenTarget target(kW, kH, 0);
    SceneState scene = presetScene(1);
    HeadlessUi ui(scene, "");
    FrameSequence frames(*renderer, target, &ui);
    char tmpl[] = "/tmp/slerpviz_soak_XXXXXX";
    ASSERT_NE(mkdtemp(tmpl), nullptr);
    const std::string dir = tmpl;

    // A leak grows memory frame after frame; the allocators' and the driver's high-water marks
    // rise in steps and stay. So the growth is measured twice, over frames (warm-up, middle] and
    // over (middle, end], and a leak shows in the second half as much as in the first.
    const int middle = (kWarmup + kFrames) / 2;
    long afterWarmup = 0, peak = 0, peakFirstHalf = 0;
    {
        FrameWriter writer(1);
        for (int i = 0; i < kFrames; ++i) {
            // Mostly small steps of h (partial redraws), a jump every 50 frames and a new preset
            // every 20 (whole redraws; all of them seen in the warm-up).
            if (i % 20 == 0) scene = presetScene((i / 20) % kPresetCount);
            scene.h = i % 50 == 0 ? 0.9 * std::fmod(i * 0.37, 1.0) : std::clamp(scene.h + 0.002, 0.0, 1.0);
            Image img = writer.takeImage();
            frames.renderInto(scene, img);
            const GLenum err = glGetError();
            ASSERT_EQ(err, GLenum(GL_NO_ERROR)) << "GL error 0x" << std::hex << err << " at frame " << std::dec << i;
            ASSERT_TRUE(writer.submit(i, dir + "/f" + std::to_string(i % 4) + ".png", std::move(img)));
            const long rss = residentKiB();
            if (i == kWarmup) afterWarmup = rss;
            if (i > kWarmup) peak = std::max(peak, rss);
            if (i == middle) peakFirstHalf = peak;
        }
        EXPECT_EQ(writer.finish(), "");
    }
    static_assert((kFrames - 1) % 4 == 3, "the last frame is f3.png");
    // The last frame (f3.png) against the same scene drawn whole by a fresh sequence.
    Image whole;
    FrameSequence fresh(*renderer, target, &ui);
    fresh.renderInto(scene, whole);
    PngEncoder encoder;
    const std::vector<std::uint8_t>& bytes = encoder.encode(whole);
    std::ifstream in(dir + "/f3.png", std::ios::binary);
    const std::vector<std::uint8_t> written((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_TRUE(written == bytes) << "the last frame of the sequence differs from a whole draw";
    std::filesystem::remove_all(dir);
    std::printf("soak (sequence): RSS after %d warm-up frames %ld KiB, peak to frame %d %ld KiB (+%ld KiB), "
                "to frame %d %ld KiB (+%ld KiB more)\n",
                kWarmup, afterWarmup, middle, peakFirstHalf, peakFirstHalf - afterWarmup, kFrames, peak,
                peak - peakFirstHalf);
#if !defined(__SANITIZE_ADDRESS__)
    // Seen on a loaded 2-core machine since the panels are drawn by imgui_draw_gl: +0.4 to +2.9
    // MiB to the middle and up to +1.0 MiB more to the end, where the old bound of 2 MiB over all
    // frames failed now and then. Not a leak of the heap: under heaptrack the heap stays between
    // 22.3 and 25.8 MiB from the warm-up to frame 2000 (one blip to 26.7), and 176 KiB are still
    // allocated at exit, all from the driver's and the test's set-up; so the growth is memory
    // outside malloc's heap (the driver's own mappings, e.g. its compiled shader variants) or
    // freed memory not yet handed back. The bounds below still catch what matters: a leak of one
    // image a frame (300 KiB) adds 260 MiB to the second half; 2 MiB there is 2.3 KiB a frame.
    EXPECT_LE(peak - peakFirstHalf, 2 * 1024) << "resident memory still grew in the second half";
    EXPECT_LE(peak - afterWarmup, 8 * 1024) << "resident memory grew after warm-up";
#endif
}

} // namespace
} // namespace slerpviz
