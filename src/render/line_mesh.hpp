// Wide, antialiased lines and filled rectangles as plain triangles, built on the CPU (no GL here).
// Each segment of a polyline becomes a screen-space quad of its pixel width plus a one-pixel
// fringe; the fragment shader (flat.frag) turns the vertex's distance from the centre line into
// coverage, so lines are smooth without multisampling. Built here rather than in a geometry
// shader: llvmpipe runs geometry shaders on the drawing thread, one primitive at a time, and
// that was the largest single cost of drawing the sphere's grid.
#pragma once

#include "frame.hpp"

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include <vector>

namespace slerpviz {

struct FlatVertex {
    glm::vec4 clip{0.0f};  // clip-space position (depth tested like the rest of the scene)
    glm::vec4 color{1.0f}; // straight alpha
    // x: signed distance from the line's centre, pixels; y: half the line's width, pixels.
    // y == 0 marks a fill (rectangles): full coverage everywhere.
    glm::vec2 edge{0.0f};
};

// Pixels added on each side of a line's width for the coverage ramp.
inline constexpr float kLineFringePx = 1.0f;

// The fragment shader's coverage for a FlatVertex edge (here so that tests can state it).
float lineCoverage(glm::vec2 edge);

// Appends two triangles per segment of `line`. `mvp` maps its points to clip space, `viewport`
// is the target's size in pixels and `eye` the camera position (for backFade: a point x of the
// unit sphere is on its far side when dot(x, eye) < dot(x, x)). Segments with an end behind the
// eye (w <= 0) are left out. Opaque lines get square caps (half a width past each end) so that
// the joints of a polyline have no notches; translucent ones none (the overlap would show).
// keepWithin (pixels, origin top-left, y down): segments that cannot touch it are left out too
// (a pass that redraws only that part of the image).
void appendLine(std::vector<FlatVertex>& out, const Polyline& line, const glm::mat4& mvp, const glm::vec3& eye,
                glm::vec2 viewport, const RectPx* keepWithin = nullptr);

// Appends a filled rectangle (pixels, origin top-left) through `ortho`.
void appendRect(std::vector<FlatVertex>& out, const RectPx& rect, const glm::vec4& color, const glm::mat4& ortho);

} // namespace slerpviz
