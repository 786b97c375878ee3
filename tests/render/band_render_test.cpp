// The band of numbers and the graph's labels as drawn: `slerpviz render --numbers default` at both
// projector sizes, and the drawn height of the band's capitals and of the graph's labels measured
// in the image (the rows holding pixels of the text's colour inside the text's box), against the
// target: capitals at least 1/25 of the window's height at UI scale 2. Runs the built executable
// (SLERPVIZ_EXE) and lays the same scene out here (layout.hpp) to know where each text is.
#include "rendered_png.hpp"
#include "run_process.hpp"

#include "render/frame.hpp"
#include "render/palette.hpp"
#include "scene/number_band.hpp"
#include "scene/scene_io.hpp"

#include <gtest/gtest.h>

#define STB_IMAGE_IMPLEMENTATION // rendered_png.hpp reads PNGs through it
#include <stb_image.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#ifndef SLERPVIZ_EXE
#error "SLERPVIZ_EXE must be the path of the slerpviz executable"
#endif

namespace slerpviz {
namespace {

namespace fs = std::filesystem;
using test::shellQuote;

using test::Png;
using test::readPng;
int render(const std::string& args) { return test::renderExit(SLERPVIZ_EXE, args); }

// The height in pixels of the ink of colour c inside box: from the first to the last row with a
// pixel within 24 of c in every channel (a glyph's inside is its colour; its antialiased rim and
// the backgrounds are not). 0 when there is none.
int inkHeight(const Png& img, const RectPx& box, const glm::vec4& c) {
    int first = -1, last = -1;
    const int x0 = std::max(0, int(box.x0)), x1 = std::min(img.w, int(box.x1));
    const int y0 = std::max(0, int(box.y0)), y1 = std::min(img.h, int(box.y1));
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) {
            const unsigned char* p = img.at(x, y);
            bool near = true;
            for (int k = 0; k < 3; ++k) near = near && std::abs(int(p[k]) - int(std::lround(c[k] * 255.0f))) <= 24;
            if (near) {
                if (first < 0) first = y;
                last = y;
                break;
            }
        }
    return first < 0 ? 0 : last - first + 1;
}

// A centred or right-aligned text's box, by the layout's estimate of its width, a line high.
RectPx textBox(const TextItem& t) {
    const float w = bandTextWidthPx(t.text, t.sizePx);
    const float x0 = t.align == TextAlign::Left ? t.pos.x : t.align == TextAlign::Center ? t.pos.x - 0.5f * w : t.pos.x - w;
    return {x0 - 2.0f, t.pos.y - 0.7f * t.sizePx, x0 + w + 2.0f, t.pos.y + 0.7f * t.sizePx};
}

class BandRender : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("slerpviz-band-" + std::to_string(::getpid()));
        fs::create_directories(dir_);
        if (render("--no-ui --size 16x16 --out /dev/null/probe.png") != 73) {
            if (test::onCi()) FAIL() << "no headless GL context on CI";
            GTEST_SKIP() << "no headless GL context";
        }
    }
    void TearDown() override { fs::remove_all(dir_); }
    fs::path dir_;
};

constexpr struct {
    int w, h;
} kProjectors[] = {{1920, 1080}, {1024, 768}};

TEST_F(BandRender, CapitalsOfTheBandAreA25thOfTheHeightAtScale2) {
    const std::string scenePath = std::string(SLERPVIZ_SOURCE_DIR) + "/assets/lessons/default.json";
    const SceneLoad load = loadSceneFile(scenePath);
    ASSERT_TRUE(load.ok) << load.error;
    for (const auto& size : kProjectors) {
        SceneState s = load.state;
        s.uiScale = 2.0;
        s.band = defaultBand(s);
        const fs::path out = dir_ / ("band_" + std::to_string(size.w) + ".png");
        ASSERT_EQ(render("--scene " + shellQuote(scenePath) + " --numbers default --ui-scale 2 --size " +
                         std::to_string(size.w) + "x" + std::to_string(size.h) + " --out " + shellQuote(out.string())),
                  0);
        const Png img = readPng(out);
        ASSERT_EQ(img.w, size.w);
        const FrameLayout lay = frameLayout(s, size.w, size.h);
        int measured = 0;
        for (const BandText& t : lay.numbersText) {
            // "SLERP 2.97": capitals and digits, no descender, in SLERP's colour.
            if (t.piece.method != Method::Slerp) continue;
            const RectPx box{t.box.x0, t.box.y0 - 0.3f * lay.numbersPx, t.box.x1, t.box.y1};
            const int ink = inkHeight(img, box, methodColor(Method::Slerp, s.theme));
            EXPECT_GE(float(ink), float(size.h) / 25.0f) << t.piece.text << " at " << size.w << "x" << size.h;
            // What the layout predicts: DejaVu's capitals are 0.626 of the pixel size.
            EXPECT_NEAR(float(ink), 0.626f * lay.numbersPx, 2.5f) << t.piece.text;
            ++measured;
            std::printf("%dx%d x2: band \"%s\" capitals %d px (1/25 of the height: %.1f)\n", size.w, size.h,
                        t.piece.text.c_str(), ink, size.h / 25.0);
        }
        EXPECT_GE(measured, 3) << "omega, max/min and kappa each name SLERP";

        // The graph's labels, measured the same way: a tick label of h and the legend's SLERP.
        const FrameData f = buildFrame(s, size.w, size.h);
        const ThemePalette& pal = themePalette(s.theme);
        int graphTexts = 0;
        for (const TextItem& t : f.overlay.texts) {
            const bool tick = t.text == "0.50" && t.color == pal.dimText;
            const bool legend = t.text == "SLERP" && t.align == TextAlign::Right;
            if (!tick && !legend) continue;
            const int ink = inkHeight(img, textBox(t), t.color);
            EXPECT_NEAR(float(ink), 0.626f * t.sizePx, 2.5f) << t.text;
            std::printf("%dx%d x2: graph %s \"%s\" %d px high (font %.1f px)\n", size.w, size.h,
                        tick ? "tick label" : "legend", t.text.c_str(), ink, t.sizePx);
            ++graphTexts;
        }
        EXPECT_EQ(graphTexts, 2);
    }
}

} // namespace
} // namespace slerpviz
