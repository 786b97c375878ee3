// GL helpers of the renderer: the one exception type, RAII handles for GL objects, and the GL
// error check that debug builds run after each group of calls (with file and line).
// The GL API is gl_api.hpp's (glad on the desktop, WebGL 2 on the web).
#pragma once

#include "gl_api.hpp"

#include <stdexcept>
#include <string>

namespace slerpviz {

// Every renderer failure: a shader that does not compile or link (file, stage, log), a GL error
// in a debug build, a missing font. The message is meant for a user.
class RenderError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

enum class GlKind { Buffer, VertexArray, Texture, Framebuffer, Renderbuffer, Program, Shader };

// Owns one GL object name; deletes it when destroyed. Move-only. Must be destroyed while the
// context that made it is current.
class GlObject {
public:
    GlObject() = default;
    static GlObject create(GlKind kind);      // glGen*/glCreate*
    GlObject(GlKind kind, GLuint id) : kind_(kind), id_(id) {}
    GlObject(GlObject&& o) noexcept : kind_(o.kind_), id_(o.id_) { o.id_ = 0; }
    GlObject& operator=(GlObject&& o) noexcept;
    GlObject(const GlObject&) = delete;
    GlObject& operator=(const GlObject&) = delete;
    ~GlObject() { reset(); }

    GLuint id() const { return id_; }
    explicit operator bool() const { return id_ != 0; }
    void reset();

private:
    GlKind kind_ = GlKind::Buffer;
    GLuint id_ = 0;
};

// True when the current context's GL_RENDERER is a CPU rasteriser (Mesa's llvmpipe, softpipe or
// swrast, SwiftShader, or one that calls itself "software"): there every pixel and every sample
// costs CPU time, and multisampling multiplies a frame's cost (2.5-3x for 4 samples on llvmpipe at 1080p).
bool isSoftwareRasterizer();

// Throws RenderError naming the GL error and where it was seen, when glGetError reports one.
void checkGlError(const char* file, int line);

} // namespace slerpviz

#ifndef NDEBUG
#define SLERPVIZ_GL_CHECK() ::slerpviz::checkGlError(__FILE__, __LINE__)
#else
#define SLERPVIZ_GL_CHECK() ((void)0)
#endif
