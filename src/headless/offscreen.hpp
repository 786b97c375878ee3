// An offscreen render target for headless frames: a multisampled FBO (colour + depth) that is
// resolved into a single-sample FBO and read back. Reused across frames of a sequence.
#pragma once

#include "render/gl_util.hpp"

#include <cstdint>
#include <vector>

namespace slerpviz {

struct Image {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgba; // rows top to bottom, 4 bytes a pixel
};

class OffscreenTarget {
public:
    // samples: requested MSAA samples, clamped to GL_MAX_SAMPLES (0 or 1: no multisampling).
    OffscreenTarget(int width, int height, int samples = 4);
    void bind();          // binds the framebuffer to draw into, viewport set
    Image readback();     // resolves (when multisampled) and reads the pixels, rows flipped
    int samples() const { return samples_; }

private:
    int width_, height_, samples_;
    GlObject msFbo_, msColor_, msDepth_; // multisampled (absent when samples_ <= 1)
    GlObject fbo_, color_, depth_;       // resolve target, or the target itself
};

} // namespace slerpviz
