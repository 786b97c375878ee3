// RAII for GL names and the debug GL error check.
#include "gl_util.hpp"

#include <cctype>

#include <string>

namespace slerpviz {

GlObject GlObject::create(GlKind kind) {
    GLuint id = 0;
    switch (kind) {
    case GlKind::Buffer: glGenBuffers(1, &id); break;
    case GlKind::VertexArray: glGenVertexArrays(1, &id); break;
    case GlKind::Texture: glGenTextures(1, &id); break;
    case GlKind::Framebuffer: glGenFramebuffers(1, &id); break;
    case GlKind::Renderbuffer: glGenRenderbuffers(1, &id); break;
    case GlKind::Program: id = glCreateProgram(); break;
    case GlKind::Shader: throw RenderError("GlObject::create: shaders need a stage, use glCreateShader");
    }
    if (id == 0) throw RenderError("could not create a GL object (is a GL context current?)");
    return GlObject(kind, id);
}

GlObject& GlObject::operator=(GlObject&& o) noexcept {
    if (this != &o) {
        reset();
        kind_ = o.kind_;
        id_ = o.id_;
        o.id_ = 0;
    }
    return *this;
}

void GlObject::reset() {
    if (id_ == 0) return;
    switch (kind_) {
    case GlKind::Buffer: glDeleteBuffers(1, &id_); break;
    case GlKind::VertexArray: glDeleteVertexArrays(1, &id_); break;
    case GlKind::Texture: glDeleteTextures(1, &id_); break;
    case GlKind::Framebuffer: glDeleteFramebuffers(1, &id_); break;
    case GlKind::Renderbuffer: glDeleteRenderbuffers(1, &id_); break;
    case GlKind::Program: glDeleteProgram(id_); break;
    case GlKind::Shader: glDeleteShader(id_); break;
    }
    id_ = 0;
}

bool isSoftwareRasterizer() {
    const auto* r = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    if (!r) return false;
    std::string name(r);
    for (char& c : name) c = char(std::tolower(static_cast<unsigned char>(c)));
    for (const char* cpu : {"llvmpipe", "softpipe", "swrast", "swiftshader", "software"})
        if (name.find(cpu) != std::string::npos) return true;
    return false;
}

void checkGlError(const char* file, int line) {
    const GLenum e = glGetError();
    if (e == GL_NO_ERROR) return;
    const char* name = "unknown";
    switch (e) {
    case GL_INVALID_ENUM: name = "GL_INVALID_ENUM"; break;
    case GL_INVALID_VALUE: name = "GL_INVALID_VALUE"; break;
    case GL_INVALID_OPERATION: name = "GL_INVALID_OPERATION"; break;
    case GL_INVALID_FRAMEBUFFER_OPERATION: name = "GL_INVALID_FRAMEBUFFER_OPERATION"; break;
    case GL_OUT_OF_MEMORY: name = "GL_OUT_OF_MEMORY"; break;
    default: break;
    }
    while (glGetError() != GL_NO_ERROR) {
    }
    throw RenderError(std::string("GL error ") + name + " at " + file + ":" + std::to_string(line));
}

} // namespace slerpviz
