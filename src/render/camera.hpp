// The orbit camera and its projection, GL-free (GLM only) so that tests can project world points
// to the pixels where the renderer puts them. World z is up. Pixel coordinates have their origin
// at the top-left corner of the image with y down, as in the PNG files the headless renderer
// writes; the renderer flips nothing else.
#pragma once

#include "scene/scene.hpp"

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace slerpviz {

struct CameraMatrices {
    glm::mat4 view{1.0f};
    glm::mat4 proj{1.0f}; // includes the lens shift that puts the origin at centerPx
    glm::vec3 eye{0.0f};
    int width = 1;
    int height = 1;
    bool operator==(const CameraMatrices&) const = default;
};

inline glm::vec3 cameraEye(const CameraState& c) {
    const double yaw = glm::radians(c.yawDeg), pitch = glm::radians(std::clamp(c.pitchDeg, -89.0, 89.0));
    const double d = std::max(c.distance, 1e-3);
    return glm::vec3(float(d * std::cos(pitch) * std::cos(yaw)),
                     float(d * std::cos(pitch) * std::sin(yaw)), float(d * std::sin(pitch)));
}

// Perspective camera looking at the origin from cameraEye(c), z up. centerPx is where the origin
// lands in the image (a lens shift, not a rotation, so the sphere stays round off-centre); zoom
// scales the image about it (1: the fov as given).
inline CameraMatrices cameraMatrices(const CameraState& c, int width, int height,
                                     glm::vec2 centerPx, float zoom = 1.0f) {
    CameraMatrices m;
    m.width = std::max(width, 1);
    m.height = std::max(height, 1);
    m.eye = cameraEye(c);
    m.view = glm::lookAt(m.eye, glm::vec3(0.0f), glm::vec3(0.0f, 0.0f, 1.0f));
    const float aspect = float(m.width) / float(m.height);
    const float fov = glm::radians(float(std::clamp(c.fovYDeg, 5.0, 120.0)));
    const float dist = glm::length(m.eye);
    const glm::mat4 persp = glm::perspective(fov, aspect, std::max(0.05f, dist - 3.0f), dist + 3.0f);
    // NDC offset of centerPx (y flips: pixel y grows downwards, NDC y upwards).
    const float sx = 2.0f * centerPx.x / float(m.width) - 1.0f;
    const float sy = 1.0f - 2.0f * centerPx.y / float(m.height);
    m.proj = glm::translate(glm::mat4(1.0f), glm::vec3(sx, sy, 0.0f)) *
             glm::scale(glm::mat4(1.0f), glm::vec3(zoom, zoom, 1.0f)) * persp;
    return m;
}

// World point to pixel (x right, y down, origin top-left; pixel centres at +0.5) and NDC depth z.
inline glm::vec3 projectToPixel(const CameraMatrices& m, const glm::vec3& world) {
    const glm::vec4 clip = m.proj * m.view * glm::vec4(world, 1.0f);
    const glm::vec3 ndc = glm::vec3(clip) / clip.w;
    return {(ndc.x * 0.5f + 0.5f) * float(m.width), (0.5f - ndc.y * 0.5f) * float(m.height), ndc.z};
}

// The world point on the plane through the origin facing the eye that lands on pixel px (the
// inverse of projectToPixel there): where to put an object so that it is drawn at px.
inline glm::vec3 pointAtPixel(const CameraMatrices& m, glm::vec2 px) {
    const glm::mat4 inv = glm::inverse(m.proj * m.view);
    const float nx = 2.0f * px.x / float(m.width) - 1.0f, ny = 1.0f - 2.0f * px.y / float(m.height);
    const glm::vec4 a = inv * glm::vec4(nx, ny, -1.0f, 1.0f), b = inv * glm::vec4(nx, ny, 1.0f, 1.0f);
    const glm::vec3 from = glm::vec3(a) / a.w, to = glm::vec3(b) / b.w;
    const glm::vec3 n = glm::normalize(m.eye); // the plane: dot(n, x) = 0
    const float t = glm::dot(n, from) / glm::dot(n, from - to);
    return from + t * (to - from);
}

// The outline of a sphere (centre and radius in world units) as the camera draws it: n points of
// its silhouette, in pixels. The eye sees the sphere's edge on the circle where the cone from the
// eye touches it: at (d^2 - r^2) / d along the view ray, radius r sqrt(d^2 - r^2) / d.
inline std::vector<glm::vec2> sphereOutlinePx(const CameraMatrices& m, glm::vec3 centre, float radius, int n = 64) {
    std::vector<glm::vec2> out;
    const glm::vec3 toCentre = centre - m.eye;
    const float d = glm::length(toCentre);
    if (!(d > radius) || n < 1) return out; // the eye is inside: no outline
    const glm::vec3 u = toCentre / d;
    const glm::vec3 a = glm::normalize(glm::cross(u, std::abs(u.z) < 0.9f ? glm::vec3(0, 0, 1) : glm::vec3(1, 0, 0)));
    const glm::vec3 b = glm::cross(u, a);
    const float along = (d * d - radius * radius) / d, ring = radius * std::sqrt(d * d - radius * radius) / d;
    for (int i = 0; i < n; ++i) {
        const float t = 2.0f * float(M_PI) * float(i) / float(n);
        const glm::vec3 p = projectToPixel(m, m.eye + u * along + (a * std::cos(t) + b * std::sin(t)) * ring);
        out.push_back({p.x, p.y});
    }
    return out;
}

} // namespace slerpviz
