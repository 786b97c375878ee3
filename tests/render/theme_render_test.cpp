// `slerpviz render --theme`: the light theme is dark text on a light background, in the scene,
// the graph and the panels alike; dark stays dark. Runs the built executable (SLERPVIZ_EXE).
#include "rendered_png.hpp"
#include "run_process.hpp"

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

namespace {

namespace fs = std::filesystem;

using slerpviz::test::Png;
using slerpviz::test::readPng;
int render(const std::string& args) { return slerpviz::test::renderExit(SLERPVIZ_EXE, args); }

// Pixels of a rectangle that are paper (luma > 200) and ink (luma < 80).
struct Count {
    int paper = 0, ink = 0, total = 0;
};
Count count(const Png& img, int x0, int y0, int x1, int y1) {
    Count c;
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) {
            const double l = img.luma(x, y);
            ++c.total;
            c.paper += l > 200.0;
            c.ink += l < 80.0;
        }
    return c;
}

TEST(ThemeRender, LightIsDarkTextOnALightBackground) {
    const fs::path dir = fs::temp_directory_path() / ("slerpviz-theme-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    if (render("--no-ui --size 16x16 --out /dev/null/probe.png") != 73) {
        if (const char* ci = std::getenv("CI"); ci && std::string(ci) == "true") FAIL() << "no headless GL context on CI";
        GTEST_SKIP() << "no headless GL context";
    }
    const std::string scene = slerpviz::test::shellQuote(std::string(SLERPVIZ_SOURCE_DIR) + "/assets/lessons/default.json");
    for (const char* theme : {"light", "dark"}) {
        const fs::path out = dir / (std::string(theme) + ".png");
        ASSERT_EQ(render("--scene " + scene + " --theme " + theme + " --size 1280x720 --out " +
                         slerpviz::test::shellQuote(out.string())), 0) << theme;
        const Png img = readPng(out);
        ASSERT_EQ(img.w, 1280) << theme;
        const bool light = std::string(theme) == "light";
        // The scene's room between the panels, its top strip (above the sphere): background only.
        const Count bg = count(img, 560, 4, 720, 40);
        // The controls panel (frameLayout: x 8..328 at 1280x720) and the graph panel (bottom
        // right): their text is ink on paper in the light theme, paper on ink in the dark one.
        const Count controls = count(img, 12, 40, 320, 700);
        const Count graph = count(img, 800, 365, 1270, 715);
        if (light) {
            EXPECT_EQ(bg.paper, bg.total) << "the light theme's background is not light";
            EXPECT_GT(controls.paper, controls.total / 2) << "the panels are not light";
            // Text covers a few percent of a panel (measured: 4.6 % of the controls, 1.4 % of the
            // graph, in ink < 80); a tenth of that is the floor.
            EXPECT_GT(controls.ink, controls.total / 200) << "no dark text in the controls";
            EXPECT_GT(graph.ink, graph.total / 1000) << "no dark text in the graph";
        } else {
            EXPECT_EQ(bg.ink, bg.total) << "the dark theme's background is not dark";
            EXPECT_LT(controls.paper, controls.total / 10);
            EXPECT_GT(controls.ink, controls.total / 2);
        }
    }
    fs::remove_all(dir);
}

} // namespace
