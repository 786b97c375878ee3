// PNG files written atomically (temporary name in the same directory, then rename), so that a
// failed or interrupted write never leaves a partial image under the target name.
#pragma once

#include "offscreen.hpp"

#include <string>

namespace slerpviz {

// Returns an error message ("cannot write /x/y.png: No such file or directory"), empty on success.
std::string writePngAtomic(const std::string& path, const Image& img);

} // namespace slerpviz
