// Renderer: static geometry uploaded once (model, sphere); lines, markers and the 2D overlay
// streamed each frame through one dynamic buffer.
#include "renderer.hpp"

#include "font_lookup.hpp"
#include "line_mesh.hpp"
#include "shader.hpp"

#include "io/data_dir.hpp"

#include <glm/ext/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/mat4x4.hpp>

#include <cmath>
#include <stdexcept>

namespace slerpviz {
namespace {

struct MarkerVertex {
    glm::vec3 pos;
    glm::vec4 color;
    float size;
    float outlined;
};
struct OverlayVertex {
    glm::vec2 pos;
    glm::vec2 uv;
    glm::vec4 color;
};

// The part of the unit sphere the eye sees, as a cap about the +z axis that glass.vert turns to
// face the eye: vertex (cos phi, sin phi, t), t = 0 at the cap's centre, 1 on the silhouette.
// Rings crowd towards the silhouette, where the rim light changes fastest; the outer rings have
// 128 segments (the silhouette within 0.13 px of a circle at 1080 px), inner ones fewer, so that
// the triangles stay fat: llvmpipe's cost is per triangle and per 4x4 block a triangle touches,
// and a latitude-longitude sphere of this silhouette quality drew 9,000 triangles and culled half.
struct IndexedMesh {
    std::vector<MeshVertex> vertices;
    std::vector<GLuint> indices;
};
IndexedMesh sphereCapMesh() {
    struct Ring {
        float t;
        int segments;
    };
    static constexpr Ring kRings[] = {{0.0f, 1}, {0.3f, 16}, {0.55f, 32}, {0.75f, 64}, {0.88f, 128}, {0.96f, 128}, {1.0f, 128}};
    IndexedMesh m;
    const glm::vec3 c{1.0f}; // unused: glass.vert takes the theme's tint (FrameData::sphereGlass)
    std::vector<GLuint> first; // index of each ring's first vertex
    for (const Ring& r : kRings) {
        first.push_back(GLuint(m.vertices.size()));
        for (int j = 0; j < r.segments; ++j) {
            const float ph = 2.0f * float(M_PI) * float(j) / float(r.segments);
            m.vertices.push_back(MeshVertex{{std::cos(ph), std::sin(ph), r.t}, {0.0f, 0.0f, 1.0f}, c});
        }
    }
    // Between rings of n and k*n segments (k = 1 or 2, or the centre to the first ring): walk
    // the outer ring, fanning each outer edge to the inner vertex at its start angle.
    for (size_t i = 0; i + 1 < std::size(kRings); ++i) {
        const int n = kRings[i].segments, o = kRings[i + 1].segments, k = o / n;
        auto inner = [&](int j) { return first[i] + GLuint(j % n); };
        auto outer = [&](int j) { return first[i + 1] + GLuint(j % o); };
        for (int j = 0; j < o; ++j) {
            m.indices.insert(m.indices.end(), {inner(j / k), outer(j), outer(j + 1)});
            if ((j + 1) % k == 0 && n > 1) m.indices.insert(m.indices.end(), {inner(j / k), outer(j + 1), inner(j / k + 1)});
        }
    }
    return m;
}

// Sets attribute `index` of the bound VAO to `count` floats at byte `offset` of a `Stride` record.
void floatAttrib(GLuint index, int count, size_t stride, size_t offset) {
    glEnableVertexAttribArray(index);
    glVertexAttribPointer(index, count, GL_FLOAT, GL_FALSE, GLsizei(stride), reinterpret_cast<const void*>(offset));
}

// Where an instance puts the model: what damage.cpp's footprint() assumes too.
glm::mat4 modelMatrix(const ModelInstance& m) {
    return glm::translate(glm::mat4(1.0f), m.position) * glm::scale(glm::mat4(1.0f), glm::vec3(m.scale)) *
           glm::mat4_cast(m.orientation);
}

GLint uniform(const GlObject& prog, const char* name) { return glGetUniformLocation(prog.id(), name); }

// Key light from above, behind the camera's left shoulder (world space, unit).
glm::vec3 keyLight(const CameraMatrices& cam) {
    return glm::normalize(glm::vec3(glm::inverse(cam.view) * glm::vec4(-0.4f, 0.8f, 0.6f, 0.0f)));
}

template <class V> void streamVertices(GLuint vao, GLuint vbo, const std::vector<V>& v) {
    glBindVertexArray(vao);
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    // Orphan and refill: the driver need not wait for the previous draw that used the buffer.
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(v.size() * sizeof(V)), v.data(), GL_STREAM_DRAW);
}

} // namespace

Renderer::Renderer(const RendererConfig& config, const MeshData& model)
    : fontPath_(config.fontPath.empty() ? defaultFont().path : config.fontPath) {
    const std::string dir = config.shaderDir.empty() ? shaderDir() : config.shaderDir;
    meshProgram_ = buildProgram(dir, "mesh");
    glassProgram_ = buildProgram(dir, "glass");
    flatProgram_ = buildProgram(dir, "flat");
    markerProgram_ = buildProgram(dir, "marker");
    overlayProgram_ = buildProgram(dir, "overlay");
    setModel(model);
    const IndexedMesh cap = sphereCapMesh();
    sphereCap_ = uploadMesh(cap.vertices, cap.indices);
    dynVao_ = GlObject::create(GlKind::VertexArray);
    dynVbo_ = GlObject::create(GlKind::Buffer);
    atlasFor(14.0f); // fail early (RenderError) when the font is missing
    SLERPVIZ_GL_CHECK();
}

void Renderer::setModel(const MeshData& model) {
    model_ = uploadMesh(model.vertices);
    std::vector<glm::vec3> positions;
    positions.reserve(model.vertices.size());
    for (const MeshVertex& v : model.vertices)
        positions.push_back(v.pos);
    modelHull_ = hullOf(positions);
}

Renderer::Mesh Renderer::uploadMesh(const std::vector<MeshVertex>& v, const std::vector<GLuint>& indices) {
    Mesh m;
    m.vao = GlObject::create(GlKind::VertexArray);
    m.vbo = GlObject::create(GlKind::Buffer);
    m.count = GLsizei(indices.empty() ? v.size() : indices.size());
    glBindVertexArray(m.vao.id());
    glBindBuffer(GL_ARRAY_BUFFER, m.vbo.id());
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(v.size() * sizeof(MeshVertex)), v.data(), GL_STATIC_DRAW);
    if (!indices.empty()) {
        m.ebo = GlObject::create(GlKind::Buffer);
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, m.ebo.id()); // recorded in the VAO
        glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(indices.size() * sizeof(GLuint)), indices.data(), GL_STATIC_DRAW);
    }
    floatAttrib(0, 3, sizeof(MeshVertex), offsetof(MeshVertex, pos));
    floatAttrib(1, 3, sizeof(MeshVertex), offsetof(MeshVertex, normal));
    floatAttrib(2, 3, sizeof(MeshVertex), offsetof(MeshVertex, color));
    glBindVertexArray(0);
    SLERPVIZ_GL_CHECK();
    return m;
}

const Renderer::Atlas& Renderer::atlasFor(float pixelSize) {
    const int key = int(std::lround(pixelSize * 4.0f));
    auto it = atlases_.find(key);
    if (it != atlases_.end()) return it->second;
    Atlas a;
    try {
        a.font = bakeFont(fontPath_, float(key) / 4.0f);
    } catch (const std::runtime_error& e) {
        throw RenderError(e.what());
    }
    a.texture = GlObject::create(GlKind::Texture);
    glBindTexture(GL_TEXTURE_2D, a.texture.id());
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, a.font.width, a.font.height, 0, GL_RED, GL_UNSIGNED_BYTE, a.font.pixels.data());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    SLERPVIZ_GL_CHECK();
    return atlases_.emplace(key, std::move(a)).first->second;
}

void Renderer::drawMesh(const Mesh& m, const glm::mat4& model, const FrameData& f, float alpha) {
    glUseProgram(meshProgram_.id());
    const glm::mat4 vp = f.camera.proj * f.camera.view;
    const glm::vec3 light = keyLight(f.camera);
    glUniformMatrix4fv(uniform(meshProgram_, "uModel"), 1, GL_FALSE, glm::value_ptr(model));
    glUniformMatrix4fv(uniform(meshProgram_, "uViewProj"), 1, GL_FALSE, glm::value_ptr(vp));
    glUniform3fv(uniform(meshProgram_, "uEye"), 1, glm::value_ptr(f.camera.eye));
    glUniform3fv(uniform(meshProgram_, "uLightDir"), 1, glm::value_ptr(light));
    glUniform1f(uniform(meshProgram_, "uAlpha"), alpha);
    glBindVertexArray(m.vao.id());
    if (m.ebo) glDrawElements(GL_TRIANGLES, m.count, GL_UNSIGNED_INT, nullptr);
    else glDrawArrays(GL_TRIANGLES, 0, m.count);
    SLERPVIZ_GL_CHECK();
}

void Renderer::drawLines(const std::vector<Polyline>& lines, const glm::mat4& mvp, const FrameData& f,
                         const glm::vec3& eye) {
    const glm::vec2 viewport(float(f.width), float(f.height));
    for (const Polyline& l : lines) appendLine(flat_, l, mvp, eye, viewport, within_ ? &withinPx_ : nullptr);
    drawFlat();
}

void Renderer::drawFlat() {
    if (flat_.empty()) return;
    streamVertices(dynVao_.id(), dynVbo_.id(), flat_);
    floatAttrib(0, 4, sizeof(FlatVertex), offsetof(FlatVertex, clip));
    floatAttrib(1, 4, sizeof(FlatVertex), offsetof(FlatVertex, color));
    floatAttrib(2, 2, sizeof(FlatVertex), offsetof(FlatVertex, edge));
    glDisableVertexAttribArray(3);
    glUseProgram(flatProgram_.id());
    glDrawArrays(GL_TRIANGLES, 0, GLsizei(flat_.size()));
    flat_.clear();
    SLERPVIZ_GL_CHECK();
}

void Renderer::drawGlassSphere(const FrameData& f, const CameraMatrices& cam, float alpha) {
    const float dist = glm::length(cam.eye);
    if (!(dist > 1.0001f)) return; // the eye on or inside the sphere: no outside to see
    // The cap's frame: w towards the eye, u and v across it (u x v = w).
    const glm::vec3 w = cam.eye / dist;
    const glm::vec3 u = glm::normalize(std::fabs(w.z) < 0.9f ? glm::cross(glm::vec3(0, 0, 1), w) : glm::cross(glm::vec3(1, 0, 0), w));
    const glm::mat3 frame(u, glm::cross(w, u), w);
    glUseProgram(glassProgram_.id());
    const glm::mat4 vp = cam.proj * cam.view;
    glUniformMatrix4fv(uniform(glassProgram_, "uViewProj"), 1, GL_FALSE, glm::value_ptr(vp));
    glUniformMatrix3fv(uniform(glassProgram_, "uCapFrame"), 1, GL_FALSE, glm::value_ptr(frame));
    glUniform1f(uniform(glassProgram_, "uThetaMax"), std::acos(1.0f / dist)); // where x . eye = 1
    glUniform3fv(uniform(glassProgram_, "uEye"), 1, glm::value_ptr(cam.eye));
    glUniform3fv(uniform(glassProgram_, "uLightDir"), 1, glm::value_ptr(keyLight(cam)));
    glUniform1f(uniform(glassProgram_, "uAlpha"), alpha);
    glUniform1f(uniform(glassProgram_, "uRim"), 0.35f);
    glUniform3fv(uniform(glassProgram_, "uGlass"), 1, glm::value_ptr(f.sphereGlass));
    glUniform3fv(uniform(glassProgram_, "uRimColor"), 1, glm::value_ptr(f.sphereRim));
    glBindVertexArray(sphereCap_.vao.id());
    glDrawElements(GL_TRIANGLES, sphereCap_.count, GL_UNSIGNED_INT, nullptr);
    SLERPVIZ_GL_CHECK();
}

void Renderer::drawMarkers(const std::vector<Marker>& markers, const glm::mat4& mvp, const FrameData& f, bool onSphere,
                           const CameraMatrices* other) {
    if (markers.empty()) return;
    std::vector<MarkerVertex> v;
    v.reserve(markers.size());
    // Culled by their footprint in the scene's camera; another camera's (the S^3 view's) are
    // clipped by its room's scissor instead.
    for (const Marker& m : markers)
        if (other || touches(footprint(m, /*is3d=*/onSphere, f))) v.push_back({m.pos, m.color, m.sizePx, m.outlined ? 1.0f : 0.0f});
    if (v.empty()) return;
    streamVertices(dynVao_.id(), dynVbo_.id(), v);
    floatAttrib(0, 3, sizeof(MarkerVertex), offsetof(MarkerVertex, pos));
    floatAttrib(1, 4, sizeof(MarkerVertex), offsetof(MarkerVertex, color));
    floatAttrib(2, 1, sizeof(MarkerVertex), offsetof(MarkerVertex, size));
    floatAttrib(3, 1, sizeof(MarkerVertex), offsetof(MarkerVertex, outlined));
    glUseProgram(markerProgram_.id());
    glUniformMatrix4fv(uniform(markerProgram_, "uMvp"), 1, GL_FALSE, glm::value_ptr(mvp));
    // Markers on the sphere fade on its far side; 2D ones (eye at 0) never do.
    const glm::vec3 eye = other ? other->eye : f.camera.eye;
    glUniform3fv(uniform(markerProgram_, "uEye"), 1, glm::value_ptr(onSphere ? eye : glm::vec3(0.0f)));
    glUniform1f(uniform(markerProgram_, "uBackFade"), onSphere ? 0.45f : 1.0f);
    glDrawArrays(GL_POINTS, 0, GLsizei(v.size()));
    SLERPVIZ_GL_CHECK();
}

void Renderer::drawOverlay(const FrameData& f) {
    const glm::mat4 ortho = glm::ortho(0.0f, float(f.width), float(f.height), 0.0f, -1.0f, 1.0f);
    std::vector<OverlayVertex> quads;
    auto quad = [&](float x0, float y0, float x1, float y1, float u0, float v0, float u1, float v1, glm::vec4 c) {
        const OverlayVertex a{{x0, y0}, {u0, v0}, c}, b{{x1, y0}, {u1, v0}, c}, d{{x1, y1}, {u1, v1}, c}, e{{x0, y1}, {u0, v1}, c};
        quads.insert(quads.end(), {a, b, d, a, d, e});
    };
    auto drawQuads = [&](GLuint texture) {
        if (quads.empty()) return;
        streamVertices(dynVao_.id(), dynVbo_.id(), quads);
        floatAttrib(0, 2, sizeof(OverlayVertex), offsetof(OverlayVertex, pos));
        floatAttrib(1, 2, sizeof(OverlayVertex), offsetof(OverlayVertex, uv));
        floatAttrib(2, 4, sizeof(OverlayVertex), offsetof(OverlayVertex, color));
        glDisableVertexAttribArray(3);
        glUseProgram(overlayProgram_.id());
        glUniformMatrix4fv(uniform(overlayProgram_, "uOrtho"), 1, GL_FALSE, glm::value_ptr(ortho));
        glUniform1i(uniform(overlayProgram_, "uAtlas"), 0);
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, texture);
        glDrawArrays(GL_TRIANGLES, 0, GLsizei(quads.size()));
        quads.clear();
        SLERPVIZ_GL_CHECK();
    };

    for (const FilledRect& r : f.overlay.rects)
        if (touches(footprint(r))) appendRect(flat_, r.rect, r.color, ortho);
    drawFlat();
    drawLines(f.overlay.lines, ortho, f, f.camera.eye);
    drawMarkers(f.overlay.markers, ortho, f, /*onSphere=*/false);

    // Text, one batch per font size.
    std::map<int, std::vector<const TextItem*>> bySize;
    for (const TextItem& t : f.overlay.texts)
        if (touches(footprint(t))) bySize[int(std::lround(t.sizePx * 4.0f))].push_back(&t);
    std::vector<GlyphQuad> glyphs;
    for (const auto& [key, items] : bySize) {
        const Atlas& a = atlasFor(float(key) / 4.0f);
        for (const TextItem* t : items) {
            glyphs.clear();
            const float width = layoutText(a.font, t->text, 0.0f, 0.0f, nullptr);
            float x = t->pos.x;
            if (t->align == TextAlign::Center) x -= 0.5f * width;
            if (t->align == TextAlign::Right) x -= width;
            // pos.y is the middle of the line: the baseline sits ~0.36 em below (DejaVu's cap
            // height is 0.73 em). Whole pixels keep the glyphs sharp.
            const float baseline = std::round(t->pos.y + 0.36f * a.font.pixelSize);
            layoutText(a.font, t->text, std::round(x), baseline, &glyphs);
            for (const GlyphQuad& g : glyphs) quad(g.x0, g.y0, g.x1, g.y1, g.u0, g.v0, g.u1, g.v1, t->color);
        }
        drawQuads(a.texture.id());
    }
}

void Renderer::drawS3View(const FrameData& f) {
    const S3Drawing& v = f.s3;
    if (!v.visible) return;
    // Its room, within the pass's rectangle: cleared (the scene's ghosts may reach into it), then
    // drawn as the sphere is, glass, grid, paths, markers.
    PixelRect room{int(std::floor(v.room.x0)), int(std::floor(v.room.y0)), int(std::ceil(v.room.x1)), int(std::ceil(v.room.y1))};
    if (within_) room = {std::max(room.x0, within_->x0), std::max(room.y0, within_->y0), std::min(room.x1, within_->x1),
                         std::min(room.y1, within_->y1)};
    if (room.empty()) return;
    glEnable(GL_SCISSOR_TEST);
    glScissor(room.x0, f.height - room.y1, room.x1 - room.x0, room.y1 - room.y0);
    glDepthMask(GL_TRUE);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDepthMask(GL_FALSE);
    const glm::mat4 vp = v.camera.proj * v.camera.view;
    drawGlassSphere(f, v.camera, v.sphereAlpha);
    // Lines are culled against the pass's rectangle in pixels, which holds for any camera.
    drawLines(v.grid, vp, f, v.camera.eye);
    drawLines(v.lines, vp, f, v.camera.eye);
    drawMarkers(v.markers, vp, f, /*onSphere=*/true, &v.camera);
    if (within_) glScissor(within_->x0, f.height - within_->y1, within_->x1 - within_->x0, within_->y1 - within_->y0);
    else glDisable(GL_SCISSOR_TEST);
}

void Renderer::draw(const FrameData& f) { drawPass(f, nullptr); }

std::optional<std::vector<PixelRect>> Renderer::drawOver(const FrameData* previous, const FrameData& next,
                                                         const SceneOverlay* over) {
    // Multisampled framebuffers are drawn whole: llvmpipe's scissored clear leaves some samples
    // of the pixels on a rectangle's edge that its scissored draws then reach (measured: seams
    // of up to 46 levels along the edges), and on GPUs the whole frame is cheap anyway.
    GLint samples = 0;
    glGetIntegerv(GL_SAMPLES, &samples);
    std::optional<std::vector<PixelRect>> rects;
    if (previous && samples <= 1) rects = damagedRects(*previous, next, modelHull_);
    if (rects && over) {
        if (const auto inOverlay = over->changed()) {
            rects->insert(rects->end(), inOverlay->begin(), inOverlay->end());
            rects = mergedDamage(*rects, next.width, next.height);
        } else {
            rects.reset();
        }
    }
    if (!rects) {
        draw(next);
        if (over) over->draw(nullptr);
        return rects;
    }
    // Rectangle by rectangle, the scene then what goes over it: each pass clears its rectangle
    // and draws all of it, so overlapping rectangles are fine and no pixel gets `over` twice.
    for (const PixelRect& r : *rects) {
        drawPass(next, &r);
        if (over) over->draw(&r);
    }
    return rects;
}

void Renderer::drawPass(const FrameData& f, const PixelRect* within) {
    glViewport(0, 0, f.width, f.height);
    glClearColor(f.background.r, f.background.g, f.background.b, f.background.a);
    clearDepth(1.0f);
    glDepthMask(GL_TRUE);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    within_ = within ? std::optional(*within) : std::nullopt;
    if (within) { // GL's scissor box counts rows from the bottom
        withinPx_ = {float(within->x0), float(within->y0), float(within->x1), float(within->y1)};
        glEnable(GL_SCISSOR_TEST);
        glScissor(within->x0, f.height - within->y1, within->x1 - within->x0, within->y1 - within->y0);
    } else {
        glDisable(GL_SCISSOR_TEST);
    }
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
#ifdef GL_PROGRAM_POINT_SIZE // desktop core profile; GL ES and WebGL always take gl_PointSize
    glEnable(GL_PROGRAM_POINT_SIZE);
#endif
    glDisable(GL_CULL_FACE);

    const glm::mat4 vp = f.camera.proj * f.camera.view;
    // 1. Opaque: the object and its axis triad.
    if (f.showObject) {
        if (touches(footprint(f.object, f, modelHull_))) drawMesh(model_, modelMatrix(f.object), f, 1.0f);
        drawLines(f.axes, vp, f, f.camera.eye);
    }

    // 2. The glass sphere (the cap the eye sees, no depth write), its grid, the traces and ticks.
    glDepthMask(GL_FALSE);
    if (f.showSphere) {
        if (touches(ballFootprint(glm::vec3(0.0f), 1.0f, f))) drawGlassSphere(f, f.camera, f.sphereAlpha);
        drawLines(f.sphereGrid, vp, f, f.camera.eye);
    }
    drawLines(f.lines3d, vp, f, f.camera.eye);
    drawMarkers(f.markers3d, vp, f, /*onSphere=*/true);

    // 3. Ghosts: a depth-only pass first so that only each ghost's nearest surface is blended.
    for (const ModelInstance& g : f.ghosts) {
        if (!touches(footprint(g, f, modelHull_))) continue;
        const glm::mat4 m = modelMatrix(g);
        glDepthMask(GL_TRUE);
        glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
        drawMesh(model_, m, f, g.alpha);
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        glDepthMask(GL_FALSE);
        drawMesh(model_, m, f, g.alpha);
    }

    // 4. The S^3 view, in its own room with its own camera.
    drawS3View(f);

    // 5. The 2D layer: graph panel and labels.
    glDisable(GL_DEPTH_TEST);
    drawOverlay(f);
    glDepthMask(GL_TRUE);
    glDisable(GL_SCISSOR_TEST);
    within_.reset();
    glBindVertexArray(0);
    glUseProgram(0);
    SLERPVIZ_GL_CHECK();
}

} // namespace slerpviz
