// Loading, compiling and linking shader files, with errors that name file, stage and log.
#include "shader.hpp"

#include "io/files.hpp"

#include <vector>

namespace slerpviz {
namespace {

// Our shaders are a few KiB; a megabyte is no shader of ours.
constexpr size_t kMaxShaderBytes = size_t(1) << 20;

// Through the one bounded reader: SLERPVIZ_SHADER_DIR may hold a FIFO or name /dev/zero.
std::string readFile(const std::string& path) {
    InputFile in = readInputFile(path, kMaxShaderBytes);
    if (!in.ok) throw RenderError("cannot read shader file: " + in.error);
    return std::move(in.bytes);
}

std::string trimLog(std::string log) {
    while (!log.empty() && (log.back() == '\n' || log.back() == '\0' || log.back() == ' ')) log.pop_back();
    return log;
}

// The file's text after the GLSL header of this build's GL (gl_api.hpp): one source for desktop
// GL 3.3 core and WebGL 2. A "#line 1" keeps the log's line numbers those of the file.
GlObject compile(GLenum stage, const char* stageName, const std::string& path) {
    const std::string src = readFile(path);
    if (src.find("#version") != std::string::npos)
        throw RenderError("shader " + path + " has a #version line: the shader files leave it out, "
                          "the program puts in the one of its GL (" + std::string(kGlslName) + ")");
    GlObject sh(GlKind::Shader, glCreateShader(stage));
    const char* texts[] = {kGlslHeader, "#line 1\n", src.c_str()};
    glShaderSource(sh.id(), 3, texts, nullptr);
    glCompileShader(sh.id());
    GLint ok = 0, len = 0;
    glGetShaderiv(sh.id(), GL_COMPILE_STATUS, &ok);
    if (!ok) {
        glGetShaderiv(sh.id(), GL_INFO_LOG_LENGTH, &len);
        std::vector<char> log(size_t(std::max(len, 1)));
        glGetShaderInfoLog(sh.id(), GLsizei(log.size()), nullptr, log.data());
        throw RenderError("shader " + path + " (" + stageName + " stage, " + kGlslName + ") failed to compile: " +
                          trimLog(std::string(log.data())));
    }
    return sh;
}

} // namespace

GlObject buildProgram(const std::string& dir, const std::string& name) {
    const std::string base = dir + "/" + name;
    std::vector<GlObject> stages;
    stages.push_back(compile(GL_VERTEX_SHADER, "vertex", base + ".vert"));
    stages.push_back(compile(GL_FRAGMENT_SHADER, "fragment", base + ".frag"));
    GlObject prog = GlObject::create(GlKind::Program);
    for (const GlObject& s : stages) glAttachShader(prog.id(), s.id());
    glLinkProgram(prog.id());
    GLint ok = 0, len = 0;
    glGetProgramiv(prog.id(), GL_LINK_STATUS, &ok);
    if (!ok) {
        glGetProgramiv(prog.id(), GL_INFO_LOG_LENGTH, &len);
        std::vector<char> log(size_t(std::max(len, 1)));
        glGetProgramInfoLog(prog.id(), GLsizei(log.size()), nullptr, log.data());
        throw RenderError("shader program " + base + ".* (link stage) failed to link: " +
                          trimLog(std::string(log.data())));
    }
    for (const GlObject& s : stages) glDetachShader(prog.id(), s.id());
    SLERPVIZ_GL_CHECK();
    return prog;
}

} // namespace slerpviz
