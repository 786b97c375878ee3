// The GL renderer: draws a FrameData into whatever framebuffer is bound, at any size. It never
// creates a context and knows nothing of windows or ImGui; the window, the headless renderer and
// the tests all call draw(). Needs a current GL 3.3 core context loaded by glad.
#pragma once

#include "damage.hpp"
#include "frame.hpp"
#include "gl_util.hpp"
#include "line_mesh.hpp"
#include "model.hpp"
#include "text.hpp"

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace slerpviz {

struct RendererConfig {
    std::string shaderDir; // empty: shaderDir() (io/data_dir.hpp)
    std::string fontPath;  // empty: defaultFont().path (font_lookup.hpp)
};

// What a caller draws over the scene (the panels; the renderer knows nothing of them), for
// drawOver to redraw with it: where it changed since it was last drawn (nullopt: anywhere), and
// drawing it, whole (null) or only inside a rectangle.
struct SceneOverlay {
    std::function<std::optional<std::vector<PixelRect>>()> changed;
    std::function<void(const PixelRect* within)> draw;
};

class Renderer {
public:
    // Builds the programs and the static geometry (sphere, model). Throws RenderError.
    Renderer(const RendererConfig& config, const MeshData& model);

    // Draws f into the bound framebuffer, viewport (0, 0, f.width, f.height); clears it first.
    // Leaves blending and depth test in the state ImGui's backend expects to set itself.
    void draw(const FrameData& f);

    // Precondition: the bound framebuffer holds `previous` exactly as draw() left it, with
    // `over` drawn over it as it was last drawn (nothing else drawn since). Makes it hold `next`
    // (and `over` as it is now), as draw(next) and over->draw(nullptr) would, by clearing and
    // drawing again only inside damagedRects(previous, next) and the rectangles where `over`
    // changed: a scissored pass each, the scene then `over`. Draws whole when previous is null,
    // the rectangles are nullopt, or the framebuffer is multisampled. Returns the rectangles
    // redrawn (nullopt: drawn whole).
    std::optional<std::vector<PixelRect>> drawOver(const FrameData* previous, const FrameData& next,
                                                   const SceneOverlay* over = nullptr);

    // Replaces the model (a lesson deck's steps show each its own). drawOver() cannot see the
    // change: the frame after it must be drawn whole (its `previous` null).
    void setModel(const MeshData& model);

    // The model's hull points (what a frame's object can touch: see damage.hpp).
    const ModelHull& modelHull() const { return modelHull_; }

private:
    struct Mesh {
        GlObject vao, vbo, ebo; // ebo: indices (absent: one vertex per corner)
        GLsizei count = 0;      // vertices drawn (indices when indexed)
    };
    struct Atlas {
        FontAtlas font;
        GlObject texture;
    };
    void drawPass(const FrameData& f, const PixelRect* within); // within: scissor to it
    // Whether an item with this footprint can touch the pass's rectangle (always in a whole
    // pass, and when the footprint is not known).
    bool touches(const std::optional<PixelRect>& footprint) const {
        return !within_ || !footprint || footprint->overlaps(*within_);
    }
    Mesh uploadMesh(const std::vector<MeshVertex>& v, const std::vector<GLuint>& indices = {});
    const Atlas& atlasFor(float pixelSize);
    void drawMesh(const Mesh& m, const glm::mat4& model, const FrameData& f, float alpha);
    void drawGlassSphere(const FrameData& f, const CameraMatrices& cam, float alpha);
    void drawLines(const std::vector<Polyline>& lines, const glm::mat4& mvp, const FrameData& f, const glm::vec3& eye);
    void drawFlat(); // flat_, then clears it
    // other: markers seen by another camera than the scene's (the S^3 view's).
    void drawMarkers(const std::vector<Marker>& markers, const glm::mat4& mvp, const FrameData& f, bool onSphere,
                     const CameraMatrices* other = nullptr);
    void drawS3View(const FrameData& f);
    void drawOverlay(const FrameData& f);

    std::string fontPath_;
    GlObject meshProgram_, glassProgram_, flatProgram_, markerProgram_, overlayProgram_;
    Mesh model_, sphereCap_;
    ModelHull modelHull_; // the model's vertices, or their box (for what a frame's object can touch)
    GlObject dynVao_, dynVbo_; // streamed lines, markers, overlay quads
    std::vector<FlatVertex> flat_; // lines and fills of one draw call; empty between calls (drawFlat clears it), storage kept
    std::map<int, Atlas> atlases_; // key: pixel size in 1/4 px
    // The rectangle a scissored pass redraws (drawOver): what cannot touch it is not drawn.
    std::optional<PixelRect> within_;
    RectPx withinPx_;
};

} // namespace slerpviz
