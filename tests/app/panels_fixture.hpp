// The fixture of the headless panel tests: an ImGui context with no backend (fonts built, nothing
// rendered), mouse and key input through io, and the SceneState / UiState the panels edit.
#pragma once

#include "imgui_keys.hpp"
#include "ui/panels.hpp"

#include <imgui.h>
#include <imgui_internal.h>

#include <gtest/gtest.h>

#include <string>

namespace slerpviz {

class PanelsTest : public ::testing::Test {
protected:
    void SetUp() override {
        ImGui::CreateContext();
        ImGuiIO& io = ImGui::GetIO();
        io.IniFilename = nullptr;
        io.DisplaySize = ImVec2(1600, 900);
        io.DeltaTime = 1.0f / 60.0f;
        // UI scale 0.8 at 900 px high is a 16 px font (the scale is relative to 720 px): every
        // section fits without scrolling, so the tests can click any widget where it was noted.
        scene.uiScale = 0.8;
        ASSERT_TRUE(buildUiFonts(scene, ui, 1600, 900)) << "DejaVuSans.ttf missing (fonts-dejavu-core)";
        unsigned char* px = nullptr;
        int w = 0, h = 0;
        io.Fonts->GetTexDataAsRGBA32(&px, &w, &h);
        io.Fonts->SetTexID(ImTextureID(1));
        frame(2); // lay out (the second frame has the scrollbars settled) so that widgetRects are known
    }
    void TearDown() override { ImGui::DestroyContext(); }

    void frame(int n = 1) {
        for (int i = 0; i < n; ++i) {
            ImGui::NewFrame();
            drawPanels(scene, ui);
            ImGui::Render();
        }
    }
    PanelsRect rect(const std::string& name) {
        auto it = ui.widgetRects.find(name);
        EXPECT_NE(it, ui.widgetRects.end()) << "widget '" << name << "' was not drawn";
        return it == ui.widgetRects.end() ? PanelsRect{} : it->second;
    }
    // Press and release the left button at (x, y), one frame each (and one to settle).
    void click(float x, float y) {
        ImGuiIO& io = ImGui::GetIO();
        io.MousePos = ImVec2(x, y);
        frame();
        io.MouseDown[0] = true;
        frame();
        io.MouseDown[0] = false;
        frame();
    }
    // Scrolls the controls' sections (they scroll when taller than the window) so that the
    // widget is in view, as a user would with the wheel.
    void scrollIntoView(const std::string& name) {
        frame();
        const PanelsRect r = rect(name);
        for (ImGuiWindow* w : GImGui->Windows) {
            if (std::string(w->Name).find("/sections") == std::string::npos || !w->WasActive) continue;
            if (r.y0 >= w->InnerRect.Min.y && r.y1 <= w->InnerRect.Max.y) continue;
            ImGui::SetScrollY(w, w->Scroll.y + (r.y0 - w->InnerRect.Min.y) - 2.0f * ImGui::GetFontSize());
            frame(2);
        }
    }
    void clickWidget(const std::string& name) {
        scrollIntoView(name); // the layout may have changed since the last frame: where is it now?
        const PanelsRect r = rect(name);
        click(0.5f * (r.x0 + r.x1), 0.5f * (r.y0 + r.y1));
    }
    // A key pressed for one frame and released in the next, as the window gives it: a press in
    // ui.pendingKeys (where the shortcuts read it) and the key down in io (where ImGui does).
    void pressKey(int key, int mods = 0) {
        ui.pendingKeys.push_back({key, false, mods});
        test::imguiKey(key, true);
        frame();
        test::imguiKey(key, false);
        frame();
    }
    void typeText(const char* text) {
        ImGuiIO& io = ImGui::GetIO();
        io.AddInputCharactersUTF8(text);
        frame();
    }

    SceneState scene;
    UiState ui;
};

} // namespace slerpviz
