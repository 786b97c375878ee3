// The one headless GL context the render tests share (made on first use, kept to the end), and
// image helpers. Backend: $SLERPVIZ_TEST_BACKEND (egl, osmesa; default auto). With CI=true a
// missing context fails the test; elsewhere it skips it.
#pragma once

#include "context/context.hpp"
#include "render/offscreen.hpp"
#include "render/renderer.hpp"

#include <gtest/gtest.h>

#include <string>

namespace slerpviz::test {

// Null when no context could be made (the reason in contextError()).
Renderer* sharedRenderer();
const std::string& contextError();
HeadlessBackend testBackend();

// Draws f (as built, or edited by the test) into an offscreen target of f's size and reads it
// back. samples: the target's MSAA (4, as the window and a single image; 0, as a sequence on a
// CPU rasteriser).
Image drawFrame(const FrameData& f, int samples = 4);
Image renderScene(const SceneState& s, int width, int height, int samples = 4);

struct RGB {
    int r, g, b;
};
RGB pixel(const Image& img, int x, int y);
// Largest channel difference between c and the method colour (0..255 scale).
int colorDistance(RGB c, const glm::vec4& color);

struct ImageDiff {
    int maxChannel = 0;    // largest |a - b| over all RGB channels, 0..255
    double meanChannel = 0; // mean |a - b| over all RGB channels
    bool sameSize = true;
};
ImageDiff compareImages(const Image& a, const Image& b);

bool loadPng(const std::string& path, Image& out);

} // namespace slerpviz::test

// In a test body: skips (or, on CI, fails) when there is no GL context.
#define SLERPVIZ_REQUIRE_GL()                                                                      \
    do {                                                                                           \
        if (!::slerpviz::test::sharedRenderer()) {                                                 \
            if (const char* ci = std::getenv("CI"); ci && std::string(ci) == "true")               \
                FAIL() << "no headless GL context on CI: " << ::slerpviz::test::contextError();    \
            GTEST_SKIP() << "no headless GL context: " << ::slerpviz::test::contextError();        \
        }                                                                                          \
    } while (0)
