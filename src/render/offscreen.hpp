// An offscreen render target for headless frames: a multisampled FBO (colour + depth) that is
// resolved into a single-sample FBO and read back. Reused across frames of a sequence.
// The resolve is a draw that averages each pixel's samples (texelFetch of the multisampled colour
// texture), not glBlitFramebuffer: the same pixels (every golden identical), and on llvmpipe a
// 1280x720 cold render's resolve took 34-52 ms instead of the blit's 64-137 ms (the blit's first
// use is most of its cost), a 1080p frame's in a sequence 23 ms instead of 28-32. WebGL 2 has no
// multisampled textures: there it blits.
#pragma once

#include "render/gl_util.hpp"
#include "render/image.hpp"

#include <cstdint>
#include <optional>
#include <vector>

namespace slerpviz {

class OffscreenTarget {
public:
    // samples: requested MSAA samples, clamped to GL_MAX_SAMPLES (0 or 1: no multisampling).
    OffscreenTarget(int width, int height, int samples = 4);
    void bind();          // binds the framebuffer to draw into, viewport set
    Image readback();     // resolve(), readRawInto() and toTopDown(): a new top-down image
    // Multisampled: averages the samples into the single-sample buffer (else nothing). Leaves that
    // buffer bound to draw into and the GL state it changed (program, vertex array, texture,
    // capabilities, colour mask, viewport) as it found it.
    void resolve();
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
    GlObject msFbo_, msColor_, msDepth_; // multisampled (absent when samples_ <= 1): textures (renderbuffers on the web)
    GlObject resolveProgram_, resolveVao_; // the averaging draw (absent when samples_ <= 1, and on the web)
    GlObject fbo_, color_, depth_;       // resolve target, or the target itself
};

} // namespace slerpviz
