// Shader programs built from files in the shader directory (io/data_dir.hpp's shaderDir() by
// default), so that they can be edited without a rebuild and a test can point at a broken one.
#pragma once

#include "gl_util.hpp"

#include <string>

namespace slerpviz {

// Compiles dir/name.vert and dir/name.frag, each after this GL's GLSL header (gl_api.hpp: the
// files have no #version), and links them. Throws RenderError naming the file, the stage, the
// GLSL version and the GL info log; never returns a broken program.
GlObject buildProgram(const std::string& dir, const std::string& name);

} // namespace slerpviz
