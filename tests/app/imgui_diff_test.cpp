// ImGuiDrawDiff on its own (an ImGui context with no backend, no GL): nothing remembered or
// another layout is "anywhere"; the same frame again is "nowhere"; a change in one window is a
// part of that window and nothing of the other; and renderImGuiWithin narrows every clip rectangle
// for the draw and puts them back after it.
#include "render/imgui_diff.hpp"

#include <imgui.h>

#include <gtest/gtest.h>

namespace slerpviz {
namespace {

// Window A at (10, 10) 200x100 shows a number; window B at (300, 10) 200x100 a fixed text; with
// `third`, a window C at (10, 300).
class ImGuiDrawDiffTest : public ::testing::Test {
protected:
    void SetUp() override {
        ImGui::CreateContext();
        ImGuiIO& io = ImGui::GetIO();
        io.IniFilename = nullptr;
        io.DisplaySize = ImVec2(640, 480);
        io.DeltaTime = 1.0f / 60.0f;
        unsigned char* px = nullptr;
        int w = 0, h = 0;
        io.Fonts->GetTexDataAsRGBA32(&px, &w, &h);
        io.Fonts->SetTexID(ImTextureID(1));
        frame(0);
        frame(0); // the first frames size the windows
    }
    void TearDown() override { ImGui::DestroyContext(); }
    ImDrawData* frame(int value, bool third = false) {
        ImGui::NewFrame();
        auto window = [](const char* name, float x, float y) {
            ImGui::SetNextWindowPos(ImVec2(x, y));
            ImGui::SetNextWindowSize(ImVec2(200, 100));
            ImGui::Begin(name, nullptr, ImGuiWindowFlags_NoSavedSettings);
        };
        window("A", 10, 10);
        ImGui::Text("value %d", value);
        ImGui::End();
        window("B", 300, 10);
        ImGui::Text("fixed");
        ImGui::End();
        if (third) {
            window("C", 10, 300);
            ImGui::Text("third");
            ImGui::End();
        }
        ImGui::Render();
        return ImGui::GetDrawData();
    }
    ImGuiDrawDiff diff;
};

TEST_F(ImGuiDrawDiffTest, NothingRememberedIsAnywhere) { EXPECT_FALSE(diff.changedSince(frame(1)).has_value()); }

TEST_F(ImGuiDrawDiffTest, TheSameFrameIsNowhere) {
    diff.remember(frame(1));
    const auto again = diff.changedSince(frame(1));
    ASSERT_TRUE(again.has_value());
    EXPECT_TRUE(again->empty());
}

TEST_F(ImGuiDrawDiffTest, AChangeInOneWindowIsAPartOfThatWindow) {
    diff.remember(frame(1));
    const auto changed = diff.changedSince(frame(7));
    ASSERT_TRUE(changed.has_value());
    ASSERT_FALSE(changed->empty());
    long long area = 0;
    for (const PixelRect& r : *changed) {
        // Inside A (with a pixel for antialiased edges), and not touching B.
        EXPECT_GE(r.x0, 9);
        EXPECT_GE(r.y0, 9);
        EXPECT_LE(r.x1, 211);
        EXPECT_LE(r.y1, 111);
        EXPECT_FALSE(r.overlaps(PixelRect{300, 10, 500, 110}));
        area += r.area();
    }
    EXPECT_LT(area, 200 * 100) << "the digit's glyphs, not the whole window";
    // After forget(), anywhere again.
    diff.forget();
    EXPECT_FALSE(diff.changedSince(frame(7)).has_value());
}

TEST_F(ImGuiDrawDiffTest, AnotherWindowIsAnywhere) {
    diff.remember(frame(1));
    frame(1, true); // C appears (its first frame sizes it)
    EXPECT_FALSE(diff.changedSince(frame(1, true)).has_value());
}

TEST_F(ImGuiDrawDiffTest, RenderWithinNarrowsTheClipRectanglesAndRestoresThem) {
    ImDrawData* d = frame(3);
    std::vector<ImVec4> before;
    for (int n = 0; n < d->CmdListsCount; ++n)
        for (const ImDrawCmd& c : d->CmdLists[n]->CmdBuffer) before.push_back(c.ClipRect);
    ASSERT_FALSE(before.empty());
    const PixelRect within{50, 20, 120, 60};
    int calls = 0;
    renderImGuiWithin(d, within, [&](ImDrawData* inside) {
        ++calls;
        for (int n = 0; n < inside->CmdListsCount; ++n)
            for (const ImDrawCmd& c : inside->CmdLists[n]->CmdBuffer) {
                // Within the rectangle, or empty (a command outside it: skipped by the backends).
                const bool empty = c.ClipRect.z <= c.ClipRect.x || c.ClipRect.w <= c.ClipRect.y;
                if (empty) continue;
                EXPECT_GE(c.ClipRect.x, 50.0f);
                EXPECT_GE(c.ClipRect.y, 20.0f);
                EXPECT_LE(c.ClipRect.z, 120.0f);
                EXPECT_LE(c.ClipRect.w, 60.0f);
            }
    });
    EXPECT_EQ(calls, 1);
    size_t i = 0;
    for (int n = 0; n < d->CmdListsCount; ++n)
        for (const ImDrawCmd& c : d->CmdLists[n]->CmdBuffer) {
            const ImVec4& b = before[i++];
            EXPECT_TRUE(c.ClipRect.x == b.x && c.ClipRect.y == b.y && c.ClipRect.z == b.z && c.ClipRect.w == b.w);
        }
}

} // namespace
} // namespace slerpviz
