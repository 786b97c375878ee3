// Where two frames differ on screen, so that a sequence need only redraw there (GL-free).
//
// Frame by frame through h, most of the picture stays: the sphere, its grid, the traces and
// ticks, the ghosts, the graph's curves and labels. What moves is the object with its triad, the
// current-h dots and the graph's cursor. damagedRects() compares two FrameData item by item and
// returns rectangles that cover every pixel an item that changed can touch, in either frame;
// everything outside them is drawn from the same primitives in both frames, so it comes out the
// same. Renderer::drawOver() redraws inside them only.
#pragma once

#include "frame.hpp"

#include <optional>
#include <vector>

namespace slerpviz {

struct PixelRect {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0; // pixels, origin top-left, y down; x1 and y1 exclusive
    bool empty() const { return x1 <= x0 || y1 <= y0; }
    long long area() const { return empty() ? 0 : (long long)(x1 - x0) * (y1 - y0); }
    bool operator==(const PixelRect&) const = default;
    bool overlaps(const PixelRect& o) const { return x1 > o.x0 && x0 < o.x1 && y1 > o.y0 && y0 < o.y1; }
};

// Points of a model in its own coordinates whose convex hull holds every vertex: the model's
// footprint is the box of their projections (a convex solid projects inside the hull of its
// corners' projections). The default: the 8 corners of the cube around the ball of kModelRadius
// that every normalised model fits in; the renderer makes its model's own (hullOf()).
struct ModelHull {
    std::vector<glm::vec3> points = cubeCorners(glm::vec3(-kModelRadius), glm::vec3(kModelRadius));
    static std::vector<glm::vec3> cubeCorners(const glm::vec3& lo, const glm::vec3& hi);
};
// The distinct vertices themselves when there are at most kMaxHullPoints (a tight footprint),
// else the corners of their box (projecting many points each frame would cost more than it saves).
inline constexpr size_t kMaxHullPoints = 512;
ModelHull hullOf(const std::vector<glm::vec3>& vertices);

// At most this many rectangles come back (each costs one pass over the scene and the panels;
// with the panels 8 did better than 4 by ~8 %, 2 was 1.7x as slow).
inline constexpr int kMaxDamageRects = 8;

// The pixels where drawing `next` can differ from drawing `previous`, as at most kMaxDamageRects
// disjoint-or-not rectangles inside the image; empty when nothing differs. nullopt when a change
// reaches (nearly) everywhere, so that drawing it whole is as cheap: another size, camera,
// background or sphere, a point behind the eye, or rectangles that would cover over half the image.
std::optional<std::vector<PixelRect>> damagedRects(const FrameData& previous, const FrameData& next,
                                                   const ModelHull& model = {});

// Rectangles clipped to a width x height image, merged into at most kMaxDamageRects; nullopt
// when they would cover over half of it (drawing it whole is then as cheap).
std::optional<std::vector<PixelRect>> mergedDamage(const std::vector<PixelRect>& rects, int width, int height);

// The pixels an item can touch when drawn into `f` (exposed for the tests); nullopt: not known
// (a point behind the eye).
std::optional<PixelRect> footprint(const Polyline& line, bool is3d, const FrameData& f);
std::optional<PixelRect> footprint(const Marker& marker, bool is3d, const FrameData& f);
std::optional<PixelRect> footprint(const ModelInstance& model, const FrameData& f, const ModelHull& hull = {});
std::optional<PixelRect> ballFootprint(const glm::vec3& centre, float radius, const FrameData& f);
PixelRect footprint(const TextItem& text);
PixelRect footprint(const FilledRect& rect);

} // namespace slerpviz
