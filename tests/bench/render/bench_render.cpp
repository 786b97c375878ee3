// What one frame of the renderer costs, and what each of its layers adds: draw the default
// lesson at 1920x1080 into an offscreen target, wait for it (glFinish) and read it back, with
// no PNG encoding; a frame of a sequence drawn over the one before (sequenceFrame: counters
// "damaged", the share of the frame redrawn, and "rects"); and, apart, what encoding a whole
// frame as PNG costs (encodePng, deflate*).
// A benchmark, not a test: it prints figures and judges nothing.
//
//   build/release/tests/bench/render/bench_render --benchmark_repetitions=5
//       --benchmark_report_aggregates_only=true (--benchmark_filter=full: the whole frame only)
// env: SLERPVIZ_BENCH_SIZE (1920x1080), SLERPVIZ_BENCH_MSAA (0), SLERPVIZ_BENCH_BACKEND (auto,
// egl or osmesa).
#include "context/context.hpp"
#include "render/offscreen.hpp"
#include "output/png.hpp"
#include "output/row_deflate.hpp"
#include "render/frame.hpp"
#include "render/renderer.hpp"

#include <benchmark/benchmark.h>
#include <libdeflate.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace {

using namespace slerpviz;

struct Setup {
    std::unique_ptr<HeadlessContext> context;
    std::unique_ptr<Renderer> renderer;
    std::unique_ptr<OffscreenTarget> target;
    SceneState scene; // what `slerpviz render` draws with no flags
    int width = 1920, height = 1080;
    Image image;
};

Setup& setup() {
    static Setup* s = [] {
        auto* n = new Setup;
        if (const char* size = std::getenv("SLERPVIZ_BENCH_SIZE")) std::sscanf(size, "%dx%d", &n->width, &n->height);
        const char* msaa = std::getenv("SLERPVIZ_BENCH_MSAA");
        const char* backend = std::getenv("SLERPVIZ_BENCH_BACKEND");
        ContextResult ctx = createHeadlessContext(parseHeadlessBackend(backend ? backend : "auto").value_or(HeadlessBackend::Auto));
        if (!ctx.context) {
            std::fprintf(stderr, "bench_render: no headless GL context: %s\n", ctx.error.c_str());
            std::exit(69);
        }
        n->context = std::move(ctx.context);
        std::fprintf(stderr, "bench_render: %s, %dx%d, msaa %s\n", n->context->description().c_str(), n->width, n->height, msaa ? msaa : "0");
        const ModelLoad model = loadObjModel(defaultModelPath());
        n->renderer = std::make_unique<Renderer>(RendererConfig{}, model.mesh);
        n->target = std::make_unique<OffscreenTarget>(n->width, n->height, msaa ? std::atoi(msaa) : 0);
        // Warm up: llvmpipe compiles each shader variant on first use.
        for (int i = 0; i < 10; ++i) {
            n->target->bind();
            n->renderer->draw(buildFrame(n->scene, n->width, n->height));
            n->target->readRawInto(n->image);
        }
        return n;
    }();
    return *s;
}

// One frame: build, draw, resolve, read back (readRawInto waits for the GL to finish). `edit` takes layers out of the frame.
// views: a --views list instead of the default scene's.
void frame(benchmark::State& state, const std::function<void(FrameData&)>& edit, const char* views = nullptr) {
    Setup& s = setup();
    SceneState scene = s.scene;
    std::string error;
    if (views) scene.views = viewsFromList(views, scene.views, error).value();
    int i = 0;
    for (auto _ : state) {
        scene.h = double(i++ % 60) / 59.0; // a --frames sequence's h values
        FrameData f = buildFrame(scene, s.width, s.height);
        edit(f);
        s.target->bind();
        s.renderer->draw(f);
        s.target->resolve();
        s.target->readRawInto(s.image); // as the --frames loop reads: GL's rows, flipped by the encoder
        benchmark::DoNotOptimize(s.image.rgba.data());
    }
}

// A frame of a sequence as `render --frames` draws it: over the previous frame (h one step of 60
// back), redrawing only where the two differ (Renderer::drawOver).
void sequenceFrame(benchmark::State& state) {
    Setup& s = setup();
    int i = 0;
    s.scene.h = 0.0;
    FrameData previous = buildFrame(s.scene, s.width, s.height);
    s.target->bind();
    s.renderer->draw(previous);
    size_t rects = 0;
    long long area = 0;
    for (auto _ : state) {
        s.scene.h = double(++i % 60) / 59.0;
        FrameData f = buildFrame(s.scene, s.width, s.height);
        s.target->bind();
        const auto damaged = s.renderer->drawOver(&previous, f);
        s.target->resolve();
        s.target->readRawInto(s.image);
        benchmark::DoNotOptimize(s.image.rgba.data());
        if (damaged) {
            rects += damaged->size();
            for (const PixelRect& r : *damaged) area += r.area();
        }
        previous = std::move(f);
    }
    state.counters["rects"] = double(rects) / double(state.iterations());
    state.counters["damaged"] = double(area) / double(state.iterations()) / (double(s.width) * double(s.height));
}

void noGraph(FrameData& f) {
    f.overlay = {};
    f.graph.visible = false;
}

void full(benchmark::State& st) { frame(st, [](FrameData&) {}); }
// The S^3 view beside the scene, and the component curves too (--views).
void withS3View(benchmark::State& st) { frame(st, [](FrameData&) {}, "scene,s3,graph"); }
void withS3AndComponents(benchmark::State& st) { frame(st, [](FrameData&) {}, "scene,s3,graph,components"); }
void withoutGraphPanel(benchmark::State& st) { frame(st, [](FrameData& f) { noGraph(f); }); }
void withoutPanelFills(benchmark::State& st) { frame(st, [](FrameData& f) { f.overlay.rects.clear(); }); }
void withoutPanelLines(benchmark::State& st) { frame(st, [](FrameData& f) { f.overlay.lines.clear(); }); }
void withoutPanelText(benchmark::State& st) { frame(st, [](FrameData& f) { f.overlay.texts.clear(); }); }
void withoutSphereAndGrid(benchmark::State& st) { frame(st, [](FrameData& f) { f.showSphere = false; }); }
void withoutSphereGrid(benchmark::State& st) { frame(st, [](FrameData& f) { f.sphereGrid.clear(); }); }
void withoutTracesAndTicks(benchmark::State& st) {
    frame(st, [](FrameData& f) {
        f.lines3d.clear();
        f.markers3d.clear();
    });
}
void withoutGhosts(benchmark::State& st) { frame(st, [](FrameData& f) { f.ghosts.clear(); }); }
void withoutObject(benchmark::State& st) { frame(st, [](FrameData& f) { f.showObject = false; }); }
void withoutObjectAndGhosts(benchmark::State& st) {
    frame(st, [](FrameData& f) {
        f.showObject = false;
        f.ghosts.clear();
    });
}
void clearOnly(benchmark::State& st) {
    frame(st, [](FrameData& f) {
        noGraph(f);
        f.showSphere = f.showObject = false;
        f.lines3d.clear();
        f.markers3d.clear();
        f.ghosts.clear();
    });
}

// The PNG of one frame (h = 0.5) as a sequence writes it: GL's rows flipped and stripped to RGB
// as they are copied, then deflated. Counter "bytes": the file's size.
void encodePng(benchmark::State& state) {
    Setup& s = setup();
    s.scene.h = 0.5;
    s.target->bind();
    s.renderer->draw(buildFrame(s.scene, s.width, s.height));
    s.target->readRawInto(s.image);
    PngEncoder encoder;
    size_t bytes = 0;
    for (auto _ : state) bytes = encoder.encode(s.image).size();
    state.counters["bytes"] = double(bytes);
}

// The deflate stream alone, of the same frame's PNG rows (filter byte + RGB): RowDeflater, and
// for comparison libdeflate at level 1, its fastest.
std::vector<std::uint8_t> pngRows() {
    Setup& s = setup();
    s.scene.h = 0.5;
    s.target->bind();
    s.renderer->draw(buildFrame(s.scene, s.width, s.height));
    s.target->readRawInto(s.image);
    const size_t row = size_t(s.width) * 3 + 1;
    std::vector<std::uint8_t> rows(row * size_t(s.height));
    for (int y = 0; y < s.height; ++y)
        for (int x = 0; x < s.width; ++x)
            for (int c = 0; c < 3; ++c)
                rows[row * size_t(y) + 1 + size_t(x) * 3 + size_t(c)] = s.image.rgba[(size_t(s.height - 1 - y) * size_t(s.width) + size_t(x)) * 4 + size_t(c)];
    return rows;
}
void deflateRowDeflater(benchmark::State& state) {
    const std::vector<std::uint8_t> rows = pngRows();
    RowDeflater deflater;
    std::vector<std::uint8_t> out;
    for (auto _ : state) {
        out.clear();
        deflater.compress(rows.data(), rows.size(), size_t(setup().width) * 3 + 1, 3, out);
    }
    state.counters["bytes"] = double(out.size());
}
void deflateLibdeflate1(benchmark::State& state) {
    const std::vector<std::uint8_t> rows = pngRows();
    libdeflate_compressor* c = libdeflate_alloc_compressor(1);
    std::vector<std::uint8_t> out(libdeflate_zlib_compress_bound(c, rows.size()));
    size_t n = 0;
    for (auto _ : state) n = libdeflate_zlib_compress(c, rows.data(), rows.size(), out.data(), out.size());
    libdeflate_free_compressor(c);
    state.counters["bytes"] = double(n);
}

double minimum(const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); }

} // namespace

BENCHMARK(sequenceFrame)->Unit(benchmark::kMillisecond)->UseRealTime()->ComputeStatistics("min", minimum);
BENCHMARK(full)->Unit(benchmark::kMillisecond)->UseRealTime()->ComputeStatistics("min", minimum);
BENCHMARK(withS3View)->Unit(benchmark::kMillisecond)->UseRealTime()->ComputeStatistics("min", minimum);
BENCHMARK(withS3AndComponents)->Unit(benchmark::kMillisecond)->UseRealTime()->ComputeStatistics("min", minimum);
BENCHMARK(withoutGraphPanel)->Unit(benchmark::kMillisecond)->UseRealTime()->ComputeStatistics("min", minimum);
BENCHMARK(withoutPanelFills)->Unit(benchmark::kMillisecond)->UseRealTime()->ComputeStatistics("min", minimum);
BENCHMARK(withoutPanelLines)->Unit(benchmark::kMillisecond)->UseRealTime()->ComputeStatistics("min", minimum);
BENCHMARK(withoutPanelText)->Unit(benchmark::kMillisecond)->UseRealTime()->ComputeStatistics("min", minimum);
BENCHMARK(withoutSphereAndGrid)->Unit(benchmark::kMillisecond)->UseRealTime()->ComputeStatistics("min", minimum);
BENCHMARK(withoutSphereGrid)->Unit(benchmark::kMillisecond)->UseRealTime()->ComputeStatistics("min", minimum);
BENCHMARK(withoutTracesAndTicks)->Unit(benchmark::kMillisecond)->UseRealTime()->ComputeStatistics("min", minimum);
BENCHMARK(withoutGhosts)->Unit(benchmark::kMillisecond)->UseRealTime()->ComputeStatistics("min", minimum);
BENCHMARK(withoutObject)->Unit(benchmark::kMillisecond)->UseRealTime()->ComputeStatistics("min", minimum);
BENCHMARK(withoutObjectAndGhosts)->Unit(benchmark::kMillisecond)->UseRealTime()->ComputeStatistics("min", minimum);
BENCHMARK(clearOnly)->Unit(benchmark::kMillisecond)->UseRealTime()->ComputeStatistics("min", minimum);
BENCHMARK(encodePng)->Unit(benchmark::kMillisecond)->UseRealTime()->ComputeStatistics("min", minimum);
BENCHMARK(deflateRowDeflater)->Unit(benchmark::kMillisecond)->UseRealTime()->ComputeStatistics("min", minimum);
BENCHMARK(deflateLibdeflate1)->Unit(benchmark::kMillisecond)->UseRealTime()->ComputeStatistics("min", minimum);
BENCHMARK_MAIN();
