// Shared context and image helpers for the render tests.
#include "gl_env.hpp"
#include "skip_report.hpp" // skipped runs show as skipped in CTest

#include <stb_image.h>

#include <algorithm>
#include <cstdlib>
#include <memory>

namespace slerpviz::test {
namespace {

struct Shared {
    std::unique_ptr<HeadlessContext> context;
    std::unique_ptr<Renderer> renderer;
    std::string error;
};

Shared& shared() {
    static Shared s = [] {
        Shared r;
        ContextResult c = createHeadlessContext(testBackend());
        if (!c.context) {
            r.error = c.error;
            return r;
        }
        r.context = std::move(c.context);
        const ModelLoad m = loadObjModel(defaultModelPath());
        if (!m.ok) {
            r.error = m.error;
            return r;
        }
        r.renderer = std::make_unique<Renderer>(RendererConfig{}, m.mesh);
        return r;
    }();
    return s;
}

} // namespace

HeadlessBackend testBackend() {
    const char* b = std::getenv("SLERPVIZ_TEST_BACKEND");
    if (!b) return HeadlessBackend::Auto;
    return parseHeadlessBackend(b).value_or(HeadlessBackend::Auto);
}

Renderer* sharedRenderer() { return shared().renderer.get(); }
const std::string& contextError() { return shared().error; }

Image drawFrame(const FrameData& f, int samples) {
    OffscreenTarget target(f.width, f.height, samples);
    target.bind();
    sharedRenderer()->draw(f);
    return target.readback();
}

Image renderScene(const SceneState& s, int width, int height, int samples) {
    return drawFrame(buildFrame(s, width, height), samples);
}

RGB pixel(const Image& img, int x, int y) {
    x = std::clamp(x, 0, img.width - 1);
    y = std::clamp(y, 0, img.height - 1);
    const std::uint8_t* p = img.rgba.data() + (size_t(y) * size_t(img.width) + size_t(x)) * 4;
    return {p[0], p[1], p[2]};
}

int colorDistance(RGB c, const glm::vec4& color) {
    const int r = int(color.r * 255.0f + 0.5f), g = int(color.g * 255.0f + 0.5f), b = int(color.b * 255.0f + 0.5f);
    return std::max({std::abs(c.r - r), std::abs(c.g - g), std::abs(c.b - b)});
}

ImageDiff compareImages(const Image& a, const Image& b) {
    ImageDiff d;
    if (a.width != b.width || a.height != b.height) {
        d.sameSize = false;
        d.maxChannel = 255;
        d.meanChannel = 255;
        return d;
    }
    double sum = 0;
    for (size_t i = 0; i < a.rgba.size(); ++i) {
        if (i % 4 == 3) continue;
        const int diff = std::abs(int(a.rgba[i]) - int(b.rgba[i]));
        d.maxChannel = std::max(d.maxChannel, diff);
        sum += diff;
    }
    d.meanChannel = sum / (double(a.rgba.size()) * 0.75);
    return d;
}

bool loadPng(const std::string& path, Image& out) {
    int w = 0, h = 0, n = 0;
    unsigned char* data = stbi_load(path.c_str(), &w, &h, &n, 4);
    if (!data) return false;
    out.width = w;
    out.height = h;
    out.rgba.assign(data, data + size_t(w) * size_t(h) * 4);
    stbi_image_free(data);
    return true;
}

} // namespace slerpviz::test
