// Arcball and orbit camera maths (see arcball.hpp).
#include "arcball.hpp"

#include "render/camera.hpp"
#include "render/frame.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace slerpviz {

namespace {

// Camera basis in world coordinates: right, up, back (towards the eye).
void cameraBasis(const CameraState& cam, glm::dvec3& right, glm::dvec3& up, glm::dvec3& back) {
    back = glm::normalize(glm::dvec3(cameraEye(cam)));
    right = glm::normalize(glm::cross(glm::dvec3(0, 0, 1), back));
    up = glm::cross(back, right);
}

glm::dvec3 arcballPoint(const ObjectDisc& d, glm::vec2 px) {
    const double nx = (px.x - d.centerPx.x) / d.radiusPx;
    const double ny = -(px.y - d.centerPx.y) / d.radiusPx;
    const double r2 = nx * nx + ny * ny;
    if (r2 <= 1.0) return {nx, ny, std::sqrt(1.0 - r2)};
    const double r = std::sqrt(r2);
    return {nx / r, ny / r, 0.0};
}

} // namespace

bool ObjectDisc::contains(glm::vec2 px) const {
    const glm::vec2 d = px - centerPx;
    return glm::dot(d, d) <= radiusPx * radiusPx;
}

ObjectDisc objectDisc(const SceneState& s, int width, int height) {
    // The camera the frame is drawn with (its layout: panels, strip; its zoom), so that the disc
    // is the drawn sphere's.
    const CameraState& cam = s.camera;
    const CameraMatrices m = sceneCamera(s, width, height);
    glm::dvec3 right, up, back;
    cameraBasis(cam, right, up, back);
    ObjectDisc d;
    const glm::vec3 c = projectToPixel(m, glm::vec3(0.0f));
    // The sphere's edge as drawn: its silhouette point to the right (sphereOutlinePx), a little
    // further out than the point at distance 1 in the plane through the origin.
    const double dist = glm::length(glm::dvec3(m.eye));
    const glm::dvec3 edge = dist > 1.0 ? back * (1.0 / dist) + right * std::sqrt(1.0 - 1.0 / (dist * dist)) : right;
    const glm::vec3 e = projectToPixel(m, glm::vec3(edge));
    d.centerPx = {c.x, c.y};
    d.radiusPx = std::max(1.0f, std::fabs(e.x - c.x));
    return d;
}

Quatd arcballDelta(const CameraState& cam, const ObjectDisc& disc, glm::vec2 fromPx, glm::vec2 toPx) {
    glm::dvec3 right, up, back;
    cameraBasis(cam, right, up, back);
    const glm::dvec3 a0 = arcballPoint(disc, fromPx), b0 = arcballPoint(disc, toPx);
    const glm::dvec3 a = right * a0.x + up * a0.y + back * a0.z;
    const glm::dvec3 b = right * b0.x + up * b0.y + back * b0.z;
    // The rotation by twice the half-way angle: q = (1 + a.b, a x b), normalised. Points on the
    // visible hemisphere are never antipodal (a.b > -1), so the norm is never 0.
    const glm::dvec3 c = glm::cross(a, b);
    const Quatd q(1.0 + glm::dot(a, b), c.x, c.y, c.z);
    const double n = norm4(q);
    if (!(n > 1e-12)) return Quatd(1, 0, 0, 0);
    return Quatd(q.w / n, q.x / n, q.y / n, q.z / n);
}

void orbitCamera(CameraState& cam, float dxPx, float dyPx, float imageHeightPx) {
    const double k = 0.3 * 720.0 / std::max(double(imageHeightPx), 1.0);
    cam.yawDeg = std::remainder(cam.yawDeg - k * dxPx, 360.0);
    cam.pitchDeg = std::clamp(cam.pitchDeg + k * dyPx, -89.0, 89.0);
}

Rotation4<double> s3DragRotation(const SceneState& s, int width, int height, float dxPx, float dyPx) {
    std::vector<Quatd> keys;
    for (const Keyframe& k : s.sequence.keys) keys.push_back(k.q);
    const S3Frame<double> f = s3FrameFor(keys); // the rotation is applied before projecting in it
    glm::dvec3 right, up, back;
    cameraBasis(s.s3View.camera, right, up, back);
    auto inR4 = [&](const glm::dvec3& d) {
        return f.axes[0] * d.x + f.axes[1] * d.y + f.axes[2] * d.z;
    };
    // Rotating by phi in the plane (pole, a) moves the image of -pole (the centre) to
    // -tan(phi / 2) a: so phi = -k dx along right, and +k dy along up (screen y grows down),
    // with k = 2 / (pixels a world unit at the origin): the centre follows the mouse (to first
    // order), whatever the zoom.
    const CameraMatrices cam = s3Camera(s, width, height);
    const glm::vec3 o = projectToPixel(cam, glm::vec3(0.0f));
    const glm::vec3 r = projectToPixel(cam, glm::vec3(float(right.x), float(right.y), float(right.z)));
    const double perUnit = std::max(double(glm::length(glm::vec2(r - o))), 1.0);
    const double k = 2.0 / perUnit;
    const Rotation4<double> h = planeRotation(f.pole, inR4(right), -k * double(dxPx));
    return h.then(planeRotation(f.pole, inR4(up), k * double(dyPx)));
}

void zoomCamera(CameraState& cam, float wheelSteps) {
    cam.distance = std::clamp(cam.distance * std::pow(0.9, double(wheelSteps)), 2.5, 30.0);
}

} // namespace slerpviz
