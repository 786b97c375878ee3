// What the image tests of `slerpviz render` share: running the program and reading its PNG back
// as RGB bytes (stb_image; the including test program compiles stb_image's implementation).
#pragma once

#include "run_process.hpp"

#include <stb_image.h>

#include <filesystem>
#include <string>
#include <vector>

namespace slerpviz::test {

struct Png {
    int w = 0, h = 0;
    std::vector<unsigned char> px; // RGB
    const unsigned char* at(int x, int y) const { return &px[(size_t(y) * size_t(w) + size_t(x)) * 3]; }
    // Rec. 709 luma of the pixel, 0..255 (no linearisation: a brightness to tell ink from paper).
    double luma(int x, int y) const {
        const unsigned char* c = at(x, y);
        return 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2];
    }
};

// Decoded whole; a file that is not a PNG gives w == 0.
inline Png readPng(const std::filesystem::path& path) {
    Png p;
    int n = 0;
    unsigned char* data = stbi_load(path.string().c_str(), &p.w, &p.h, &n, 3);
    if (!data) return p;
    p.px.assign(data, data + size_t(p.w) * size_t(p.h) * 3);
    stbi_image_free(data);
    return p;
}

// `slerpviz render ARGS` (ARGS as shell words), its exit code; SLERPVIZ_EXE is the program.
inline int renderExit(const std::string& exe, const std::string& args) {
    return runShell(shellQuote(exe) + " render " + args + " >/dev/null").exitCode;
}

} // namespace slerpviz::test
