// The app's ImGui panels drawn into a headless frame, so that an image shows what the window
// shows. No platform backend: display size and time step are set by hand. The renderer is the
// window's, render/imgui_draw_gl.hpp, on every context.
#pragma once

#include "render/damage.hpp"
#include "scene/scene.hpp"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace slerpviz {

struct ImGuiDrawGl; // imgui_draw_gl.hpp

class HeadlessUi {
public:
    // Creates the ImGui context, fonts (src/ui loadFonts) and style. Throws RenderError.
    HeadlessUi(const SceneState& s, const std::string& shaderDir);
    ~HeadlessUi();
    HeadlessUi(const HeadlessUi&) = delete;
    HeadlessUi& operator=(const HeadlessUi&) = delete;

    // Runs the panels for a width x height display and draws them into the bound framebuffer,
    // over what is there. Panels may edit s (they do not when no input is given).
    void draw(SceneState& s, int width, int height);

    // draw() in steps, for a sequence that redraws only what changed. build() runs the panels;
    // changedSinceRendered() says where their drawing differs from the one last marked
    // rendered (nullopt: anywhere, or none yet); render() draws them, whole or only inside a
    // rectangle (over what the scene drew there), and rendered() marks them as what the target
    // now holds (once, after the last rectangle).
    void build(SceneState& s, int width, int height);
    std::optional<std::vector<PixelRect>> changedSinceRendered() const;
    void render(const PixelRect* within = nullptr);
    void rendered();
    // The readouts tab shown from the next build() on (0 Live, 1 Equivalence, 2 Homework), and
    // whether the homework's answer is shown: what a lesson step or --tab asks for.
    void showReadouts(int tab, bool homeworkAnswer);

private:
    struct State;
    std::unique_ptr<State> state_;
    std::unique_ptr<ImGuiDrawGl> gl_;
};

} // namespace slerpviz
