// The colours of a theme (scene/theme.hpp): the methods' (traces, ticks, graph, legend, UI
// swatches: one method has one colour on every view of a theme), the body axes', and everything
// else the window and `slerpviz render` draw (the 3D view's background, the sphere, the graph
// panel, the overlay texts) and the panels' notes. GL-free: the UI includes it too, so that the
// window, the headless renderer and the panels agree.
#pragma once

#include "core/interpolate.hpp"
#include "scene/theme.hpp"

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace slerpviz {

// Linear RGBA in [0, 1]. Dark and high contrast: colours chosen to stay apart from the
// red/green/blue of the body-axis triad and to read on a dark background and on a projector.
// Light: the same hues, darker, each at least 3.5:1 against white (WCAG's contrast of relative
// luminances; pale yellow and grey, 1.2:1 and 1.3:1 there, become dark gold and dark grey).
inline glm::vec4 methodColor(Method m, Theme t) {
    if (t == Theme::Light) {
        switch (m) {
        case Method::Lerp: return {0.80f, 0.10f, 0.45f, 1.0f};         // pink       4.6:1
        case Method::Nlerp: return {0.85f, 0.40f, 0.00f, 1.0f};        // orange     3.6:1
        case Method::Slerp: return {0.00f, 0.52f, 0.50f, 1.0f};        // teal       4.6:1
        case Method::EulerLerp: return {0.60f, 0.50f, 0.00f, 1.0f};    // dark gold  3.9:1
        case Method::Form1: return {0.42f, 0.30f, 0.85f, 1.0f};        // lavender   5.7:1
        case Method::Form2: return {0.10f, 0.40f, 0.85f, 1.0f};        // sky        5.3:1
        case Method::Form3: return {0.25f, 0.55f, 0.05f, 1.0f};        // lime       4.3:1
        case Method::Form4: return {0.85f, 0.30f, 0.22f, 1.0f};        // salmon     4.2:1
        case Method::Form5: return {0.35f, 0.35f, 0.35f, 1.0f};        // dark grey  7.5:1
        case Method::NlerpRetimed: return {0.65f, 0.42f, 0.15f, 1.0f}; // brown      4.4:1
        }
        return {0.0f, 0.0f, 0.0f, 1.0f};
    }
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

// SQUAD across a sequence: one curve whatever the methods, in a colour no method uses (violet).
inline glm::vec4 squadColor(Theme t) {
    return t == Theme::Light ? glm::vec4{0.58f, 0.20f, 0.85f, 1.0f} : glm::vec4{0.80f, 0.45f, 1.00f, 1.0f};
}

// The body-axis triad: x red, y green, z blue (darker on white).
inline glm::vec4 axisColor(int axis, Theme t) {
    const bool light = t == Theme::Light;
    switch (axis) {
    case 0: return light ? glm::vec4{0.85f, 0.10f, 0.10f, 1.0f} : glm::vec4{0.95f, 0.22f, 0.20f, 1.0f};
    case 1: return light ? glm::vec4{0.10f, 0.58f, 0.10f, 1.0f} : glm::vec4{0.30f, 0.85f, 0.30f, 1.0f};
    default: return light ? glm::vec4{0.10f, 0.30f, 0.90f, 1.0f} : glm::vec4{0.25f, 0.50f, 1.00f, 1.0f};
    }
}

// Everything else a frame and the panels draw in a theme.
struct ThemePalette {
    glm::vec4 background;                // the 3D view, behind everything
    glm::vec4 sphereGrid, sphereEquator; // latitude and longitude lines, the equator
    glm::vec3 sphereGlass, sphereRim;    // the translucent sphere's tint and its rim's
    glm::vec4 graphPanel, graphBox;      // the graph's panel and its plot box (translucent)
    glm::vec4 graphGrid;
    glm::vec4 text, dimText;             // overlay texts: titles and legend; axis numbers
    glm::vec4 keyLabel;                  // p, q (1, 2, 3 ...) beside the sphere
    glm::vec4 keyLine, cursor, legendLine; // graph: key time markers, the h cursor, neutral legend samples
    glm::vec4 panelBg;                   // the ImGui windows
    glm::vec4 error, warn, ok;           // notes in the panels
};

inline const ThemePalette& themePalette(Theme t) {
    static const ThemePalette kDark{
        {0.11f, 0.12f, 0.15f, 1.0f},
        {0.75f, 0.80f, 0.90f, 0.16f}, {0.80f, 0.85f, 0.95f, 0.30f},
        {0.50f, 0.62f, 0.85f}, {0.70f, 0.80f, 1.00f},
        {0.07f, 0.08f, 0.10f, 0.88f}, {0.04f, 0.05f, 0.06f, 0.90f},
        {0.55f, 0.60f, 0.70f, 0.22f},
        {0.88f, 0.90f, 0.94f, 1.0f}, {0.70f, 0.73f, 0.80f, 1.0f},
        {0.95f, 0.95f, 0.97f, 1.0f},
        {0.95f, 0.95f, 0.97f, 0.50f}, {1.0f, 1.0f, 1.0f, 0.75f}, {0.9f, 0.9f, 0.9f, 1.0f},
        {0.07f, 0.08f, 0.10f, 0.94f},
        {1.0f, 0.38f, 0.33f, 1.0f}, {1.0f, 0.78f, 0.25f, 1.0f}, {0.45f, 0.92f, 0.45f, 1.0f}};
    // Dark text (15:1 and 8:1 on the near-white background); lines in the same dark ink,
    // translucent; the glass's rim darker than its tint so that the sphere's edge shows on white.
    static const ThemePalette kLight{
        {0.97f, 0.97f, 0.98f, 1.0f},
        {0.20f, 0.25f, 0.35f, 0.28f}, {0.15f, 0.20f, 0.30f, 0.50f},
        {0.50f, 0.62f, 0.85f}, {0.25f, 0.35f, 0.60f},
        {0.92f, 0.93f, 0.95f, 0.94f}, {1.00f, 1.00f, 1.00f, 0.95f},
        {0.30f, 0.35f, 0.45f, 0.30f},
        {0.08f, 0.09f, 0.12f, 1.0f}, {0.25f, 0.27f, 0.33f, 1.0f},
        {0.05f, 0.06f, 0.09f, 1.0f},
        {0.15f, 0.15f, 0.20f, 0.55f}, {0.05f, 0.05f, 0.08f, 0.80f}, {0.30f, 0.30f, 0.30f, 1.0f},
        {0.97f, 0.97f, 0.98f, 0.96f},
        {0.75f, 0.05f, 0.05f, 1.0f}, {0.58f, 0.36f, 0.00f, 1.0f}, {0.05f, 0.48f, 0.10f, 1.0f}};
    // White and near-white on black.
    static const ThemePalette kHighContrast{
        {0.0f, 0.0f, 0.0f, 1.0f},
        {0.85f, 0.85f, 0.85f, 0.30f}, {1.00f, 1.00f, 1.00f, 0.50f},
        {0.50f, 0.62f, 0.85f}, {0.80f, 0.88f, 1.00f},
        {0.0f, 0.0f, 0.0f, 0.94f}, {0.0f, 0.0f, 0.0f, 1.0f},
        {0.70f, 0.70f, 0.70f, 0.35f},
        {1.0f, 1.0f, 1.0f, 1.0f}, {0.85f, 0.85f, 0.85f, 1.0f},
        {1.0f, 1.0f, 1.0f, 1.0f},
        {1.0f, 1.0f, 1.0f, 0.60f}, {1.0f, 1.0f, 1.0f, 0.90f}, {1.0f, 1.0f, 1.0f, 1.0f},
        {0.0f, 0.0f, 0.0f, 1.0f},
        {1.0f, 0.45f, 0.40f, 1.0f}, {1.0f, 0.85f, 0.20f, 1.0f}, {0.45f, 1.00f, 0.45f, 1.0f}};
    switch (t) {
    case Theme::Light: return kLight;
    case Theme::HighContrast: return kHighContrast;
    case Theme::Dark: break;
    }
    return kDark;
}

} // namespace slerpviz
