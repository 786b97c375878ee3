// HeadlessUi: ImGui frames with no platform backend.
#include "imgui_overlay.hpp"

#include "render/imgui_diff.hpp"
#include "render/imgui_draw_gl.hpp"
#include "render/gl_util.hpp"
#include "ui/panels.hpp"

#include <imgui.h>

#include <cfloat>

namespace slerpviz {

struct HeadlessUi::State {
    ImGuiContext* context = nullptr;
    UiState ui;
    bool built = false;
    ImGuiDrawDiff drawn; // what render() drew last
};


HeadlessUi::HeadlessUi(const SceneState& s, const std::string& shaderDir)
    : state_(std::make_unique<State>()) {
    IMGUI_CHECKVERSION();
    useThrowingImGuiAllocator();
    state_->context = ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr; // a screenshot must not read or write imgui.ini
    io.LogFilename = nullptr;
    // The fonts are built in build(), at the scale of the image's size.
    state_->ui.keyboardShortcuts = false;
    (void)s;
    gl_ = std::make_unique<ImGuiDrawGl>(shaderDir);
}

void HeadlessUi::showReadouts(int tab, bool homeworkAnswer) {
    state_->ui.selectTab = tab;
    state_->ui.homeworkAnswerShown = homeworkAnswer;
}

HeadlessUi::~HeadlessUi() {
    gl_.reset();
    ImGui::DestroyContext(state_->context);
}

void HeadlessUi::draw(SceneState& s, int width, int height) {
    build(s, width, height);
    render();
    rendered();
}

void HeadlessUi::build(SceneState& s, int width, int height) {
    ImGui::SetCurrentContext(state_->context);
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(float(width), float(height));
    io.DisplayFramebufferScale = ImVec2(1.0f, 1.0f);
    io.DeltaTime = 1.0f / 60.0f;
    io.MousePos = ImVec2(-FLT_MAX, -FLT_MAX);
    if (uiFontsOutOfDate(s, state_->ui, width, height)) {
        buildUiFonts(s, state_->ui, width, height);
        gl_->uploadFonts();
        state_->built = false; // new glyphs: nothing drawn before can be kept
    }
    // Auto-sized windows take their size on the second frame; the third is the one drawn.
    for (int i = 0; i < 3; ++i) {
        ImGui::NewFrame();
        drawPanels(s, state_->ui);
        ImGui::Render();
    }
    state_->built = true;
}

std::optional<std::vector<PixelRect>> HeadlessUi::changedSinceRendered() const {
    ImGui::SetCurrentContext(state_->context);
    if (!state_->built) return std::nullopt;
    return state_->drawn.changedSince(ImGui::GetDrawData());
}

void HeadlessUi::render(const PixelRect* within) {
    ImGui::SetCurrentContext(state_->context);
    ImDrawData* d = ImGui::GetDrawData();
    if (!d) return;
    auto renderData = [&](ImDrawData* data) { gl_->render(data); };
    if (within) renderImGuiWithin(d, *within, renderData);
    else renderData(d);
    SLERPVIZ_GL_CHECK();
}

void HeadlessUi::rendered() {
    ImGui::SetCurrentContext(state_->context);
    state_->drawn.remember(ImGui::GetDrawData());
}

} // namespace slerpviz
