// CPU-built line quads: each segment projected, widened across its screen direction, capped.
#include "line_mesh.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace slerpviz {

float lineCoverage(glm::vec2 edge) {
    if (edge.y <= 0.0f) return 1.0f;
    return std::clamp(edge.y + 0.5f - std::fabs(edge.x), 0.0f, 1.0f);
}

void appendLine(std::vector<FlatVertex>& out, const Polyline& line, const glm::mat4& mvp, const glm::vec3& eye,
                glm::vec2 viewport, const RectPx* keepWithin) {
    if (line.points.size() < 2) return;
    const float half = 0.5f * line.widthPx, reach = half + kLineFringePx;
    const float cap = line.color.a > 0.99f ? half : 0.0f;
    const glm::vec2 toNdc = 2.0f / viewport; // pixels -> NDC units
    auto colorAt = [&](const glm::vec3& x) {
        const bool behind = line.backFade < 1.0f && glm::dot(x, eye) < glm::dot(x, x);
        return glm::vec4(glm::vec3(line.color), line.color.a * (behind ? line.backFade : 1.0f));
    };
    glm::vec4 c0 = mvp * glm::vec4(line.points[0], 1.0f);
    glm::vec4 col0 = colorAt(line.points[0]);
    for (size_t i = 1; i < line.points.size(); ++i) {
        const glm::vec4 c1 = mvp * glm::vec4(line.points[i], 1.0f);
        const glm::vec4 col1 = colorAt(line.points[i]);
        if (c0.w > 0.0f && c1.w > 0.0f) {
            const glm::vec2 s0 = glm::vec2(c0) / c0.w * 0.5f * viewport;
            const glm::vec2 s1 = glm::vec2(c1) / c1.w * 0.5f * viewport;
            if (keepWithin) {
                // The quad's box in pixels (s0, s1 are from the centre, y up), with a pixel for rounding.
                const float pad = reach + cap + 1.0f;
                const float x0 = std::min(s0.x, s1.x) + 0.5f * viewport.x - pad, x1 = std::max(s0.x, s1.x) + 0.5f * viewport.x + pad;
                const float y0 = 0.5f * viewport.y - std::max(s0.y, s1.y) - pad, y1 = 0.5f * viewport.y - std::min(s0.y, s1.y) + pad;
                if (x1 < keepWithin->x0 || x0 > keepWithin->x1 || y1 < keepWithin->y0 || y0 > keepWithin->y1) {
                    c0 = c1;
                    col0 = col1;
                    continue;
                }
            }
            glm::vec2 d = s1 - s0;
            const float len = glm::length(d);
            d = len > 1e-4f ? d / len : glm::vec2(1.0f, 0.0f);
            const glm::vec2 n{-d.y, d.x};
            // An offset in pixels moves a clip-space point by offset * toNdc * w.
            auto at = [&](const glm::vec4& c, glm::vec2 offsetPx, const glm::vec4& col, float side) {
                const glm::vec2 o = offsetPx * toNdc * c.w;
                return FlatVertex{{c.x + o.x, c.y + o.y, c.z, c.w}, col, {side * reach, half}};
            };
            const FlatVertex a = at(c0, -d * cap + n * reach, col0, 1.0f);
            const FlatVertex b = at(c0, -d * cap - n * reach, col0, -1.0f);
            const FlatVertex e = at(c1, d * cap + n * reach, col1, 1.0f);
            const FlatVertex g = at(c1, d * cap - n * reach, col1, -1.0f);
            out.insert(out.end(), {a, b, e, e, b, g});
        }
        c0 = c1;
        col0 = col1;
    }
}

void appendRect(std::vector<FlatVertex>& out, const RectPx& r, const glm::vec4& color, const glm::mat4& ortho) {
    auto at = [&](float x, float y) { return FlatVertex{ortho * glm::vec4(x, y, 0.0f, 1.0f), color, {0.0f, 0.0f}}; };
    const FlatVertex a = at(r.x0, r.y0), b = at(r.x1, r.y0), c = at(r.x1, r.y1), d = at(r.x0, r.y1);
    out.insert(out.end(), {a, b, c, a, c, d});
}

} // namespace slerpviz
