// The colours of the methods, used everywhere a method is drawn (traces, ticks, graph, legend,
// UI swatches) so that one method has one colour on every view. GL-free: the UI includes it too.
#pragma once

#include "core/interpolate.hpp"

#include <glm/vec4.hpp>

namespace slerpviz {

// Linear RGBA in [0, 1], alpha 1. Chosen to stay apart from the red/green/blue of the body-axis
// triad and to read on a dark background and on a projector.
inline glm::vec4 methodColor(Method m) {
    switch (m) {
    case Method::Lerp: return {0.93f, 0.29f, 0.60f, 1.0f};      // pink
    case Method::Nlerp: return {1.00f, 0.62f, 0.11f, 1.0f};     // orange
    case Method::Slerp: return {0.18f, 0.85f, 0.80f, 1.0f};     // teal
    case Method::EulerLerp: return {0.96f, 0.90f, 0.25f, 1.0f}; // yellow
    case Method::Form1: return {0.66f, 0.55f, 1.00f, 1.0f};     // lavender
    case Method::Form2: return {0.45f, 0.70f, 1.00f, 1.0f};     // sky
    case Method::Form3: return {0.62f, 0.92f, 0.35f, 1.0f};     // lime
    case Method::Form4: return {1.00f, 0.50f, 0.42f, 1.0f};     // salmon
    case Method::Form5: return {0.90f, 0.90f, 0.90f, 1.0f};     // light grey
    case Method::NlerpRetimed: return {0.98f, 0.80f, 0.55f, 1.0f}; // pale orange: NLERP's kin
    }
    return {1.0f, 1.0f, 1.0f, 1.0f};
}

// SQUAD across a sequence: one curve whatever the methods, in a colour no method uses.
inline glm::vec4 squadColor() { return {0.80f, 0.45f, 1.00f, 1.0f}; } // violet

// The body-axis triad: x red, y green, z blue.
inline glm::vec4 axisColor(int axis) {
    switch (axis) {
    case 0: return {0.95f, 0.22f, 0.20f, 1.0f};
    case 1: return {0.30f, 0.85f, 0.30f, 1.0f};
    default: return {0.25f, 0.50f, 1.00f, 1.0f};
    }
}

} // namespace slerpviz
