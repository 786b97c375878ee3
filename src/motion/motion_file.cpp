// readMotionFile: the bounded read of io/files.hpp, then the reader the file's extension names.
#include "bvh_reader.hpp"
#include "gltf_reader.hpp"
#include "motion.hpp"

#include "io/files.hpp"
#include "io/quote.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <string_view>

namespace slerpviz {

int Motion::jointIndex(const std::string& name) const {
    for (size_t i = 0; i < joints.size(); ++i)
        if (joints[i].name == name) return int(i);
    return -1;
}

Quatd composeChannels(const std::vector<int>& axes, const double* deg) {
    Quatd q(1, 0, 0, 0);
    for (size_t c = 0; c < axes.size(); ++c) {
        // Each later channel multiplies on the right: intrinsic, R = R_first R_second ...
        const double half = deg[c] * (M_PI / 360.0);
        Quatd r(std::cos(half), 0, 0, 0);
        (axes[c] == 0 ? r.x : axes[c] == 1 ? r.y : r.z) = std::sin(half);
        q = q * r;
    }
    return q * (1.0 / norm4(q)); // products of unit quaternions drift by rounding only
}

namespace {
std::string lowerExtension(const std::string& path) {
    const size_t slash = path.find_last_of('/');
    const size_t dot = path.find_last_of('.');
    if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return {};
    std::string e = path.substr(dot + 1);
    std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return e;
}
} // namespace

MotionRead readMotionFile(const std::string& path, double sampleRateHz) {
    // Refused before any byte is read: devices, FIFOs, directories, files over 64 MiB.
    InputFile in = readInputFile(path);
    MotionRead r;
    if (!in.ok) {
        r.error = in.error;
        r.exitCode = in.exitCode;
        return r;
    }
    // The extension chooses; a name without a known one is told by its first bytes.
    std::string ext = lowerExtension(path);
    if (ext != "bvh" && ext != "gltf" && ext != "glb") {
        const std::string_view b(in.bytes);
        const size_t first = b.find_first_not_of(" \t\r\n");
        if (b.substr(0, 4) == "glTF") ext = "glb";
        else if (first != std::string_view::npos && b[first] == '{') ext = "gltf";
        else if (b.substr(first == std::string_view::npos ? 0 : first, 9) == "HIERARCHY") ext = "bvh";
        else {
            r.error = shownPath(path) + ": not a motion file (neither BVH nor glTF 2.0; expected a "
                                        ".bvh, .gltf or .glb)";
            r.exitCode = 65;
            return r;
        }
    }
    if (ext == "bvh") return parseBvh(in.bytes, path);
    return parseGltf(in.bytes, path, ext == "glb", sampleRateHz);
}

} // namespace slerpviz
