// A frame's pixels as the renderer reads them back and the encoders take them: RGBA bytes, the
// rows either way up. No GL: what reads them (offscreen.hpp) and what writes them (src/output)
// share this.
#pragma once

#include "render/damage.hpp"

#include <cstdint>
#include <optional>
#include <vector>

namespace slerpviz {

struct Image {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgba; // 4 bytes a pixel; rows top to bottom unless bottomUp
    // As GL reads them (OffscreenTarget::readRawInto): rows bottom to top, and the alpha channel
    // not to be trusted (blending may leave 254 over an opaque background): an opaque image.
    // The PNG encoder flips and drops alpha as it copies rows, so the drawing thread need not.
    bool bottomUp = false;
    // A frame of a sequence: where it may differ from the frame before it (pixels, top-down;
    // Renderer::drawOver's rectangles), so that the PNG encoder that encoded that frame just
    // before can redo only those parts. nullopt: anywhere. Give it only to that encoder.
    std::optional<std::vector<PixelRect>> changedSincePrevious;
    // A frame of a sequence: its number (set by whoever reads it back; -1: none).
    long long sequenceFrame = -1;
};

// A bottomUp image in the ordinary form: rows top to bottom, alpha 255. Nothing for others.
void toTopDown(Image& img);

} // namespace slerpviz
