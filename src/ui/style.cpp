// Fonts and colours of the panels: the program's font (render/font_lookup.hpp: DejaVu Sans through
// fontconfig) rasterised at the scaled size (crisp on a projector at any UI scale, never a
// stretched bitmap), and a style per theme: dark, light (dark text on near-white, for slides and
// bright rooms) and high contrast.
#include "panels.hpp"

#include "font/truetype_check.hpp"
#include "render/font_lookup.hpp"
#include "render/layout.hpp"
#include "render/palette.hpp"

#include <imgui.h>

#include <cstdlib>
#include <new>
#include <vector>

namespace slerpviz {

namespace {

// 16 px at scale 1: DejaVu's x-height makes this read like 11 pt at a desktop's 96 dpi.
constexpr float kBaseFontPx = kPanelFontPx;

// Latin-1, Greek (Omega, theta, omega), general punctuation (the dash, the bullet),
// super/subscripts (the ^-1 of p^-1), arrows and mathematical operators (minus, approx, <=): the
// code points the font check reads for (font/truetype_check.hpp), as ImGui's list.
const ImWchar* glyphRanges() {
    static const std::vector<unsigned> list = bakedCodePointList();
    static const std::vector<ImWchar> ranges(list.begin(), list.end());
    return ranges.data();
}

} // namespace

void useThrowingImGuiAllocator() {
    ImGui::SetAllocatorFunctions(
        [](size_t size, void*) -> void* {
            if (void* p = std::malloc(size)) return p;
            throw std::bad_alloc();
        },
        [](void* p, void*) { std::free(p); });
}

bool loadFonts(float scale) {
    ImGuiIO& io = ImGui::GetIO();
    io.Fonts->Clear();
    const float px = kBaseFontPx * (scale > 0.0f ? scale : 1.0f);
    if (const std::string& font = defaultFont().path; !font.empty()) {
        ImFontConfig cfg;
        cfg.OversampleH = 2;
        cfg.OversampleV = 1;
        if (io.Fonts->AddFontFromFileTTF(font.c_str(), px, &cfg, glyphRanges())) return true;
    }
    ImFontConfig cfg;
    cfg.SizePixels = 13.0f * (scale > 0.0f ? scale : 1.0f);
    io.Fonts->AddFontDefault(&cfg);
    return false;
}

void applyUiStyle(float scale, Theme theme) {
    ImGuiStyle& st = ImGui::GetStyle();
    st = ImGuiStyle();
    const ThemePalette& pal = themePalette(theme);
    const ImVec4 panelBg(pal.panelBg.r, pal.panelBg.g, pal.panelBg.b, pal.panelBg.a);
    if (theme == Theme::HighContrast) {
        ImGui::StyleColorsDark(&st);
        ImVec4* c = st.Colors;
        const ImVec4 black(0, 0, 0, 1), white(1, 1, 1, 1), yellow(1.0f, 0.92f, 0.0f, 1);
        c[ImGuiCol_Text] = white;
        c[ImGuiCol_TextDisabled] = ImVec4(0.8f, 0.8f, 0.8f, 1);
        c[ImGuiCol_WindowBg] = panelBg; // black
        c[ImGuiCol_ChildBg] = black;
        c[ImGuiCol_PopupBg] = black;
        c[ImGuiCol_Border] = white;
        c[ImGuiCol_FrameBg] = ImVec4(0.16f, 0.16f, 0.16f, 1);
        c[ImGuiCol_FrameBgHovered] = ImVec4(0.30f, 0.30f, 0.30f, 1);
        c[ImGuiCol_FrameBgActive] = ImVec4(0.40f, 0.40f, 0.40f, 1);
        c[ImGuiCol_TitleBg] = black;
        c[ImGuiCol_TitleBgActive] = ImVec4(0.20f, 0.20f, 0.20f, 1);
        c[ImGuiCol_CheckMark] = yellow;
        // Cyan, not yellow: the slider's white value text stays readable where the grab is.
        c[ImGuiCol_SliderGrab] = ImVec4(0.0f, 0.55f, 0.85f, 1);
        c[ImGuiCol_SliderGrabActive] = ImVec4(0.2f, 0.7f, 1.0f, 1);
        c[ImGuiCol_Button] = ImVec4(0.22f, 0.22f, 0.22f, 1);
        c[ImGuiCol_ButtonHovered] = ImVec4(0.45f, 0.40f, 0.0f, 1);
        c[ImGuiCol_ButtonActive] = ImVec4(0.65f, 0.58f, 0.0f, 1);
        c[ImGuiCol_Header] = ImVec4(0.25f, 0.25f, 0.25f, 1);
        c[ImGuiCol_HeaderHovered] = ImVec4(0.45f, 0.40f, 0.0f, 1);
        c[ImGuiCol_HeaderActive] = ImVec4(0.65f, 0.58f, 0.0f, 1);
        c[ImGuiCol_Tab] = ImVec4(0.20f, 0.20f, 0.20f, 1);
        c[ImGuiCol_TabHovered] = ImVec4(0.45f, 0.40f, 0.0f, 1);
        c[ImGuiCol_TabActive] = ImVec4(0.55f, 0.50f, 0.0f, 1);
        c[ImGuiCol_Separator] = white;
        st.WindowBorderSize = 2.0f;
        st.FrameBorderSize = 1.0f;
    } else if (theme == Theme::Light) {
        // ImGui's light style, its text darker (0.09 on 0.97: 17:1) and the disabled text at
        // 0.35 (7:1), not ImGui's 0.60 (3.3:1): readable across a bright room.
        ImGui::StyleColorsLight(&st);
        ImVec4* c = st.Colors;
        const ImVec4 ink(0.06f, 0.07f, 0.09f, 1.0f);
        c[ImGuiCol_Text] = ink;
        c[ImGuiCol_TextDisabled] = ImVec4(0.35f, 0.35f, 0.38f, 1.0f);
        c[ImGuiCol_WindowBg] = panelBg;
        c[ImGuiCol_Border] = ImVec4(0.45f, 0.47f, 0.52f, 0.60f);
        c[ImGuiCol_FrameBg] = ImVec4(0.86f, 0.87f, 0.90f, 1.0f);
        c[ImGuiCol_TitleBgActive] = ImVec4(0.70f, 0.80f, 0.93f, 1.0f);
        st.WindowBorderSize = 1.0f;
        st.FrameBorderSize = 1.0f;
    } else {
        ImGui::StyleColorsDark(&st);
        ImVec4* c = st.Colors;
        // Opaque enough to read over the scene; tinted to match the renderer's background.
        c[ImGuiCol_WindowBg] = panelBg;
        c[ImGuiCol_TitleBgActive] = ImVec4(0.16f, 0.29f, 0.48f, 1.0f);
    }
    st.WindowRounding = 4.0f;
    st.FrameRounding = 3.0f;
    st.GrabRounding = 3.0f;
    st.ItemSpacing = ImVec2(8.0f, 5.0f);
    st.ScaleAllSizes(scale > 0.0f ? scale : 1.0f);
}

bool uiFontsOutOfDate(const SceneState& s, const UiState& ui, int displayW, int displayH) {
    return ui.fontRebuild || ui.loadedFontScale != frameLayout(s, displayW, displayH).panelScale;
}

bool buildUiFonts(const SceneState& s, UiState& ui, int displayW, int displayH) {
    const float scale = frameLayout(s, displayW, displayH).panelScale;
    const bool ttf = loadFonts(scale);
    applyUiStyle(scale, s.theme);
    ui.loadedFontScale = scale;
    ui.fontRebuild = false;
    return ttf;
}

} // namespace slerpviz
