// An offscreen render target for headless frames: a multisampled FBO (colour + depth) that is
// resolved into a single-sample FBO and read back. Reused across frames of a sequence.
#pragma once

#include "render/damage.hpp"
#include "render/gl_util.hpp"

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

class OffscreenTarget {
public:
    // samples: requested MSAA samples, clamped to GL_MAX_SAMPLES (0 or 1: no multisampling).
    OffscreenTarget(int width, int height, int samples = 4);
    void bind();          // binds the framebuffer to draw into, viewport set
    Image readback();     // resolve(), readRawInto() and toTopDown(): a new top-down image
    void resolve();       // multisampled: blit into the single-sample buffer (else nothing)
    // The resolved pixels as GL has them, straight into img (its storage reused) with bottomUp
    // set: no pass over the pixels on the drawing thread. llvmpipe's glReadPixels of RGBA bytes
    // is one copy, ~0.3 ms at 1920x1080; a flip there took several times that, so sequences
    // leave it to the PNG encoder, which flips as it copies rows.
    void readRawInto(Image& img, const std::vector<PixelRect>* only = nullptr);
    // With `only`: img holds an earlier frame of this target (same size, bottomUp) that differs
    // from what the target holds now only inside those rectangles (pixels, top-down): only they
    // are read (a sequence's recycled images, brought up to date).
    // Copies the resolved pixels to `framebuffer` (0: the window's), same size, and leaves it bound.
    void blitTo(GLuint framebuffer);
    int samples() const { return samples_; }
    int width() const { return width_; }
    int height() const { return height_; }

private:
    int width_, height_, samples_;
    GlObject msFbo_, msColor_, msDepth_; // multisampled (absent when samples_ <= 1)
    GlObject fbo_, color_, depth_;       // resolve target, or the target itself
};

} // namespace slerpviz
