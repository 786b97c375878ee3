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

#ifndef __EMSCRIPTEN__
// A multisampled texture (colour and depth alike, so that the two round a sample count the same
// way, as framebuffer completeness wants).
GlObject multisampledTexture(GLenum format, int w, int h, int samples) {
    GlObject t = GlObject::create(GlKind::Texture);
    glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, t.id());
    glTexImage2DMultisample(GL_TEXTURE_2D_MULTISAMPLE, samples, format, w, h, GL_TRUE);
    return t;
}

GlObject compileStage(GLenum stage, const std::string& body) {
    GlObject sh(GlKind::Shader, glCreateShader(stage));
    const char* texts[] = {kGlslHeader, body.c_str()};
    glShaderSource(sh.id(), 2, texts, nullptr);
    glCompileShader(sh.id());
    GLint ok = 0;
    glGetShaderiv(sh.id(), GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[1024] = {};
        glGetShaderInfoLog(sh.id(), GLsizei(sizeof log), nullptr, log);
        throw RenderError(std::string("the offscreen target's resolve shader failed to compile: ") + log);
    }
    return sh;
}

// One triangle over the viewport; each fragment the mean of its pixel's samples. The sum is
// written out, sample by sample, with the count a constant: on llvmpipe a loop to a uniform
// count made the 1080p resolve 37 ms instead of 23.
GlObject resolveProgram(int samples) {
    const std::string vert =
        "void main() {\n"
        "    gl_Position = vec4(float((gl_VertexID & 1) * 4 - 1), float((gl_VertexID & 2) * 2 - 1), 0.0, 1.0);\n"
        "}\n";
    std::string sum;
    for (int i = 0; i < samples; ++i) sum += (i ? " + texelFetch(uColor, p, " : "texelFetch(uColor, p, ") + std::to_string(i) + ")";
    const std::string frag = "uniform sampler2DMS uColor;\nout vec4 oColor;\nvoid main() {\n"
                             "    ivec2 p = ivec2(gl_FragCoord.xy);\n    oColor = (" + sum + ") * (1.0 / " +
                             std::to_string(samples) + ".0);\n}\n";
    const GlObject v = compileStage(GL_VERTEX_SHADER, vert), f = compileStage(GL_FRAGMENT_SHADER, frag);
    GlObject prog = GlObject::create(GlKind::Program);
    glAttachShader(prog.id(), v.id());
    glAttachShader(prog.id(), f.id());
    glLinkProgram(prog.id());
    GLint ok = 0;
    glGetProgramiv(prog.id(), GL_LINK_STATUS, &ok);
    if (!ok) throw RenderError("the offscreen target's resolve shader failed to link");
    glDetachShader(prog.id(), v.id());
    glDetachShader(prog.id(), f.id());
    glUseProgram(prog.id());
    glUniform1i(glGetUniformLocation(prog.id(), "uColor"), 0);
    glUseProgram(0);
    return prog;
}

// The state the resolve draw sets, put back as it was when it goes out of scope.
class SavedDrawState {
public:
    SavedDrawState() {
        glGetIntegerv(GL_CURRENT_PROGRAM, &program_);
        glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &vao_);
        glGetIntegerv(GL_ACTIVE_TEXTURE, &activeTexture_);
        glActiveTexture(GL_TEXTURE0);
        glGetIntegerv(GL_TEXTURE_BINDING_2D_MULTISAMPLE, &texture_);
        glGetIntegerv(GL_VIEWPORT, viewport_);
        glGetBooleanv(GL_COLOR_WRITEMASK, colorMask_);
        for (size_t i = 0; i < std::size(kCaps); ++i) enabled_[i] = glIsEnabled(kCaps[i]);
    }
    ~SavedDrawState() {
        for (size_t i = 0; i < std::size(kCaps); ++i) (enabled_[i] ? glEnable : glDisable)(kCaps[i]);
        glColorMask(colorMask_[0], colorMask_[1], colorMask_[2], colorMask_[3]);
        glViewport(viewport_[0], viewport_[1], viewport_[2], viewport_[3]);
        glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, GLuint(texture_));
        glActiveTexture(GLenum(activeTexture_));
        glBindVertexArray(GLuint(vao_));
        glUseProgram(GLuint(program_));
    }
    SavedDrawState(const SavedDrawState&) = delete;
    SavedDrawState& operator=(const SavedDrawState&) = delete;
    static constexpr GLenum kCaps[] = {GL_BLEND, GL_DEPTH_TEST, GL_STENCIL_TEST, GL_SCISSOR_TEST, GL_CULL_FACE};

private:
    GLint program_ = 0, vao_ = 0, activeTexture_ = 0, texture_ = 0, viewport_[4] = {};
    GLboolean colorMask_[4] = {}, enabled_[std::size(kCaps)] = {};
};
#endif

} // namespace

OffscreenTarget::OffscreenTarget(int width, int height, int samples)
    : width_(width), height_(height), samples_(samples) {
    GLint maxSamples = 0;
    glGetIntegerv(GL_MAX_SAMPLES, &maxSamples);
#ifndef __EMSCRIPTEN__
    GLint maxColor = 0, maxDepth = 0; // the multisampled textures' limits
    glGetIntegerv(GL_MAX_COLOR_TEXTURE_SAMPLES, &maxColor);
    glGetIntegerv(GL_MAX_DEPTH_TEXTURE_SAMPLES, &maxDepth);
    maxSamples = std::min({maxSamples, maxColor, maxDepth});
#endif
    samples_ = std::clamp(samples_, 0, int(maxSamples));
    if (samples_ > 1) {
        msFbo_ = GlObject::create(GlKind::Framebuffer);
        glBindFramebuffer(GL_FRAMEBUFFER, msFbo_.id());
#ifdef __EMSCRIPTEN__
        msColor_ = renderbuffer(GL_RGBA8, width, height, samples_);
        msDepth_ = renderbuffer(kDepthFormat, width, height, samples_);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, msColor_.id());
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, msDepth_.id());
        checkComplete("multisampled", width_, height_);
#else
        msColor_ = multisampledTexture(GL_RGBA8, width, height, samples_);
        GLint made = 0; // GL may give more samples than asked for: the resolve averages them all
        glGetTexLevelParameteriv(GL_TEXTURE_2D_MULTISAMPLE, 0, GL_TEXTURE_SAMPLES, &made);
        msDepth_ = multisampledTexture(kDepthFormat, width, height, samples_);
        glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, 0);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D_MULTISAMPLE, msColor_.id(), 0);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D_MULTISAMPLE, msDepth_.id(), 0);
        checkComplete("multisampled", width_, height_);
        resolveProgram_ = resolveProgram(std::max(int(made), samples_));
        resolveVao_ = GlObject::create(GlKind::VertexArray);
#endif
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
#ifdef __EMSCRIPTEN__
        glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
#else
        const SavedDrawState saved;
        for (const GLenum cap : SavedDrawState::kCaps) glDisable(cap);
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        glViewport(0, 0, width_, height_);
        glUseProgram(resolveProgram_.id());
        glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, msColor_.id()); // unit 0: SavedDrawState made it active
        glBindVertexArray(resolveVao_.id());
        glDrawArrays(GL_TRIANGLES, 0, 3);
#endif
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
