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
    Image readback();     // resolve() then readInto() a new image
    // The two halves of readback(), so that a caller can time them apart and reuse an image:
    void resolve();             // multisampled: blit into the single-sample buffer (else nothing)
    void readInto(Image& img);  // reads the resolved pixels into img (its storage reused when it
                                // is large enough): rows top-down, alpha forced to 255
    int samples() const { return samples_; }
    int width() const { return width_; }
    int height() const { return height_; }

private:
    int width_, height_, samples_;
    GlObject msFbo_, msColor_, msDepth_; // multisampled (absent when samples_ <= 1)
    GlObject fbo_, color_, depth_;       // resolve target, or the target itself
    std::vector<std::uint8_t> scratch_;  // GL's bottom-up rows, reused across frames
};

} // namespace slerpviz
