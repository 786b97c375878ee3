// Issue 28: every picture from the smallest image (16x16) up draws with its panels on, in one
// process on the shared context: the scene, then the panels through the headless ImGui overlay,
// as `slerpviz render` draws them. Below ~70x100 ImGui's scrollbar assertion aborted (the panels'
// style scaled to 0 px); now the layout leaves out panels too small to draw (kMinPanelFontPx).
#include "gl_env.hpp"

#include "headless/imgui_overlay.hpp"
#include "render/frame.hpp"
#include "render/gl_api.hpp"
#include "render/layout.hpp"

#include <gtest/gtest.h>

namespace slerpviz {
namespace {

TEST(SmallSizes, EveryPictureFrom16x16DrawsWithItsPanels) {
    SLERPVIZ_REQUIRE_GL();
    for (int variant = 0; variant < 2; ++variant) {
        SceneState s; // panels on: the default
        if (variant == 1) {
            s.views.s3 = s.views.components = true;
            s.strip = 3;
        }
        HeadlessUi ui(s, "");
        int withPanels = 0;
        // Every 4th width and 6th height over the corner where it aborted, then on to where
        // panels are drawn (from ~135 px wide): 17 x 16 + 8 x 4 pictures a variant.
        std::vector<std::pair<int, int>> sizes;
        for (int w = 16; w <= 80; w += 4)
            for (int h = 16; h <= 110; h += 6)
                sizes.push_back({w, h});
        for (int w = 130; w <= 200; w += 10)
            for (int h = 60; h <= 150; h += 30)
                sizes.push_back({w, h});
        for (const auto& [w, h] : sizes) {
            OffscreenTarget target(w, h, 0);
            target.bind();
            test::sharedRenderer()->draw(buildFrame(s, w, h));
            ui.draw(s, w, h);
            const Image img = target.readback();
            ASSERT_EQ(img.width, w);
            ASSERT_EQ(img.height, h);
            ASSERT_EQ(img.rgba.size(), size_t(w) * size_t(h) * 4);
            ASSERT_EQ(glGetError(), GLenum(GL_NO_ERROR)) << w << "x" << h;
            withPanels += !frameLayout(s, w, h).controls.empty();
        }
        EXPECT_GT(withPanels, 0) << "the sweep should reach sizes where the panels are drawn";
    }
}

} // namespace
} // namespace slerpviz
