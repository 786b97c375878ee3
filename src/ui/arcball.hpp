// Mouse interaction with the 3D view, GL-free: which pixels show the object (the unit sphere's
// disc), the arcball rotation that a drag across it means, and the orbit camera's drag and zoom.
// Uses the renderer's camera (render/camera.hpp) so that picking agrees with what is drawn.
#pragma once

#include "scene/scene.hpp"

#include <glm/vec2.hpp>

namespace slerpviz {

// The unit sphere around the object, as seen in a width x height image (pixels, y down).
struct ObjectDisc {
    glm::vec2 centerPx{0.0f};
    float radiusPx = 1.0f;
    bool contains(glm::vec2 px) const;
};
// With the camera and layout the frame of s is drawn with (sceneCamera): the drawn sphere.
ObjectDisc objectDisc(const SceneState& s, int width, int height);

// The world-frame rotation that carries the arcball point under fromPx to the one under toPx
// (Shoemake's arcball: points on a virtual unit sphere, outside the disc on its rim).
// A key k becomes arcballDelta(...) * k: the object turns with the mouse.
Quatd arcballDelta(const CameraState& cam, const ObjectDisc& disc, glm::vec2 fromPx, glm::vec2 toPx);

// Orbit by a mouse drag (0.3 deg per pixel at 720 px high, so one drag across the screen is about
// a half turn) and zoom by wheel steps (10 % per step); pitch kept in [-89, 89] deg and the
// distance in [2.5, 30] world units (2.5 keeps the unit sphere in front of the near plane).
void orbitCamera(CameraState& cam, float dxPx, float dyPx, float imageHeightPx);
// The S^3 view's turn in 4D for a drag of (dx, dy) pixels in its room: a rotation of R^4 in the
// planes of the pole and the screen's right and up directions (mapped back into R^4 through the
// view's frame), so that what sits at the centre follows the mouse, for a width x height window.
// The view's rotation r becomes r.then(this).
Rotation4<double> s3DragRotation(const SceneState& s, int width, int height, float dxPx, float dyPx);
void zoomCamera(CameraState& cam, float wheelSteps);

} // namespace slerpviz
