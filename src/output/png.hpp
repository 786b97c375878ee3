// PNG files written atomically (temporary name in the same directory, then rename), so that a
// failed or interrupted write never leaves a partial image under the target name.
#pragma once

#include "render/image.hpp"
#include "row_deflate.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace slerpviz {

// Encodes images as PNG: 8-bit RGB when every pixel is opaque (what the renderer reads back) or
// the image is bottomUp (GL's rows, flipped here as they are copied), else RGBA; no row filter,
// deflated by RowDeflater (row-above and pixel-left copies). A 1920x1080 frame of the default
// lesson: ~3.5 ms on one core, ~0.3 MB. Keeps its buffers from one image to the next (a
// sequence pays their allocation and page faults once). Not thread-safe: one per thread.
class PngEncoder {
public:
    PngEncoder() = default;
    PngEncoder(const PngEncoder&) = delete;
    PngEncoder& operator=(const PngEncoder&) = delete;

    // The PNG file's bytes, valid until the next encode(); empty when the image is unusable
    // (no pixels, or fewer bytes than width x height x 4).
    const std::vector<std::uint8_t>& encode(const Image& img);

private:
    RowDeflater deflater_;
    std::vector<std::uint8_t> rows_, file_;
};

// Writes bytes to path through a temporary file in the same directory and a rename. Returns an
// error message ("cannot write /x/y.png: No such file or directory"), empty on success.
std::string writeFileAtomic(const std::string& path, const std::vector<std::uint8_t>& bytes);

// Returns an error message ("cannot write /x/y.png: No such file or directory"), empty on success.
std::string writePngAtomic(const std::string& path, const Image& img);
std::string writePngAtomic(const std::string& path, const Image& img, PngEncoder& encoder);

} // namespace slerpviz
