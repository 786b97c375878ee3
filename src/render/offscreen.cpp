// Multisampled FBO, resolve and readback.
#include "offscreen.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <string>

namespace slerpviz {
namespace {

void checkComplete(const char* what, int width, int height) {
    const GLenum s = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (s == GL_FRAMEBUFFER_COMPLETE) return;
    // 36054 (incomplete attachment) is what Mesa reports when it could not allocate the storage.
    throw RenderError("cannot make the " + std::to_string(width) + "x" + std::to_string(height) + " " + what +
                      " framebuffer (status " + std::to_string(s) +
                      (s == GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT ? ": out of memory? try a smaller --size or --msaa 0)" : ")"));
}

// Depth only: nothing draws with a stencil, and clearing the depth of a packed depth-stencil
// buffer makes llvmpipe keep the stencil bits (a read-modify-write of every sample).
constexpr GLenum kDepthFormat = GL_DEPTH_COMPONENT24;

GlObject renderbuffer(GLenum format, int w, int h, int samples) {
    GlObject rb = GlObject::create(GlKind::Renderbuffer);
    glBindRenderbuffer(GL_RENDERBUFFER, rb.id());
    if (samples > 1) glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, format, w, h);
    else glRenderbufferStorage(GL_RENDERBUFFER, format, w, h);
    return rb;
}

} // namespace

OffscreenTarget::OffscreenTarget(int width, int height, int samples)
    : width_(width), height_(height), samples_(samples) {
    GLint maxSamples = 0;
    glGetIntegerv(GL_MAX_SAMPLES, &maxSamples);
    samples_ = std::clamp(samples_, 0, int(maxSamples));
    if (samples_ > 1) {
        msFbo_ = GlObject::create(GlKind::Framebuffer);
        msColor_ = renderbuffer(GL_RGBA8, width, height, samples_);
        msDepth_ = renderbuffer(kDepthFormat, width, height, samples_);
        glBindFramebuffer(GL_FRAMEBUFFER, msFbo_.id());
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, msColor_.id());
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, msDepth_.id());
        checkComplete("multisampled", width_, height_);
    }
    fbo_ = GlObject::create(GlKind::Framebuffer);
    color_ = renderbuffer(GL_RGBA8, width, height, 0);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_.id());
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_.id());
    if (samples_ <= 1) { // drawn into directly; as a resolve target it needs no depth
        depth_ = renderbuffer(kDepthFormat, width, height, 0);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_.id());
    }
    checkComplete("resolve", width_, height_);
    SLERPVIZ_GL_CHECK();
}

void OffscreenTarget::bind() {
    glBindFramebuffer(GL_FRAMEBUFFER, samples_ > 1 ? msFbo_.id() : fbo_.id());
    glViewport(0, 0, width_, height_);
}

void OffscreenTarget::blitTo(GLuint framebuffer) {
    resolve();
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_.id());
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer);
    glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    SLERPVIZ_GL_CHECK();
}

void OffscreenTarget::resolve() {
    if (samples_ > 1) {
        glBindFramebuffer(GL_READ_FRAMEBUFFER, msFbo_.id());
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo_.id());
        glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    }
    SLERPVIZ_GL_CHECK();
}

void OffscreenTarget::readRawInto(Image& img, const std::vector<PixelRect>* only) {
    const size_t bytes = size_t(width_) * size_t(height_) * 4;
    const bool partial = only && img.rgba.size() == bytes && img.width == width_ && img.height == height_ && img.bottomUp;
    if (img.rgba.size() != bytes) img.rgba.resize(bytes);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_.id());
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    if (partial) {
        glPixelStorei(GL_PACK_ROW_LENGTH, width_);
        for (const PixelRect& r : *only) {
            const int x0 = std::max(r.x0, 0), x1 = std::min(r.x1, width_);
            const int y0 = std::max(r.y0, 0), y1 = std::min(r.y1, height_);
            if (x1 <= x0 || y1 <= y0) continue;
            const int glY = height_ - y1; // GL's rows count from the bottom, as the image's do
            glReadPixels(x0, glY, x1 - x0, y1 - y0, GL_RGBA, GL_UNSIGNED_BYTE,
                         img.rgba.data() + (size_t(glY) * size_t(width_) + size_t(x0)) * 4);
        }
        glPixelStorei(GL_PACK_ROW_LENGTH, 0);
    } else {
        glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, img.rgba.data());
    }
    glBindFramebuffer(GL_FRAMEBUFFER, samples_ > 1 ? msFbo_.id() : fbo_.id());
    SLERPVIZ_GL_CHECK();
    img.width = width_;
    img.height = height_;
    img.bottomUp = true;
    img.changedSincePrevious.reset(); // a recycled image's own is stale
}

Image OffscreenTarget::readback() {
    resolve();
    Image img;
    readRawInto(img);
    toTopDown(img);
    return img;
}

} // namespace slerpviz
