// The panels at classroom sizes: for every window size and UI scale a teacher uses, no text of
// the panels runs past its window's content region (what ImGui would clip), the preset grid's
// labels fit their cells, and the panels' font follows the UI scale relative to the window.
#include "render/frame.hpp"
#include "render/layout.hpp"
#include "ui/arcball.hpp"
#include "scene/presets.hpp"
#include "scene/scene_io.hpp"
#include "ui/panels.hpp"

#include <imgui.h>
#include <imgui_internal.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace slerpviz {
namespace {

struct Size { int w, h; };
const Size kSizes[] = {{1024, 768}, {1280, 720}, {1920, 1080}, {3840, 2160}};
const double kScales[] = {1.0, 1.5, 2.0, 2.5};

class PanelsAtSize {
public:
    PanelsAtSize() {
        ctx_ = ImGui::CreateContext();
        ImGui::GetIO().IniFilename = nullptr;
        ImGui::GetIO().DeltaTime = 1.0f / 60.0f;
    }
    ~PanelsAtSize() { ImGui::DestroyContext(ctx_); }
    PanelsAtSize(const PanelsAtSize&) = delete;
    PanelsAtSize& operator=(const PanelsAtSize&) = delete;

    // Three frames at that size (windows take their sizes and tables their widths on the
    // second), with the fonts built as the window builds them.
    void frames(SceneState& s, UiState& ui, Size size) {
        ImGuiIO& io = ImGui::GetIO();
        io.DisplaySize = ImVec2(float(size.w), float(size.h));
        if (uiFontsOutOfDate(s, ui, size.w, size.h)) {
            ASSERT_TRUE(buildUiFonts(s, ui, size.w, size.h)) << "DejaVuSans.ttf missing";
            unsigned char* px = nullptr;
            int w = 0, h = 0;
            io.Fonts->GetTexDataAsRGBA32(&px, &w, &h);
            io.Fonts->SetTexID(ImTextureID(1));
        }
        for (int i = 0; i < 3; ++i) {
            ImGui::NewFrame();
            drawPanels(s, ui);
            ImGui::Render();
        }
    }

    // Opens the collapsed sections (Classroom, Scene file) as a click on their headers would.
    static void openAllSections() {
        for (ImGuiWindow* w : GImGui->Windows)
            if (std::string(w->Name).find("/sections") != std::string::npos)
                for (const char* header : {"Classroom", "Scene file"}) w->StateStorage.SetInt(w->GetID(header), 1);
    }

    // Each panel window (and child) whose content reaches past its content region: text ImGui
    // clips. Tooltips and ImGui's implicit debug window are not panels.
    static std::vector<std::string> overflowing() {
        std::vector<std::string> out;
        for (ImGuiWindow* w : GImGui->Windows) {
            if (!w->WasActive || w->Hidden || (w->Flags & ImGuiWindowFlags_Tooltip)) continue;
            const std::string root = w->RootWindow ? w->RootWindow->Name : w->Name;
            if (root.find("###controls") == std::string::npos && root.find("###readouts") == std::string::npos) continue;
            const float right = w->ContentRegionRect.Max.x;
            const float reach = std::max(w->DC.IdealMaxPos.x, w->DC.CursorMaxPos.x);
            if (reach > right + 1.0f) {
                char buf[256];
                std::snprintf(buf, sizeof buf, "%s: content reaches x = %.1f, region ends at %.1f", w->Name, reach, right);
                out.push_back(buf);
            }
        }
        return out;
    }

private:
    ImGuiContext* ctx_;
};

std::string where(Size z, double scale, const char* what) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "%dx%d, UI scale %.1f, %s", z.w, z.h, scale, what);
    return buf;
}

// Every tab and section open, for the two-key default, a sequence and the homework answer shown.
TEST(PanelsLayout, NoTextClippedAtClassroomSizes) {
    for (const Size z : kSizes)
        for (const double scale : kScales)
            for (int variant = 0; variant < 3; ++variant)
                for (int tab = 0; tab < 3; ++tab) {
                    PanelsAtSize imgui;
                    SceneState s = variant == 1 ? presetScene(7) : SceneState{};
                    if (variant == 2) {
                        const SceneLoad load = loadSceneFile(SLERPVIZ_SOURCE_DIR "/assets/lessons/squad_sequence.json");
                        ASSERT_TRUE(load.ok) << load.error;
                        s = load.state;
                    }
                    s.uiScale = scale;
                    UiState ui;
                    ui.selectTab = tab;
                    ui.teacherMode = variant == 0;
                    ui.status = "screenshot saved: /home/teacher/slerpviz-20261217-101500.png";
                    imgui.frames(s, ui, z);
                    PanelsAtSize::openAllSections();
                    imgui.frames(s, ui, z);
                    // The preset grid: every name fits its cell (two columns only where they fit).
                    for (int i = 0; i < kPresetCount; ++i) {
                        const auto r = ui.widgetRects.find("preset " + std::to_string(i + 1));
                        ASSERT_NE(r, ui.widgetRects.end()) << where(z, scale, "presets");
                        const std::string label = std::to_string(i + 1) + "  " + presetName(i);
                        EXPECT_GE(r->second.x1 - r->second.x0 + 0.5f, ImGui::CalcTextSize(label.c_str()).x)
                            << where(z, scale, "presets") << ": " << label;
                    }
                    const std::vector<std::string> over = PanelsAtSize::overflowing();
                    for (const std::string& o : over) ADD_FAILURE() << where(z, scale, ("tab " + std::to_string(tab) + " variant " + std::to_string(variant)).c_str()) << ": " << o;
                    if (!over.empty()) return; // one picture of the failure is enough
                }
}

// The one layout: for every size and scale, with the panels shown and hidden, and for every preset
// (each has its own keys, so its own ghosts), the sphere's outline and each ghost's lie inside
// the scene's room, which no panel and not the graph meets; the panels and the graph lie in the
// window and do not overlap; the arcball's disc is the drawn sphere's within 1 px.
TEST(FrameLayout, SceneRoomHoldsTheSphereAndGhostsAndNothingCoversIt) {
    int checked = 0;
    for (const Size z : kSizes)
        for (const double scale : kScales)
            for (const bool panels : {true, false})
                for (int preset = 0; preset < kPresetCount; ++preset) {
                    SceneState s = presetScene(preset);
                    s.camera = CameraState{}; // the framing is for the default distance
                    s.uiScale = scale;
                    s.showUi = panels;
                    const std::string at = where(z, scale, panels ? "panels" : "no panels") + ", preset " + std::to_string(preset + 1);
                    const FrameLayout lay = frameLayout(s, z.w, z.h);
                    const RectPx window{0, 0, float(z.w), float(z.h)};
                    ASSERT_FALSE(lay.scene.empty()) << at;
                    EXPECT_EQ(lay.controls.empty(), !panels) << at;
                    EXPECT_EQ(lay.readouts.empty(), !panels) << at;
                    const RectPx others[] = {lay.controls, lay.readouts, lay.graph};
                    for (size_t i = 0; i < 3; ++i) {
                        EXPECT_FALSE(others[i].meets(lay.scene)) << at << ", rect " << i;
                        if (!others[i].empty()) {
                            EXPECT_TRUE(window.contains(others[i])) << at << ", rect " << i;
                        }
                        for (size_t j = i + 1; j < 3; ++j) EXPECT_FALSE(others[i].meets(others[j])) << at << ", " << i << " and " << j;
                    }
                    const FrameData f = buildFrame(s, z.w, z.h);
                    auto inside = [&](const std::vector<glm::vec2>& outline, const char* what) {
                        ASSERT_FALSE(outline.empty()) << at << ": " << what;
                        for (const glm::vec2& p : outline)
                            ASSERT_TRUE(lay.scene.contains(p)) << at << ": " << what << " at (" << p.x << ", " << p.y << ")";
                    };
                    const std::vector<glm::vec2> sphere = sphereOutlinePx(f.camera, glm::vec3(0.0f), 1.0f);
                    inside(sphere, "the sphere");
                    for (const ModelInstance& g : f.ghosts)
                        inside(sphereOutlinePx(f.camera, g.position, g.scale * kModelRadius), "a ghost");
                    const ObjectDisc disc = objectDisc(s, z.w, z.h);
                    for (const glm::vec2& p : sphere)
                        ASSERT_NEAR(glm::length(p - disc.centerPx), disc.radiusPx, 1.0f) << at << ": arcball disc";
                    ++checked;
                }
    EXPECT_EQ(checked, 4 * 4 * 2 * kPresetCount);
}

// With the S^3 view beside the S^2 scene, the room is halved across its longer side, so each view
// gets the rounder half and the larger sphere: the other cut gives both halves a shorter side.
// (A wide room split into two tall strips would draw each sphere at half the room's height.)
TEST(FrameLayout, TheS3ViewSharesTheRoomAcrossItsLongerSide) {
    int checked = 0;
    const Size sizes[] = {{1024, 768}, {1920, 1080}, {768, 1024}, {390, 844}, {1200, 400}};
    for (const Size z : sizes)
        for (const bool panels : {true, false}) {
            SceneState s = presetScene(0);
            s.showUi = panels;
            s.views.s3 = false;
            const RectPx room = frameLayout(s, z.w, z.h).scene; // the room without the S^3 view
            s.views.s3 = true;
            const FrameLayout lay = frameLayout(s, z.w, z.h);
            const std::string at = where(z, 1.0, panels ? "panels" : "no panels");
            ASSERT_FALSE(lay.scene.empty()) << at;
            ASSERT_FALSE(lay.s3.empty()) << at;
            const bool wide = room.width() >= room.height();
            // The two halves tile the room, side by side when it is wide, one over the other when tall.
            if (wide) {
                EXPECT_FLOAT_EQ(lay.scene.x1, lay.s3.x0) << at;
                EXPECT_FLOAT_EQ(lay.scene.y0, lay.s3.y0) << at;
                EXPECT_FLOAT_EQ(lay.scene.y1, lay.s3.y1) << at;
            } else {
                EXPECT_FLOAT_EQ(lay.scene.y1, lay.s3.y0) << at;
                EXPECT_FLOAT_EQ(lay.scene.x0, lay.s3.x0) << at;
                EXPECT_FLOAT_EQ(lay.scene.x1, lay.s3.x1) << at;
            }
            const float shortSide = std::min(lay.s3.width(), lay.s3.height());
            const float otherCut = wide ? std::min(room.width(), 0.5f * room.height())
                                        : std::min(0.5f * room.width(), room.height());
            EXPECT_GE(shortSide + 0.5f, otherCut) << at;
            EXPECT_NEAR(lay.s3.width() * lay.s3.height(), 0.5f * room.width() * room.height(),
                        1e-3f * room.width() * room.height()) << at;
            ++checked;
        }
    EXPECT_EQ(checked, 10);
}

// Text follows the UI scale, the same at every window size: the graph's labels and the key
// labels at scale 2 are twice their size at scale 1, and at 1080p 1.5 times their size at 720p;
// the panels' font (as built) likewise, as long as the panels fit.
TEST(FrameLayout, TextFollowsTheUiScaleRelativeToTheWindow) {
    // The legend's rows are the exception: at scale 2 in a 720 px window they would take more
    // than the half of the plot kept above the curves, so they shrink to it (legendFit) rather
    // than cover a curve.
    const std::vector<std::string> legend{"SLERP", "NLERP", "closed form"};
    auto textSizes = [](double scale, Size z) {
        SceneState s;
        s.uiScale = scale;
        std::vector<std::pair<std::string, float>> sizes;
        for (const TextItem& t : buildFrame(s, z.w, z.h).overlay.texts) sizes.push_back({t.text, t.sizePx});
        return sizes;
    };
    const auto one = textSizes(1.0, {1280, 720}), two = textSizes(2.0, {1280, 720});
    const auto big = textSizes(1.0, {1920, 1080});
    ASSERT_EQ(one.size(), two.size());
    ASSERT_EQ(one.size(), big.size());
    ASSERT_GT(one.size(), 10u); // ticks, titles, the legend, p and q
    for (size_t i = 0; i < one.size(); ++i) {
        // (The y axis's numbers may differ: the legend's headroom sets its top.)
        if (std::find(legend.begin(), legend.end(), one[i].first) != legend.end())
            EXPECT_LE(two[i].second, 2.0f * one[i].second + 1e-3f) << i;
        else
            EXPECT_NEAR(two[i].second, 2.0f * one[i].second, 1e-3f) << i;
        EXPECT_NEAR(big[i].second, 1.5f * one[i].second, 1e-3f) << i;
    }
    // Past the scale at which the columns would be narrower than their minimum (at 1080p
    // about 1.75) the panels' font stops growing, where the graph's goes on.
    for (const double scale : {1.0, 1.5, 2.5}) {
        PanelsAtSize imgui;
        SceneState s;
        s.uiScale = scale;
        UiState ui;
        imgui.frames(s, ui, {1920, 1080});
        const FrameLayout lay = frameLayout(s, 1920, 1080);
        EXPECT_FLOAT_EQ(ImGui::GetFontSize(), kPanelFontPx * lay.panelScale) << scale;
        if (scale < 2.0)
            EXPECT_FLOAT_EQ(lay.panelScale, float(scale) * 1.5f) << scale;
        else
            EXPECT_LT(lay.panelScale, float(scale) * 1.5f);
        EXPECT_GE(lay.controls.width(), kMinControlsEm * ImGui::GetFontSize() - 1.0f) << scale;
    }
}

} // namespace
} // namespace slerpviz

namespace slerpviz {
namespace {

// Issue 28: below ~70x100 the panels' font fell to 1 or 2 px and ImGui's scrollbar, which its
// style scaling floors to whole pixels, to 0 px; ImGui's assertion then aborted the render (134)
// and the window. Every size from the smallest image (16x16) over that corner, panels on, with
// the views that add rooms (the S^3 view, the components, a strip), a slide's title band and UI
// scales 0.5 and 4: the panels that are drawn are at least kMinPanelFontPx and kMinPanelEm, lie
// in the picture, and ImGui draws them (a failed assertion aborts this test).
TEST(PanelsLayout, EverySmallSizeDrawsOrLeavesOutItsPanels) {
    PanelsAtSize imgui;
    int drawn = 0, leftOut = 0;
    for (int variant = 0; variant < 4; ++variant) {
        SceneState s;
        if (variant == 1) {
            s.views.s3 = s.views.components = true;
            s.strip = 3;
        }
        if (variant == 2)
            s.slide = {"Step one: a title", "1 / 3", "a caption\nof two lines", false};
        s.uiScale = variant == 3 ? 4.0 : variant == 1 ? 0.5 : 1.0;
        UiState ui;
        ui.status = "screenshot saved: /home/teacher/slerpviz-20261217-101500.png";
        // The default at every size up to 80x110 (where the assertion was) and every sixth one
        // on to 240x160 (panels fit from ~135 px wide), the variants at every sixth size: 1 s
        // (5 s in the ASan build).
        const int step = variant == 0 ? 1 : 6;
        for (int w = 16; w <= 240; w += w < 80 ? step : 6)
            for (int h = 16; h <= 160; h += w <= 80 && h < 110 ? step : 6) {
                const FrameLayout lay = frameLayout(s, w, h);
                const RectPx picture{0, 0, float(w), float(h)};
                const float em = kPanelFontPx * lay.panelScale;
                for (const RectPx* r : {&lay.controls, &lay.readouts}) {
                    if (r->empty()) {
                        ++leftOut;
                        continue;
                    }
                    ++drawn;
                    EXPECT_GE(em, kMinPanelFontPx) << w << "x" << h << " variant " << variant;
                    EXPECT_GE(r->height(), kMinPanelEm * em) << w << "x" << h;
                    EXPECT_TRUE(picture.contains(*r)) << w << "x" << h;
                }
                EXPECT_FALSE(lay.controls.meets(lay.readouts)) << w << "x" << h;
                EXPECT_TRUE(std::isfinite(lay.sceneZoom) && lay.sceneZoom > 0) << w << "x" << h;
                imgui.frames(s, ui, {w, h});
                if (HasFailure()) return; // one size of the failure is enough
            }
    }
    // The corner holds both outcomes: panels drawn small, and panels left out.
    EXPECT_GT(drawn, 100);
    EXPECT_GT(leftOut, 100);
}

} // namespace
} // namespace slerpviz
